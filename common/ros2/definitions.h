// ROS 2 names and message definitions of mocam's wire types, built into every binary that needs
// them (the bag recorder's message_definitions table, encoding "ros2msg"; a live view). Pure: no
// DDS header. The definitions are the .msg files of ros2/mocam/msg and ros2/upstream, embedded
// at build time (common/ros2/CMakeLists.txt), so they cannot drift from the package a ROS 2
// user builds; tests/ros2 checks both against idl/mocam.idl and an independent parser.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mocam::ros2 {

/// "mocam/msg/RobotState" → the ROS 2 concatenated definition: the type's .msg text, then for
/// every type it uses (depth-first, each once) a line of 80 '=', a line "MSG: pkg/Type", and
/// that .msg text (the form rosbag2 stores, encoding "ros2msg", and Foxglove reads). The names
/// after "MSG: " are spelled as rosbag2's writer spells them, "geometry_msgs/Pose" (no "/msg/"):
/// @foxglove/rosmsg resolves a field "std_msgs/Header" only against "MSG: std_msgs/Header".
/// nullopt if not known (the type must be given as "pkg/msg/Type").
std::optional<std::string> ConcatenatedDefinition(std::string_view ros_type);

/// "mocam::msg::dds_::RobotState_" ↔ "mocam/msg/RobotState"; nullopt if not of that form.
std::optional<std::string> RosTypeOfDdsType(std::string_view dds_type);
std::optional<std::string> DdsTypeOfRosType(std::string_view ros_type);

/// "rt/mocam/scenario" ↔ "/mocam/scenario" (ROS 2 topic name mapping, rt/ prefix). nullopt if
/// the DDS topic is not a ROS 2 topic (no "rt/" prefix, or nothing after it).
std::optional<std::string> RosTopicOfDdsTopic(std::string_view dds_topic);
/// "/mocam/scenario" or "mocam/scenario" → "rt/mocam/scenario".
std::string DdsTopicOfRosTopic(std::string_view ros_topic);

/// Every embedded type ("pkg/msg/Type"), sorted: what ConcatenatedDefinition knows.
std::vector<std::string> KnownRosTypes();

}  // namespace mocam::ros2
