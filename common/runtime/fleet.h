#pragma once

/// @file
/// The fleet file: how each robot of a scenario is embodied (docs/ROBOTS.md). A robot is
/// simulated inside its agent (`plant: sim`, the default for a robot the file does not list), a
/// ROS 2 robot that mocam commands (`plant: ros2`: a velocity command topic and a pose source),
/// or a robot mocam only watches (`plant: observed`, a shadowee whose pose arrives from its
/// topic). Optionally, the network-namespace host each process runs on (docs/TESTBED.md), and
/// what `mocam run --simulate-robots` starts in place of each ROS 2 robot. Read strictly: every
/// error is a core::ScenarioError naming FILE:LINE:COLUMN, the key path and the rule.

#include <map>
#include <optional>
#include <string>

#include "common/core/scenario.h"
#include "common/core/scenario_validation.h"

namespace mocam::runtime {

enum class PlantType {
  kSim,       ///< `sim`: runtime::SimulatedPlant / SimulatedUnicycle inside the agent
  kRos2,      ///< `ros2`: commanded over its ROS 2 topics (services::Ros2Plant)
  kObserved,  ///< `observed`: a shadowee mocam does not command; only its pose is read
};

/// The ROS 2 message type of a command topic.
enum class CommandType {
  kTwist,         ///< `geometry_msgs/msg/Twist`
  kTwistStamped,  ///< `geometry_msgs/msg/TwistStamped`
};

/// The frame a command is expressed in.
enum class CommandFrame {
  /// `body`: REP 103 body frame of a differential drive, linear.x = forward speed v and
  /// angular.z = turn rate ω, computed from the control-point command at the measured heading
  /// (docs/MATH.md F). Only for `kinematics: unicycle` robots.
  kBody,
  /// `world`: linear.x, linear.y = the velocity of a holonomic robot in its pose frame
  /// (the scenario's world frame turned by the pose origin's yaw). Only for holonomic robots.
  kWorld,
};

/// The ROS 2 message type of a pose topic.
enum class PoseType {
  kPoseStamped,  ///< `geometry_msgs/msg/PoseStamped`
  kOdometry,     ///< `nav_msgs/msg/Odometry` (pose.pose; twist and covariances ignored)
};

/// A planar pose: position, m, and yaw, rad.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

struct CommandInterface {
  std::string topic;  ///< ROS 2 topic name, absolute ("/tb3_1/cmd_vel"); DDS topic "rt" + topic
  CommandType type = CommandType::kTwist;
  CommandFrame frame = CommandFrame::kWorld;
  /// header.frame_id of a TwistStamped. Default: "base_link" (body), the pose's frame_id (world).
  std::string frame_id;
};

struct PoseSource {
  std::string topic;  ///< ROS 2 topic name, absolute ("/tb3_1/odom")
  PoseType type = PoseType::kPoseStamped;
  /// The only header.frame_id accepted; a pose in any other frame is rejected and counted.
  std::string frame_id = "world";
  /// Where the pose frame's origin lies in the scenario's world frame (a robot's odom frame
  /// starts where it was switched on): world = origin ⊕ pose. Default: the identity.
  Pose2 origin;
  /// Heading ψ is the yaw of the pose's orientation quaternion; a quaternion that is not finite
  /// or is far from unit length (| |q| − 1 | > 1e-3) is rejected.
};

/// The prescribed path of a simulated observed robot (`simulated.path`).
struct PrescribedPath {
  enum class Shape {
    kCircle,     ///< center, radius, speed; starts at the robot's initial position's angle
    kLawnMower,  ///< lanes of `width` along x, `spacing` apart along y, at `speed`
  };
  Shape shape = Shape::kCircle;
  core::Vec2 center = core::Vec2::Zero();  ///< circle
  double radius = 1.0;                     ///< circle, m
  double width = 4.0;                      ///< lawn mower lane length, m
  double spacing = 1.0;                    ///< lawn mower lane spacing, m
  double speed = 0.2;                      ///< m/s along the path
};

/// What `mocam robot` (and `mocam run --simulate-robots`) does in place of a real robot. A
/// `body` robot is a differential drive publishing its configured pose type; a `world` robot a
/// holonomic point; an observed one follows `path`.
struct SimulatedRobot {
  double rate_hz = 50.0;                  ///< pose publication rate
  double max_acceleration = 1.0;          ///< m/s² (|v̇| for a differential drive, |a| holonomic)
  double max_angular_acceleration = 5.0;  ///< rad/s² (differential drive)
  double position_noise = 0.0;            ///< m, standard deviation of the published position
  double heading_noise = 0.0;             ///< rad, standard deviation of the published heading
  double cmd_timeout_s = 0.5;             ///< no command for this long: the robot stops
  unsigned seed = 1;                      ///< noise seed
  std::optional<PrescribedPath> path;     ///< observed robots: required
};

struct FleetRobot {
  PlantType plant = PlantType::kSim;
  std::optional<CommandInterface> command;  ///< ros2: required; otherwise absent
  std::optional<PoseSource> pose;           ///< ros2 and observed: required; sim: absent
  std::optional<std::string> host;          ///< test-bed host "h1".."h64" of its agent (and robot)
  SimulatedRobot simulated;
};

struct Fleet {
  std::string file;  ///< as given, for messages
  /// Every robot the file lists; a scenario robot it does not list is `plant: sim`.
  std::map<std::string, FleetRobot> robots;
  std::optional<std::string> coordinator_host;
  std::optional<std::string> recorder_host;
  std::optional<std::string> discovery_server_host;
  /// Where each value was read (for the checks against the scenario).
  core::SourceMap where;

  /// The entry of `robot_id`, or a `plant: sim` one if the file does not list it.
  FleetRobot Robot(const std::string& robot_id) const;
  /// True if any robot is ros2 or observed (such a run must be real time at time scale 1).
  bool HasRos2Robots() const;
};

/// Reads a fleet file. Throws core::ScenarioError (file unreadable, YAML, schema, two endpoints
/// of the file on one topic).
Fleet LoadFleetFile(const std::string& path);
/// Reads fleet YAML text; `file` names it in messages.
Fleet ParseFleet(const std::string& text, const std::string& file);

/// The fleet checked against the scenario it runs (core::ScenarioError at the offending key):
/// every listed robot exists; `body` commands only for unicycles and `world` only for holonomic
/// robots; observed robots are shadowees; a ros2 robot has a `max_speed` (and a unicycle its
/// `max_turn_rate`) so that its commands are bounded; a run with a ros2 or observed robot is
/// real time with time scale 1. (That no two endpoints share a topic is a rule of the file
/// alone, checked by ParseFleet.)
void ValidateFleetAgainst(const Fleet& fleet, const core::Scenario& scenario);

/// The interface `mocam agent --plant driver` and `mocam robot` use without a fleet file:
/// Twist in the world frame on /mocam/robot/<id>/cmd_vel, PoseStamped in "world" on
/// /mocam/robot/<id>/pose.
FleetRobot DefaultRos2Robot(const std::string& robot_id);

/// "rt" + `ros_topic`: the DDS topic of an absolute ROS 2 topic name (rmw_fastrtps mapping).
std::string DdsTopicOf(const std::string& ros_topic);

}  // namespace mocam::runtime
