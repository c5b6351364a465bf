#pragma once

/// @file
/// The fleet of a run as text for `mocam validate --fleet` and `mocam run`: how each robot of the
/// scenario is embodied, on which topics, and where the processes run.

#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/runtime/fleet.h"

namespace mocam::runtime {

/// The ROS 2 type name of a command or pose type, e.g. "nav_msgs/msg/Odometry".
const char* RosTypeName(CommandType type);
const char* RosTypeName(PoseType type);
/// "sim", "ros2" or "observed".
const char* PlantName(PlantType plant);

/// "fleet FILE: N ros2, N observed, N sim" followed by one line per robot of `scenario`
/// (shadowees, then shadowers; a robot the file does not list is sim), each indented by two
/// spaces, e.g. "  hunter: ros2; command geometry_msgs/msg/TwistStamped body frame_id base_link
/// on /tb3_1/cmd_vel; pose nav_msgs/msg/Odometry frame_id odom on /tb3_1/odom, origin (-0.1, 2,
/// 0); host h3", then the hosts of the coordinator, recorder and discovery server if given.
/// Every line ends in '\n'.
std::string DescribeFleet(const Fleet& fleet, const core::Scenario& scenario);

/// The ros2 and observed robots of `scenario` whose poses a run waits for, as "id on topic".
std::vector<std::string> AwaitedPoses(const Fleet& fleet, const core::Scenario& scenario);

/// The ids of the ros2 and observed robots of `scenario` (shadowees first): the robots a
/// `mocam run --simulate-robots` starts a stand-in `mocam robot` for.
std::vector<std::string> NonSimRobotIds(const Fleet& fleet, const core::Scenario& scenario);

}  // namespace mocam::runtime
