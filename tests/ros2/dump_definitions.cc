// Prints every ConcatenatedDefinition of common/ros2 as JSON {"pkg/msg/Type": "text", ...}, with
// the DDS type name each maps to, for tests/ros2/check_definitions.js (Foxglove's parser).
//   ros2_definitions_dump > FILE

#include <iostream>
#include <nlohmann/json.hpp>

#include "common/ros2/definitions.h"

int main() {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& type : mocam::ros2::KnownRosTypes()) {
    const std::optional<std::string> text = mocam::ros2::ConcatenatedDefinition(type);
    const std::optional<std::string> dds = mocam::ros2::DdsTypeOfRosType(type);
    if (!text || !dds) {
      std::cerr << "ros2_definitions_dump: " << type << " has no "
                << (text ? "DDS type name" : "concatenated definition") << "\n";
      return 1;
    }
    out[type] = {{"definition", *text}, {"dds_type", *dds}};
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}
