#pragma once

/// @file
/// DDS topic names of a mocam run (docs/DDS.md lists them with their QoS).
///
/// Names follow the ROS 2 mapping (ROS topic `/mocam/scenario` is DDS topic
/// `rt/mocam/scenario`), so ROS 2 tools can see them. Each robot publishes its state on a topic
/// of its own, so that DDS Security permissions can restrict every robot to publishing only its
/// own topic.

#include <optional>
#include <string>
#include <string_view>

namespace mocam::dds {

/// Scenario and run settings, coordinator → all (reliable, transient local, keep last 1).
inline constexpr std::string_view kScenarioTopic = "rt/mocam/scenario";
/// Run commands START/HOLD/RESUME/STOP/DONE, coordinator → all.
inline constexpr std::string_view kRunControlTopic = "rt/mocam/run_control";
/// Lifecycle and health of every process, keyed by participant name.
inline constexpr std::string_view kProcessStatusTopic = "rt/mocam/process_status";

/// Longest robot id (the IDL bound string<64>).
inline constexpr std::size_t kMaxRobotIdLength = 64;

/// True if `id` can name a robot on the wire: 1..64 characters `[A-Za-z][A-Za-z0-9_]*`, the
/// rule of a ROS 2 name token, so that the state topic name is valid for DDS and ROS 2 alike.
bool IsValidRobotId(std::string_view id);

/// `rt/mocam/robot/<robot_id>/state`. Throws std::invalid_argument unless IsValidRobotId.
std::string RobotStateTopic(std::string_view robot_id);

/// `rt/mocam/robot/<robot_id>/stage`: lock-step only, the robot's RK4 stage points X^{n,s},
/// s = 1..3, which only the robots that need it read; its committed states x_n (s = 0) go on
/// the state topic, which the coordinator and the recorder read. Throws std::invalid_argument
/// unless IsValidRobotId.
std::string RobotStageTopic(std::string_view robot_id);

/// `rt/mocam/robot/<robot_id>/resume`: the coordinator → a restarted agent of that robot, the
/// committed state to resume from (RobotState; reliable, transient local, keep last 1).
/// Throws std::invalid_argument unless IsValidRobotId.
std::string RobotResumeTopic(std::string_view robot_id);

/// `rt/mocam/robot/<robot_id>/cmd_vel` (ROS 2 `/mocam/robot/<robot_id>/cmd_vel`): the agent of
/// a robot run with `--plant driver` → that robot's driver, geometry_msgs/Twist, the commanded
/// world-frame velocity (docs/DDS.md, "Robot drivers"). Throws std::invalid_argument unless
/// IsValidRobotId.
std::string RobotCmdVelTopic(std::string_view robot_id);

/// `rt/mocam/robot/<robot_id>/pose` (ROS 2 `/mocam/robot/<robot_id>/pose`): the robot's driver →
/// its agent, geometry_msgs/PoseStamped, the measured pose in the world frame. Throws
/// std::invalid_argument unless IsValidRobotId.
std::string RobotPoseTopic(std::string_view robot_id);
/// The header.frame_id of every pose on a RobotPoseTopic: the scenario's world frame.
inline constexpr const char* kPoseFrameId = "world";

/// The robot id of a state topic name, or nullopt if `topic` is not one.
std::optional<std::string> RobotIdOfStateTopic(std::string_view topic);

}  // namespace mocam::dds
