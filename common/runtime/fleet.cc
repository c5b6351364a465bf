#include "common/runtime/fleet.h"

namespace mocam::runtime {

FleetRobot Fleet::Robot(const std::string& robot_id) const {
  const auto it = robots.find(robot_id);
  return it == robots.end() ? FleetRobot{} : it->second;
}

bool Fleet::HasRos2Robots() const {
  for (const auto& [id, robot] : robots) {
    if (robot.plant != PlantType::kSim) return true;
  }
  return false;
}

void ApplyFleet(const Fleet& fleet, core::Scenario* scenario) {
  for (core::Shadowee& k : scenario->shadowees) {
    k.observed = fleet.Robot(k.id).plant == PlantType::kObserved;
  }
}

FleetRobot DefaultRos2Robot(const std::string& robot_id) {
  FleetRobot robot;
  robot.plant = PlantType::kRos2;
  const std::string prefix = "/mocam/robot/" + robot_id;
  robot.command =
      CommandInterface{prefix + "/cmd_vel", CommandType::kTwist, CommandFrame::kWorld, "world"};
  robot.pose = PoseSource{prefix + "/pose", PoseType::kPoseStamped, "world", Pose2{}};
  return robot;
}

std::string DdsTopicOf(const std::string& ros_topic) { return "rt" + ros_topic; }

}  // namespace mocam::runtime
