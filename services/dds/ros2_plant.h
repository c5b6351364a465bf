#pragma once

/// @file
/// The plant of a ROS 2 robot (a fleet file's `plant: ros2` or `plant: observed`, or `mocam agent
/// --plant driver`): the seam to a real robot, docs/DDS.md "Robot drivers". The DDS shell of
/// runtime/ros2_commands.h: Command() turns the agent's world velocity of the control point into
/// the robot's command frame, clamps it to the robot's limits and publishes it as Twist or
/// TwistStamped on the robot's command topic; Position() and Heading() come from the accepted
/// pose (PoseStamped or Odometry) latched by Measure() at the period's start, placed in the world
/// by the pose origin (the control point z for a unicycle), and Fresh() says whether it is recent
/// enough to control on. An
/// observed robot has no command writer at all: Command() does nothing. The control code
/// (runtime::RealtimeAgent) is the same as with the simulated plants; it holds still, with the
/// reason Fresh() gives, while the pose is missing or stale, and a holding agent's zero command
/// reaches the robot. Leaving (destructor), the plant sends a zero command.

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "common/core/state.h"
#include "common/dds/participant.h"
#include "common/dds/reader.h"
#include "common/dds/writer.h"
#include "common/log/rate_limiter.h"
#include "common/runtime/fleet.h"
#include "common/runtime/plant.h"
#include "common/runtime/ros2_commands.h"

namespace mocam::services {

class Ros2Plant final : public runtime::Plant {
 public:
  using Clock = std::chrono::steady_clock;

  /// Robot `robot_id`, embodied as `robot` (plant ros2 or observed, with its pose source and, for
  /// ros2, its command interface), whose scenario body is `body` (core::BodyOf: kinematics,
  /// look-ahead, limits). `initial_position` (m, world; the control point for a unicycle) and
  /// `initial_heading` (rad, world) are Position() and Heading() until the first pose arrives
  /// (the plant is not Fresh meanwhile). A pose older than `pose_timeout` (wall clock, as
  /// received here) is stale. Throws dds::DdsConfigError (endpoints), std::invalid_argument (a
  /// plant sim, a missing interface, or a command frame that does not fit the body).
  Ros2Plant(const std::shared_ptr<dds::Participant>& participant, const std::string& robot_id,
            const runtime::FleetRobot& robot, const core::RobotBody& body,
            const runtime::Vec2& initial_position, double initial_heading,
            std::chrono::milliseconds pose_timeout);
  ~Ros2Plant() override;
  Ros2Plant(const Ros2Plant&) = delete;
  Ros2Plant& operator=(const Ros2Plant&) = delete;

  /// Latches the latest accepted pose (Plant::Measure): Position(), Heading(), Fresh(),
  /// MeasuredVelocity() and the heading Command() converts at are the latched pose's.
  void Measure() override;
  runtime::Vec2 Position() const override;
  double Heading() const override;
  /// Publishes the command for `velocity` (m/s, world, of the control point) at the heading
  /// latched by Measure() (runtime::CommandFor), clamped to the limits. `dt_s` is not used: the
  /// robot moves on its own clock until the next command. Observed robots: nothing.
  void Command(const runtime::Vec2& velocity, double dt_s) override;
  bool Fresh(std::string* why) const override;
  /// Observed robots: MeasuredVelocity(); commanded ones: nullopt.
  std::optional<runtime::Vec2> ObservedVelocity() const override;

  /// Publishes a zero command at once (the run ended or the agent is leaving). Observed: nothing.
  void Stop();

  /// True for `plant: observed` (no command writer).
  bool observed() const { return observed_; }
  /// The control point's velocity, m/s, world, by finite differences of accepted poses at least
  /// 50 ms apart, timed by their header stamps (by their receipt here when a stamp is 0): the
  /// state an observed robot's agent publishes; zero until two poses have arrived.
  runtime::Vec2 MeasuredVelocity() const;

  /// One line naming the plant, its topics, types and frames (logged by the agent).
  std::string Describe() const;

  /// Poses accepted and rejected (wrong frame, non-finite, not a unit quaternion) so far.
  std::uint64_t poses_received() const;
  std::uint64_t poses_rejected() const;
  /// Commands clamped to the limits beyond rounding (0 in a sound run), and non-finite commands
  /// replaced by a stop.
  std::uint64_t clamped_commands() const;
  std::uint64_t non_finite_commands() const;
  /// Commands Fast DDS refused to send (the loop does not retry: the next period sends a newer).
  std::uint64_t failed_commands() const;
  /// Readers matched on the command topic (0 for an observed robot), writers on the pose topic.
  std::size_t command_readers() const;
  std::size_t pose_writers() const;

 private:
  void OnPose(const runtime::PoseMessage& message);
  /// Writes `command` on whichever command writer the interface has; false if the write failed.
  bool Write(const runtime::TwistCommand& command);

  const std::string robot_id_;
  const runtime::FleetRobot robot_;
  const bool observed_;
  const runtime::Ros2Body body_;
  const std::string command_frame_id_;  // header.frame_id of a TwistStamped
  const double pose_timeout_s_;
  /// A pose as the agent uses it.
  struct Measurement {
    runtime::Vec2 position{0, 0};               ///< m, world (a unicycle's control point)
    double heading = 0.0;                       ///< rad, world (0 for a holonomic robot)
    std::optional<Clock::time_point> received;  ///< when accepted; nullopt: none yet
    runtime::Vec2 velocity{0, 0};               ///< m/s, world, by finite differences
  };
  mutable std::mutex mutex_;  // everything below but the endpoints
  Measurement latest_;        // of the last accepted pose (OnPose)
  Measurement measured_;      // latched by Measure()
  // The pose the measured velocity is differenced from: when received, and its stamp.
  std::optional<Clock::time_point> velocity_base_time_;
  std::int64_t velocity_base_stamp_ns_ = 0;
  runtime::Vec2 velocity_base_{0, 0};
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t clamped_ = 0;
  std::uint64_t non_finite_ = 0;
  std::uint64_t failed_commands_ = 0;
  log::RateLimiter rejection_log_{std::chrono::seconds(1)};
  log::RateLimiter command_failure_log_{std::chrono::seconds(1)};
  log::RateLimiter clamp_log_{std::chrono::seconds(1)};
  std::string last_rejection_;
  // One of the two command writers (none when observed) and one of the two pose readers.
  std::unique_ptr<dds::Writer<geometry_msgs::msg::Twist>> twist_writer_;
  std::unique_ptr<dds::Writer<geometry_msgs::msg::TwistStamped>> twist_stamped_writer_;
  // Last: their callbacks use the members above (created last, destroyed first).
  std::unique_ptr<dds::Reader<geometry_msgs::msg::PoseStamped>> pose_stamped_reader_;
  std::unique_ptr<dds::Reader<nav_msgs::msg::Odometry>> odometry_reader_;
};

}  // namespace mocam::services
