#include "services/cli/bag_source.h"

#include <filesystem>

namespace mocam::cli {

RunFromBagHook& RunFromBag() {
  static RunFromBagHook hook;
  return hook;
}

bool LooksLikeBag(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_regular_file(p, ec)) return p.extension() == ".db3";
  if (!fs::is_directory(p, ec)) return false;
  if (fs::exists(p / "metadata.yaml", ec)) return true;
  for (const fs::directory_entry& e : fs::directory_iterator(p, ec)) {
    if (e.path().extension() == ".db3") return true;
  }
  return false;
}

}  // namespace mocam::cli
