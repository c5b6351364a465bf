#include "common/runtime/fleet_summary.h"

#include <sstream>

#include "common/core/scenario_validation.h"

namespace mocam::runtime {
namespace {

/// Every robot id of the scenario, shadowees first.
std::vector<std::string> RobotIds(const core::Scenario& scenario) {
  std::vector<std::string> ids;
  for (const core::Shadowee& e : scenario.shadowees) ids.push_back(e.id);
  for (const core::Shadower& h : scenario.shadowers) ids.push_back(h.id);
  return ids;
}

std::string Describe(const FleetRobot& robot) {
  std::ostringstream out;
  out << PlantName(robot.plant);
  if (robot.plant == PlantType::kSim) out << " (simulated inside its agent)";
  if (robot.command) {
    const CommandInterface& c = *robot.command;
    out << "; command " << RosTypeName(c.type) << ' '
        << (c.frame == CommandFrame::kBody ? "body" : "world");
    if (c.type == CommandType::kTwistStamped) out << " frame_id " << c.frame_id;
    out << " on " << c.topic;
  }
  if (robot.pose) {
    const PoseSource& p = *robot.pose;
    out << "; pose " << RosTypeName(p.type) << " frame_id " << p.frame_id << " on " << p.topic;
    if (p.origin.x != 0.0 || p.origin.y != 0.0 || p.origin.yaw != 0.0) {
      out << ", origin (" << core::FormatNumber(p.origin.x) << ", "
          << core::FormatNumber(p.origin.y) << ", " << core::FormatNumber(p.origin.yaw) << ")";
    }
  }
  if (robot.host) out << "; host " << *robot.host;
  return out.str();
}

}  // namespace

const char* RosTypeName(CommandType type) {
  return type == CommandType::kTwistStamped ? "geometry_msgs/msg/TwistStamped"
                                            : "geometry_msgs/msg/Twist";
}

const char* RosTypeName(PoseType type) {
  return type == PoseType::kOdometry ? "nav_msgs/msg/Odometry" : "geometry_msgs/msg/PoseStamped";
}

const char* PlantName(PlantType plant) {
  switch (plant) {
    case PlantType::kSim:
      return "sim";
    case PlantType::kRos2:
      return "ros2";
    case PlantType::kObserved:
      return "observed";
  }
  return "sim";
}

std::string DescribeFleet(const Fleet& fleet, const core::Scenario& scenario) {
  int counts[3] = {0, 0, 0};
  std::ostringstream robots;
  for (const std::string& id : RobotIds(scenario)) {
    const FleetRobot robot = fleet.Robot(id);
    ++counts[static_cast<int>(robot.plant)];
    robots << "  " << id << ": " << Describe(robot) << '\n';
  }
  std::ostringstream out;
  out << "fleet " << fleet.file << ": " << counts[static_cast<int>(PlantType::kRos2)] << " ros2, "
      << counts[static_cast<int>(PlantType::kObserved)] << " observed, "
      << counts[static_cast<int>(PlantType::kSim)] << " sim\n"
      << robots.str();
  if (fleet.coordinator_host) out << "  coordinator: host " << *fleet.coordinator_host << '\n';
  if (fleet.recorder_host) out << "  recorder: host " << *fleet.recorder_host << '\n';
  if (fleet.discovery_server_host) {
    out << "  discovery_server: host " << *fleet.discovery_server_host << '\n';
  }
  return out.str();
}

std::vector<std::string> AwaitedPoses(const Fleet& fleet, const core::Scenario& scenario) {
  std::vector<std::string> awaited;
  for (const std::string& id : RobotIds(scenario)) {
    const FleetRobot robot = fleet.Robot(id);
    if (robot.plant != PlantType::kSim && robot.pose) {
      awaited.push_back(id + " on " + robot.pose->topic);
    }
  }
  return awaited;
}

std::vector<std::string> NonSimRobotIds(const Fleet& fleet, const core::Scenario& scenario) {
  std::vector<std::string> ids;
  for (const std::string& id : RobotIds(scenario)) {
    if (fleet.Robot(id).plant != PlantType::kSim) ids.push_back(id);
  }
  return ids;
}

}  // namespace mocam::runtime
