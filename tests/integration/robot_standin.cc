// mocam_robot_standin: a ROS-like robot for the multi-process tests of the ROS 2 plant
// (services/dds/ros2_plant.h). It subscribes to a command topic (Twist or TwistStamped), moves
// a holonomic point (linear.x, .y) or a differential drive (linear.x = v, angular.z = ω) on its
// own clock, and publishes its pose (PoseStamped or Odometry) in frame --frame-id at --rate Hz.
// What the tests read: "first moving command" when a non-zero command first arrives, "zero
// command after N command(s)" each time a command is zero after a non-zero one, and at exit
// (SIGINT/SIGTERM) "last command: linear.x=… linear.y=… angular.z=… (N commands); peaks
// |linear.x|=… |linear.y|=… |angular.z|=…" (the largest magnitudes received). A robot
// stops on its own when commands stop for --cmd-timeout-ms (as ROS 2 base controllers do).
//
//   mocam_robot_standin --command /ns/cmd_vel --command-type twist|twist_stamped
//                       --pose /ns/odom --pose-type pose_stamped|odometry [--frame-id odom]
//                       [--kinematics holonomic|unicycle] [--x X --y Y --yaw PSI] [--rate HZ]
//                       [--cmd-timeout-ms MS] [--domain N]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/writer.h"
#include "common/runtime/fleet.h"
#include "common/runtime/robot_frames.h"
#include "services/dds/participant_factory.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/wall_clock.h"

namespace mocam {
namespace {

using Clock = std::chrono::steady_clock;

struct Twist3 {
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
  bool zero() const { return vx == 0.0 && vy == 0.0 && wz == 0.0; }
};

class CommandState {
 public:
  void On(const geometry_msgs::msg::Twist& t) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Twist3 c{t.linear().x(), t.linear().y(), t.angular().z()};
    ++count_;
    if (!c.zero() && !moving_) {
      moving_ = true;
      if (!announced_) services::Log("first moving command");
      announced_ = true;
    } else if (c.zero() && moving_) {
      moving_ = false;
      services::Log("zero command after " + std::to_string(count_) + " command(s)");
    }
    last_ = c;
    max_.vx = std::max(max_.vx, std::abs(c.vx));
    max_.vy = std::max(max_.vy, std::abs(c.vy));
    max_.wz = std::max(max_.wz, std::abs(c.wz));
    received_ = Clock::now();
  }
  Twist3 Current(std::chrono::milliseconds timeout) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!received_ || (timeout.count() > 0 && Clock::now() - *received_ > timeout)) return {};
    return last_;
  }
  std::string Report() const {
    std::lock_guard<std::mutex> lock(mutex_);
    char line[256];
    std::snprintf(line, sizeof line,
                  "last command: linear.x=%.17g linear.y=%.17g angular.z=%.17g (%llu commands)",
                  last_.vx, last_.vy, last_.wz, static_cast<unsigned long long>(count_));
    char peaks[160];
    std::snprintf(peaks, sizeof peaks,
                  "; peaks |linear.x|=%.17g |linear.y|=%.17g |angular.z|=%.17g", max_.vx, max_.vy,
                  max_.wz);
    return std::string(line) + peaks;
  }

 private:
  mutable std::mutex mutex_;
  Twist3 last_;
  Twist3 max_;  // the largest magnitude of each member received
  std::optional<Clock::time_point> received_;
  unsigned long long count_ = 0;
  bool moving_ = false;
  bool announced_ = false;
};

template <typename Header>
void Stamp(Header& header, const std::string& frame_id) {
  const std::int64_t ns = services::NowUnixNs();
  header.stamp().sec(static_cast<std::int32_t>(ns / 1000000000));
  header.stamp().nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  header.frame_id(frame_id);
}

template <typename PoseMsg>
void Fill(geometry_msgs::msg::Pose& pose, const runtime::Pose2& p) {
  pose.position().x(p.x);
  pose.position().y(p.y);
  const runtime::Quaternion q = runtime::QuaternionOfYaw(p.yaw);
  pose.orientation().x(q.x);
  pose.orientation().y(q.y);
  pose.orientation().z(q.z);
  pose.orientation().w(q.w);
}

int StandinMain(int argc, char** argv) {
  std::string command_topic, command_type = "twist", pose_topic, pose_type = "pose_stamped";
  std::string frame_id = "world", kinematics = "holonomic";
  runtime::Pose2 pose;
  double rate_hz = 50.0;
  int cmd_timeout_ms = 500;
  services::DdsCliOptions dds_options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--command")
      command_topic = value;
    else if (key == "--command-type")
      command_type = value;
    else if (key == "--pose")
      pose_topic = value;
    else if (key == "--pose-type")
      pose_type = value;
    else if (key == "--frame-id")
      frame_id = value;
    else if (key == "--kinematics")
      kinematics = value;
    else if (key == "--x")
      pose.x = std::atof(value.c_str());
    else if (key == "--y")
      pose.y = std::atof(value.c_str());
    else if (key == "--yaw")
      pose.yaw = std::atof(value.c_str());
    else if (key == "--rate")
      rate_hz = std::atof(value.c_str());
    else if (key == "--cmd-timeout-ms")
      cmd_timeout_ms = std::atoi(value.c_str());
    else if (key == "--domain")
      dds_options.domain = std::atoi(value.c_str());
    else {
      std::fprintf(stderr, "mocam_robot_standin: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (command_topic.empty() || pose_topic.empty() || !(rate_hz > 0) ||
      (command_type != "twist" && command_type != "twist_stamped") ||
      (pose_type != "pose_stamped" && pose_type != "odometry") ||
      (kinematics != "holonomic" && kinematics != "unicycle")) {
    std::fprintf(stderr, "usage: see tests/integration/robot_standin.cc\n");
    return 2;
  }
  services::InstallStopSignals();
  auto participant = services::MakeParticipant(dds_options, "standin" + pose_topic);
  CommandState commands;
  std::unique_ptr<dds::Reader<geometry_msgs::msg::Twist>> twist_reader;
  std::unique_ptr<dds::Reader<geometry_msgs::msg::TwistStamped>> stamped_reader;
  const std::string dds_command = runtime::DdsTopicOf(command_topic);
  if (command_type == "twist") {
    dds::Reader<geometry_msgs::msg::Twist>::Callbacks cb;
    cb.on_sample = [&](const geometry_msgs::msg::Twist& t, const dds::SampleMeta&) {
      commands.On(t);
    };
    twist_reader = std::make_unique<dds::Reader<geometry_msgs::msg::Twist>>(
        participant, dds_command, dds::CmdVelQos().reader, std::move(cb));
  } else {
    dds::Reader<geometry_msgs::msg::TwistStamped>::Callbacks cb;
    cb.on_sample = [&](const geometry_msgs::msg::TwistStamped& t, const dds::SampleMeta&) {
      commands.On(t.twist());
    };
    stamped_reader = std::make_unique<dds::Reader<geometry_msgs::msg::TwistStamped>>(
        participant, dds_command, dds::CmdVelQos().reader, std::move(cb));
  }
  const std::string dds_pose = runtime::DdsTopicOf(pose_topic);
  std::unique_ptr<dds::Writer<geometry_msgs::msg::PoseStamped>> pose_writer;
  std::unique_ptr<dds::Writer<nav_msgs::msg::Odometry>> odom_writer;
  if (pose_type == "pose_stamped") {
    pose_writer = std::make_unique<dds::Writer<geometry_msgs::msg::PoseStamped>>(
        participant, dds_pose, dds::MeasuredPoseQos().writer);
  } else {
    odom_writer = std::make_unique<dds::Writer<nav_msgs::msg::Odometry>>(
        participant, dds_pose, dds::MeasuredPoseQos().writer);
  }
  services::Log("robot stand-in: " + command_type + " on " + dds_command + ", " + pose_type +
                " on " + dds_pose + " in '" + frame_id + "'");
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const double dt_s = period.count();
  auto next = Clock::now();
  while (!services::StopRequested()) {
    const Twist3 c = commands.Current(std::chrono::milliseconds(cmd_timeout_ms));
    if (kinematics == "holonomic") {
      pose.x += c.vx * dt_s;
      pose.y += c.vy * dt_s;
    } else {
      pose.x += c.vx * std::cos(pose.yaw) * dt_s;
      pose.y += c.vx * std::sin(pose.yaw) * dt_s;
      pose.yaw += c.wz * dt_s;
    }
    if (pose_writer) {
      geometry_msgs::msg::PoseStamped m;
      Stamp(m.header(), frame_id);
      Fill<geometry_msgs::msg::PoseStamped>(m.pose(), pose);
      pose_writer->Write(m);
    } else {
      nav_msgs::msg::Odometry m;
      Stamp(m.header(), frame_id);
      m.child_frame_id("base_link");
      Fill<nav_msgs::msg::Odometry>(m.pose().pose(), pose);
      odom_writer->Write(m);
    }
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  services::Log(commands.Report());
  return 0;
}

}  // namespace
}  // namespace mocam

int main(int argc, char** argv) { return mocam::StandinMain(argc, argv); }
