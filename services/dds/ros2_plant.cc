#include "services/dds/ros2_plant.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/dds/qos.h"
#include "common/log/log.h"
#include "common/runtime/fleet_summary.h"
#include "services/dds/wall_clock.h"

namespace mocam::services {

namespace {

using runtime::CommandFrame;
using runtime::CommandType;
using runtime::PlantType;
using runtime::PoseType;

/// The robot's interfaces checked against its body before any endpoint exists.
const runtime::FleetRobot& Checked(const std::string& robot_id, const runtime::FleetRobot& robot,
                                   const core::RobotBody& body) {
  const std::string who = "ROS 2 plant of " + robot_id + ": ";
  if (robot.plant == PlantType::kSim) throw std::invalid_argument(who + "the robot is plant sim");
  if (!robot.pose) throw std::invalid_argument(who + "no pose source");
  if (robot.plant == PlantType::kRos2) {
    if (!robot.command) throw std::invalid_argument(who + "no command interface");
    const bool unicycle = body.kinematics == core::Kinematics::kUnicycle;
    if (unicycle != (robot.command->frame == CommandFrame::kBody)) {
      throw std::invalid_argument(
          who + (unicycle ? "a unicycle needs a body-frame command (frame: body)"
                          : "a holonomic robot needs a world-frame command (frame: world)"));
    }
  }
  return robot;
}

std::string FrameIdOf(const runtime::FleetRobot& robot) {
  if (!robot.command) return "";
  if (!robot.command->frame_id.empty()) return robot.command->frame_id;
  return robot.command->frame == CommandFrame::kBody ? "base_link" : robot.pose->frame_id;
}

geometry_msgs::msg::Twist TwistOf(const runtime::TwistCommand& c) {
  geometry_msgs::msg::Twist twist;
  twist.linear().x(c.linear_x);
  twist.linear().y(c.linear_y);
  twist.angular().z(c.angular_z);
  return twist;
}

runtime::PoseMessage PlanarOf(const std_msgs::msg::Header& header,
                              const geometry_msgs::msg::Pose& pose) {
  runtime::PoseMessage m;
  m.frame_id = header.frame_id();
  m.x = pose.position().x();
  m.y = pose.position().y();
  const auto& q = pose.orientation();
  m.orientation = runtime::Quaternion{q.x(), q.y(), q.z(), q.w()};
  m.stamp_ns = static_cast<std::int64_t>(header.stamp().sec()) * 1000000000 +
               static_cast<std::int64_t>(header.stamp().nanosec());
  return m;
}

/// Pose intervals shorter than this are merged into one finite difference (a burst of poses
/// received together would otherwise divide their noise by a tiny interval).
constexpr double kMinVelocityIntervalS = 0.05;

}  // namespace

Ros2Plant::Ros2Plant(const std::shared_ptr<dds::Participant>& participant,
                     const std::string& robot_id, const runtime::FleetRobot& robot,
                     const core::RobotBody& body, const runtime::Vec2& initial_position,
                     double initial_heading, std::chrono::milliseconds pose_timeout)
    : robot_id_(robot_id),
      robot_(Checked(robot_id, robot, body)),
      observed_(robot.plant == PlantType::kObserved),
      body_(runtime::Ros2BodyOf(body)),
      command_frame_id_(FrameIdOf(robot)),
      pose_timeout_s_(std::chrono::duration<double>(pose_timeout).count()),
      latest_{initial_position, initial_heading, std::nullopt, {0, 0}},
      measured_(latest_) {
  if (!observed_) {
    const std::string topic = runtime::DdsTopicOf(robot_.command->topic);
    if (robot_.command->type == CommandType::kTwist) {
      twist_writer_ = std::make_unique<dds::Writer<geometry_msgs::msg::Twist>>(
          participant, topic, dds::CmdVelQos().writer);
    } else {
      twist_stamped_writer_ = std::make_unique<dds::Writer<geometry_msgs::msg::TwistStamped>>(
          participant, topic, dds::CmdVelQos().writer);
    }
  }
  const std::string pose_topic = runtime::DdsTopicOf(robot_.pose->topic);
  if (robot_.pose->type == PoseType::kPoseStamped) {
    dds::Reader<geometry_msgs::msg::PoseStamped>::Callbacks callbacks;
    callbacks.on_sample = [this](const geometry_msgs::msg::PoseStamped& m, const dds::SampleMeta&) {
      OnPose(PlanarOf(m.header(), m.pose()));
    };
    pose_stamped_reader_ = std::make_unique<dds::Reader<geometry_msgs::msg::PoseStamped>>(
        participant, pose_topic, dds::MeasuredPoseQos().reader, std::move(callbacks));
  } else {
    dds::Reader<nav_msgs::msg::Odometry>::Callbacks callbacks;
    callbacks.on_sample = [this](const nav_msgs::msg::Odometry& m, const dds::SampleMeta&) {
      OnPose(PlanarOf(m.header(), m.pose().pose()));
    };
    odometry_reader_ = std::make_unique<dds::Reader<nav_msgs::msg::Odometry>>(
        participant, pose_topic, dds::MeasuredPoseQos().reader, std::move(callbacks));
  }
}

Ros2Plant::~Ros2Plant() {
  pose_stamped_reader_.reset();
  odometry_reader_.reset();
  // The agent is leaving: the robot must not run on its last command until its own command
  // timeout stops it. Best effort (the robot's reader may be gone already).
  Stop();
  if (twist_writer_) twist_writer_->WaitForAcknowledgments(std::chrono::milliseconds(200));
  if (twist_stamped_writer_) {
    twist_stamped_writer_->WaitForAcknowledgments(std::chrono::milliseconds(200));
  }
}

void Ros2Plant::OnPose(const runtime::PoseMessage& message) {
  std::string why;
  const std::optional<runtime::Pose2> world = runtime::WorldPoseOf(message, *robot_.pose, &why);
  const Clock::time_point now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!world) {
    ++rejected_;
    log::Limited(rejection_log_, log::Level::kWarn,
                 "rejected " + std::to_string(rejected_) + " pose(s) of " + robot_id_ + " on " +
                     robot_.pose->topic + ": " + why);
    last_rejection_ = why;
    return;
  }
  latest_.position = runtime::ControlledPosition(*world, body_);
  latest_.heading = body_.unicycle ? world->yaw : 0.0;
  latest_.received = now;
  ++accepted_;
  // A robot's stamps time its poses better than their arrival here, which bursts under load.
  const bool stamped = message.stamp_ns > 0 && velocity_base_stamp_ns_ > 0;
  const double dt_s = !velocity_base_time_ ? 0.0
                      : stamped
                          ? 1e-9 * static_cast<double>(message.stamp_ns - velocity_base_stamp_ns_)
                          : std::chrono::duration<double>(now - *velocity_base_time_).count();
  if (velocity_base_time_ && dt_s >= kMinVelocityIntervalS) {
    latest_.velocity = (latest_.position - velocity_base_) / dt_s;
  }
  if (!velocity_base_time_ || dt_s >= kMinVelocityIntervalS || dt_s < 0.0) {
    velocity_base_time_ = now;
    velocity_base_stamp_ns_ = message.stamp_ns;
    velocity_base_ = latest_.position;
  }
}

void Ros2Plant::Measure() {
  std::lock_guard<std::mutex> lock(mutex_);
  measured_ = latest_;
}

runtime::Vec2 Ros2Plant::Position() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return measured_.position;
}

double Ros2Plant::Heading() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return measured_.heading;
}

runtime::Vec2 Ros2Plant::MeasuredVelocity() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return measured_.velocity;
}

std::optional<runtime::Vec2> Ros2Plant::ObservedVelocity() const {
  if (!observed_) return std::nullopt;
  return MeasuredVelocity();
}

bool Ros2Plant::Write(const runtime::TwistCommand& command) {
  if (twist_writer_) return twist_writer_->Write(TwistOf(command));
  geometry_msgs::msg::TwistStamped stamped;
  const std::int64_t now_ns = NowUnixNs();
  stamped.header().stamp().sec(static_cast<std::int32_t>(now_ns / 1000000000));
  stamped.header().stamp().nanosec(static_cast<std::uint32_t>(now_ns % 1000000000));
  stamped.header().frame_id(command_frame_id_);
  stamped.twist(TwistOf(command));
  return twist_stamped_writer_->Write(stamped);
}

void Ros2Plant::Command(const runtime::Vec2& velocity, double /*dt_s*/) {
  if (observed_) return;
  const runtime::TwistCommand command =
      runtime::CommandFor(robot_.command->frame, velocity, Heading(), robot_.pose->origin, body_);
  const bool written = Write(command);
  std::lock_guard<std::mutex> lock(mutex_);
  if (command.clamped || command.non_finite) {
    const std::uint64_t n = command.clamped ? ++clamped_ : ++non_finite_;
    log::Limited(clamp_log_, log::Level::kWarn,
                 std::string(command.clamped ? "clamped " : "replaced by a stop ") +
                     std::to_string(n) + " command(s) of " + robot_id_ +
                     (command.clamped ? " to its limits" : " that were not finite"));
  }
  if (!written) {
    ++failed_commands_;
    log::Limited(command_failure_log_, log::Level::kWarn,
                 "command write to " + robot_id_ + " on " + robot_.command->topic + " failed " +
                     std::to_string(failed_commands_) + " time(s)");
  }
}

void Ros2Plant::Stop() {
  if (observed_) return;
  if (!Write(runtime::TwistCommand{})) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++failed_commands_;
  }
}

bool Ros2Plant::Fresh(std::string* why) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<double> age_s;
  if (measured_.received) {
    age_s = std::chrono::duration<double>(Clock::now() - *measured_.received).count();
  }
  const bool fresh = runtime::MeasurementFresh(
      age_s, pose_timeout_s_, "pose of " + robot_id_ + " on " + robot_.pose->topic, why);
  if (!fresh && why != nullptr && !measured_.received && rejected_ > 0) {
    *why += " (" + std::to_string(rejected_) + " rejected: " + last_rejection_ + ")";
  }
  return fresh;
}

std::string Ros2Plant::Describe() const {
  std::ostringstream out;
  const runtime::PoseSource& pose = *robot_.pose;
  out << "plant " << (observed_ ? "observed" : "ros2") << " for " << robot_id_ << " ("
      << (body_.unicycle ? "unicycle" : "holonomic") << "): ";
  if (observed_) {
    out << "no commands";
  } else {
    const runtime::CommandInterface& c = *robot_.command;
    out << "command " << c.topic << " (" << runtime::DdsTopicOf(c.topic) << ", "
        << runtime::RosTypeName(c.type) << ", frame "
        << (c.frame == CommandFrame::kBody ? "body" : "world");
    if (c.type == CommandType::kTwistStamped) out << ", frame_id '" << command_frame_id_ << "'";
    out << ")";
  }
  out << "; pose " << pose.topic << " (" << runtime::DdsTopicOf(pose.topic) << ", "
      << runtime::RosTypeName(pose.type) << ", frame_id '" << pose.frame_id << "', origin ("
      << pose.origin.x << ", " << pose.origin.y << ", " << pose.origin.yaw << " rad))";
  return out.str();
}

std::uint64_t Ros2Plant::poses_received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_;
}

std::uint64_t Ros2Plant::poses_rejected() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_;
}

std::uint64_t Ros2Plant::clamped_commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return clamped_;
}

std::uint64_t Ros2Plant::non_finite_commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return non_finite_;
}

std::uint64_t Ros2Plant::failed_commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_commands_;
}

std::size_t Ros2Plant::command_readers() const {
  if (twist_writer_) return twist_writer_->matched();
  if (twist_stamped_writer_) return twist_stamped_writer_->matched();
  return 0;
}

std::size_t Ros2Plant::pose_writers() const {
  return pose_stamped_reader_ ? pose_stamped_reader_->matched() : odometry_reader_->matched();
}

}  // namespace mocam::services
