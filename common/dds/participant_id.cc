#include "common/dds/participant_id.h"

#include <filesystem>
#include <set>
#include <string_view>
#include <system_error>

namespace mocam::dds {

int MetatrafficUnicastPort(int domain, int id) { return 7400 + 250 * domain + 10 + 2 * id; }
int UserUnicastPort(int domain, int id) { return 7400 + 250 * domain + 11 + 2 * id; }

std::vector<int> ParticipantIdsWithoutShmPorts(int domain, int count, const std::string& shm_dir) {
  // Every port N that has a file: fastrtps_port<N>, fastrtps_port<N>_el/_sl,
  // sem.fastrtps_port<N>_mutex.
  std::set<int> ports;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(shm_dir, ec)) {
    const std::string file = entry.path().filename().native();
    std::string_view name = file;
    if (name.substr(0, 4) == "sem.") name.remove_prefix(4);
    constexpr std::string_view kPrefix = "fastrtps_port";
    if (name.substr(0, kPrefix.size()) != kPrefix) continue;
    name.remove_prefix(kPrefix.size());
    int port = 0;
    std::size_t digits = 0;
    while (digits < name.size() && digits < 6 && name[digits] >= '0' && name[digits] <= '9') {
      port = port * 10 + (name[digits] - '0');
      ++digits;
    }
    if (digits > 0) ports.insert(port);
  }
  std::vector<int> free_ids;
  for (int id = 0; id < count; ++id) {
    if (ports.count(MetatrafficUnicastPort(domain, id)) == 0 &&
        ports.count(UserUnicastPort(domain, id)) == 0) {
      free_ids.push_back(id);
    }
  }
  return free_ids;
}

}  // namespace mocam::dds
