#include "common/dds/guid.h"

#include <algorithm>
#include <cstdio>

namespace mocam::dds {

namespace {

template <std::size_t N>
std::string Hex(const std::array<std::uint8_t, N>& bytes) {
  std::string out;
  out.reserve(3 * N);
  char buf[4];
  for (std::size_t i = 0; i < N; ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%02x" : ".%02x", static_cast<unsigned>(bytes[i]));
    out += buf;
  }
  return out;
}

}  // namespace

GuidPrefix PrefixOf(const Guid& guid) {
  GuidPrefix prefix{};
  std::copy_n(guid.begin(), prefix.size(), prefix.begin());
  return prefix;
}

std::string ToString(const GuidPrefix& prefix) { return Hex(prefix); }
std::string ToString(const Guid& guid) { return Hex(guid); }

}  // namespace mocam::dds
