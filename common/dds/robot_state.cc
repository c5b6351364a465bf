#include "common/dds/robot_state.h"

#include <random>

namespace mocam::dds {

std::uint64_t RandomIncarnation() {
  std::random_device device;
  std::uint64_t value = 0;
  while (value == 0) {
    value = (static_cast<std::uint64_t>(device()) << 32) ^ static_cast<std::uint64_t>(device());
  }
  return value;
}

}  // namespace mocam::dds
