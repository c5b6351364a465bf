// `mocam robot --fleet FILE` (services/dds/robot_service.h) speaks exactly the interface of its
// fleet entry: the test runs the mocam binary as a child with --x --y --heading (no scenario)
// and talks to it as an agent would, over the configured topics and types. Checked: a
// differential drive on TwistStamped/Odometry in an odom frame placed by its origin (the pose in
// that frame, the body-frame twist, the acceleration limits, the watchdog's deceleration, the
// last-command line); a holonomic robot on Twist/PoseStamped whose world command is a velocity
// in its turned pose frame; an observed robot on its circle. Domain 176.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/writer.h"
#include "common/runtime/fleet.h"
#include "common/runtime/robot_frames.h"
#include "tests/dds/dds_test_support.h"

extern char** environ;

namespace mocam::dds::test {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
constexpr int kDomainRobotService = 176;
constexpr double kPi = 3.14159265358979323846;

/// `mocam robot ARGS...` in the test's domain, its log in `log`; SIGKILLed if still running
/// at the end.
class RobotProcess {
 public:
  RobotProcess(std::vector<std::string> args, const std::string& log) {
    std::vector<std::string> all = {MOCAM_BINARY, "robot", "--domain",
                                    std::to_string(kDomainRobotService)};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~RobotProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      Wait();
    }
  }
  bool running() const { return pid_ > 0; }
  /// SIGTERM, then its exit status (or 128 + signal).
  int Stop() {
    kill(pid_, SIGTERM);
    return Wait();
  }

 private:
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  pid_t pid_ = -1;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

double Seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

runtime::Quaternion Of(const geometry_msgs::msg::Quaternion& q) {
  return runtime::Quaternion{q.x(), q.y(), q.z(), q.w()};
}

/// Received samples of one topic, in order.
template <typename Msg>
class Collected {
 public:
  typename Reader<Msg>::Callbacks Callbacks() {
    typename Reader<Msg>::Callbacks callbacks;
    callbacks.on_sample = [this](Msg& m, SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(m);
    };
    return callbacks;
  }
  std::vector<Msg> Get() {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  void Clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    samples_.clear();
  }

 private:
  std::mutex mutex_;
  std::vector<Msg> samples_;
};

template <typename Predicate>
bool Eventually(Predicate p, milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (Clock::now() < until) {
    if (p()) return true;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return p();
}

class RobotServiceTest : public ConfinedDdsTest {};

TEST_F(RobotServiceTest, DifferentialDriveOnTwistStampedAndOdometry) {
  const runtime::Pose2 origin{-0.5, 2.0, 0.5};
  const std::string fleet = WriteFile("drive.fleet.yaml", R"(robots:
  tb:
    plant: ros2
    command: {topic: /tb3_9/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}
    pose: {topic: /tb3_9/odom, type: nav_msgs/msg/Odometry, frame_id: odom, origin: [-0.5, 2, 0.5]}
    simulated: {rate_hz: 50, max_acceleration: 0.5, max_angular_acceleration: 2.0, cmd_timeout_ms: 300}
)");
  auto agent = Make("mocam/agent/tb", kDomainRobotService);
  Collected<nav_msgs::msg::Odometry> odometry;
  Reader<nav_msgs::msg::Odometry> pose_reader(agent, "rt/tb3_9/odom", MeasuredPoseQos().reader,
                                              odometry.Callbacks());
  Writer<geometry_msgs::msg::TwistStamped> command_writer(agent, "rt/tb3_9/cmd_vel",
                                                          CmdVelQos().writer);
  const std::string log = ::testing::TempDir() + "/drive.log";
  RobotProcess robot({"--id", "tb", "--fleet", fleet, "--x", "1", "--y", "2.5", "--heading", "0.3"},
                     log);
  ASSERT_TRUE(robot.running());
  ASSERT_TRUE(command_writer.WaitForMatched(1, milliseconds(10000))) << ReadFile(log);
  ASSERT_TRUE(Eventually([&] { return !odometry.Get().empty(); }, milliseconds(5000)));

  // At rest at its start, expressed in the odom frame.
  const nav_msgs::msg::Odometry first = odometry.Get().front();
  EXPECT_EQ(first.header().frame_id(), "odom");
  EXPECT_EQ(first.child_frame_id(), "base_link");
  const runtime::Pose2 expected = runtime::ToPoseFrame(origin, runtime::Pose2{1.0, 2.5, 0.3});
  EXPECT_NEAR(first.pose().pose().position().x(), expected.x, 1e-9);
  EXPECT_NEAR(first.pose().pose().position().y(), expected.y, 1e-9);
  EXPECT_NEAR(runtime::YawOf(Of(first.pose().pose().orientation())), expected.yaw, 1e-9);
  EXPECT_EQ(first.twist().twist().linear().x(), 0.0);

  // v = 0.3 m/s, ω = 0.5 rad/s for 1.5 s: reached after 0.6 s at 0.5 m/s².
  odometry.Clear();
  geometry_msgs::msg::TwistStamped command;
  command.header().frame_id("base_link");
  command.twist().linear().x(0.3);
  command.twist().angular().z(0.5);
  const auto until = Clock::now() + milliseconds(1500);
  while (Clock::now() < until) {
    command_writer.Write(command);
    std::this_thread::sleep_for(milliseconds(50));
  }
  // Commands stop: the watchdog zeroes them after 0.3 s and the robot decelerates.
  std::this_thread::sleep_for(milliseconds(1500));
  const std::vector<nav_msgs::msg::Odometry> samples = odometry.Get();
  ASSERT_GT(samples.size(), 50u);
  double max_v = 0, max_omega = 0;
  bool decelerating = false;  // a speed between the command and 0 after the peak
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& a = samples[i - 1];
    const auto& b = samples[i];
    const double dt = Seconds(b.header().stamp()) - Seconds(a.header().stamp());
    const double dv = b.twist().twist().linear().x() - a.twist().twist().linear().x();
    const double dw = b.twist().twist().angular().z() - a.twist().twist().angular().z();
    // The stamp is taken just after each step: a few ms of slack for the scheduler.
    ASSERT_LE(std::abs(dv), 0.5 * (dt + 0.005) + 1e-9) << i;
    ASSERT_LE(std::abs(dw), 2.0 * (dt + 0.005) + 1e-9) << i;
    max_v = std::max(max_v, b.twist().twist().linear().x());
    max_omega = std::max(max_omega, b.twist().twist().angular().z());
    const double v = b.twist().twist().linear().x();
    decelerating |= max_v > 0.299 && v > 0.01 && v < 0.29;
    // No slip: each step moves the axle along its mean heading (world and odom alike).
    const runtime::Pose2 pa =
        runtime::ToWorld(origin, {a.pose().pose().position().x(), a.pose().pose().position().y(),
                                  runtime::YawOf(Of(a.pose().pose().orientation()))});
    const runtime::Pose2 pb =
        runtime::ToWorld(origin, {b.pose().pose().position().x(), b.pose().pose().position().y(),
                                  runtime::YawOf(Of(b.pose().pose().orientation()))});
    const core::Vec2 moved(pb.x - pa.x, pb.y - pa.y);
    ASSERT_NEAR(moved.dot(core::UnitNormal(0.5 * (pa.yaw + pb.yaw))), 0.0, 1e-9) << i;
  }
  EXPECT_NEAR(max_v, 0.3, 1e-9);
  EXPECT_NEAR(max_omega, 0.5, 1e-9);
  EXPECT_TRUE(decelerating);
  EXPECT_EQ(samples.back().twist().twist().linear().x(), 0.0);
  EXPECT_EQ(samples.back().twist().twist().angular().z(), 0.0);

  EXPECT_EQ(robot.Stop(), 0);
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("last command: v=0.3 omega=0.5, "), std::string::npos) << text;
  EXPECT_NE(text.find("no command for 300 ms: commanded velocity zero"), std::string::npos) << text;
}

TEST_F(RobotServiceTest, HolonomicRobotTakesItsCommandInThePoseFrame) {
  // The pose frame is turned a quarter turn: +x of the pose frame is +y of the world.
  const std::string fleet = WriteFile("omni.fleet.yaml", R"(robots:
  omni:
    plant: ros2
    command: {topic: /omni/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
    pose: {topic: /omni/pose, type: geometry_msgs/msg/PoseStamped, frame_id: map, origin: [1, 1, 1.5707963267948966]}
    simulated: {rate_hz: 40, max_acceleration: 1.0}
)");
  auto agent = Make("mocam/agent/omni", kDomainRobotService);
  Collected<geometry_msgs::msg::PoseStamped> poses;
  Reader<geometry_msgs::msg::PoseStamped> pose_reader(agent, "rt/omni/pose",
                                                      MeasuredPoseQos().reader, poses.Callbacks());
  Writer<geometry_msgs::msg::Twist> command_writer(agent, "rt/omni/cmd_vel", CmdVelQos().writer);
  const std::string log = ::testing::TempDir() + "/omni.log";
  RobotProcess robot({"--id", "omni", "--fleet", fleet, "--x", "2", "--y", "3"}, log);
  ASSERT_TRUE(robot.running());
  ASSERT_TRUE(command_writer.WaitForMatched(1, milliseconds(10000))) << ReadFile(log);
  ASSERT_TRUE(Eventually([&] { return !poses.Get().empty(); }, milliseconds(5000)));
  const geometry_msgs::msg::PoseStamped first = poses.Get().front();
  EXPECT_EQ(first.header().frame_id(), "map");
  // World (2, 3) is (2, −1) in a frame at (1, 1) turned by π/2.
  EXPECT_NEAR(first.pose().position().x(), 2.0, 1e-9);
  EXPECT_NEAR(first.pose().position().y(), -1.0, 1e-9);
  EXPECT_NEAR(runtime::YawOf(Of(first.pose().orientation())), -0.5 * kPi, 1e-9);

  geometry_msgs::msg::Twist command;
  command.linear().x(0.2);  // pose frame +x: world +y
  const auto until = Clock::now() + milliseconds(1000);
  while (Clock::now() < until) {
    command_writer.Write(command);
    std::this_thread::sleep_for(milliseconds(50));
  }
  const geometry_msgs::msg::PoseStamped last = poses.Get().back();
  EXPECT_GT(last.pose().position().x() - 2.0, 0.1);  // about 0.2 m/s for ~0.8 s
  EXPECT_NEAR(last.pose().position().y(), -1.0, 1e-9);
  EXPECT_EQ(robot.Stop(), 0);
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("last command: linear=(0.2,0), "), std::string::npos) << text;
}

TEST_F(RobotServiceTest, ObservedRobotFollowsItsCircle) {
  const std::string fleet = WriteFile("walker.fleet.yaml", R"(robots:
  walker:
    plant: observed
    pose: {topic: /walker/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      rate_hz: 50
      path: {shape: circle, center: [1, 0], radius: 2, speed: 0.5}
)");
  auto agent = Make("mocam/agent/watcher", kDomainRobotService);
  Collected<geometry_msgs::msg::PoseStamped> poses;
  Reader<geometry_msgs::msg::PoseStamped> pose_reader(agent, "rt/walker/pose",
                                                      MeasuredPoseQos().reader, poses.Callbacks());
  const std::string log = ::testing::TempDir() + "/walker.log";
  RobotProcess robot({"--id", "walker", "--fleet", fleet, "--x", "5", "--y", "0"}, log);
  ASSERT_TRUE(robot.running());
  ASSERT_TRUE(Eventually([&] { return poses.Get().size() > 40; }, milliseconds(10000)))
      << ReadFile(log);
  const auto samples = poses.Get();
  // It starts at the circle's point nearest (5, 0), (3, 0), and goes counter-clockwise at
  // 0.25 rad/s.
  for (const auto& p : samples) {
    const core::Vec2 at(p.pose().position().x(), p.pose().position().y());
    ASSERT_NEAR((at - core::Vec2(1, 0)).norm(), 2.0, 1e-9);
    const double angle = std::atan2(at.y(), at.x() - 1.0);
    ASSERT_NEAR(runtime::YawOf(Of(p.pose().orientation())),
                std::remainder(angle + 0.5 * kPi, 2 * kPi), 1e-9);
  }
  const double dt =
      Seconds(samples.back().header().stamp()) - Seconds(samples.front().header().stamp());
  const double a0 = std::atan2(samples.front().pose().position().y(),
                               samples.front().pose().position().x() - 1.0);
  const double a1 =
      std::atan2(samples.back().pose().position().y(), samples.back().pose().position().x() - 1.0);
  EXPECT_NEAR(a1 - a0, 0.25 * dt, 0.02);
  EXPECT_LT(std::abs(a0), 0.1);  // the first poses arrive soon after the start
  EXPECT_EQ(robot.Stop(), 0);
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("last command: none (an observed robot reads no command)"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace mocam::dds::test
