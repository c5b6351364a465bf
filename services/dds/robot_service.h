#pragma once

/// @file
/// `mocam robot --id X [--fleet FILE]`: a simulated ROS 2 robot, the stand-in for a real robot
/// (docs/ROBOTS.md, "`mocam robot`"). It speaks exactly the robot's interface of the fleet file
/// (without one, runtime::DefaultRos2Robot: Twist in the world frame on
/// /mocam/robot/X/cmd_vel, PoseStamped in "world" on /mocam/robot/X/pose): it subscribes to the
/// command topic and type (Twist or TwistStamped) and moves a differential drive (frame `body`)
/// or a holonomic robot (frame `world`, velocity in the pose frame) under its acceleration
/// limits and command timeout; an observed robot follows its prescribed path and reads no
/// command. It publishes the configured pose type (PoseStamped, or Odometry with its body-frame
/// twist) in the configured frame_id at a fixed rate, with the fleet's measurement noise.

#include <chrono>
#include <optional>
#include <string>

#include "common/runtime/fleet.h"
#include "services/cli/dds_options.h"

namespace mocam::services {

struct RobotOptions {
  std::string robot_id;
  /// The fleet file; empty: runtime::DefaultRos2Robot(robot_id).
  std::string fleet_file;
  DdsCliOptions dds;
  /// Start pose, world frame (x and y both or neither; heading, rad, only with them): the axle
  /// of a differential drive, the point of a holonomic or observed robot. Neither: the robot's
  /// latest published state if a run is under way (a restarted robot continues where it was),
  /// else its initial position in the published scenario (a unicycle's axle behind its control
  /// point at core::InitialHeading).
  std::optional<double> x;
  std::optional<double> y;
  std::optional<double> heading;
  /// Pose publication rate, Hz of wall clock; absent: the fleet's simulated.rate_hz.
  std::optional<double> rate_hz;
  /// Without --x/--y: give up when no scenario naming this robot arrives within this long.
  std::chrono::seconds scenario_timeout{120};
};

/// Runs the robot until SIGINT/SIGTERM. Returns the exit status: 0 stopped by a signal, 1 no
/// scenario in time, 2 bad input (options, fleet file, robot not in the fleet or scenario).
int RunRobot(const RobotOptions& options);

/// The same with the robot's fleet entry given (a `ros2` or `observed` robot); `fleet` (may be
/// null) is checked against the scenario when one is read.
int RunRobot(const RobotOptions& options, const runtime::FleetRobot& robot,
             const runtime::Fleet* fleet);

}  // namespace mocam::services
