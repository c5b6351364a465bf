// The ROS 2 robot seam (services/dds/ros2_plant.h): an agent's Ros2Plant and stand-ins for a
// robot's ROS-like endpoints, each on its own participant. The default interface (--plant
// driver: world-frame Twist, PoseStamped in "world"); a differential drive on a body-frame
// TwistStamped with Odometry in "odom" placed by an origin; poses in another frame or with a bad
// orientation rejected; a stale pose makes the real-time agent hold and a zero command reach the
// robot; leaving, the plant sends zero; an observed robot has no command writer at all.

#include "services/dds/ros2_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <thread>

#include "common/core/lyapunov.h"
#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "common/runtime/realtime_agent.h"
#include "common/runtime/robot_frames.h"
#include "tests/dds/dds_test_support.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::dds::test {
namespace {

using std::chrono::milliseconds;

/// This test's domain (tests/integration/robot_run.sh uses 231; 232, the port formula's last
/// domain, did not work: "Calculated port number is too high").
constexpr int kDomainRos2Plant = 230;

class Ros2PlantTest : public ConfinedDdsTest {};

template <typename Predicate>
bool Eventually(Predicate p, milliseconds timeout = milliseconds(3000)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (p()) return true;
    std::this_thread::sleep_for(milliseconds(5));
  }
  return p();
}

/// Every sample a stand-in robot receives on its command topic, in order.
template <typename Msg>
class CommandLog {
 public:
  CommandLog(const std::shared_ptr<Participant>& p, const std::string& topic) {
    typename Reader<Msg>::Callbacks callbacks;
    callbacks.on_sample = [this](const Msg& m, const SampleMeta&) {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(m);
    };
    reader_ = std::make_unique<Reader<Msg>>(p, topic, CmdVelQos().reader, std::move(callbacks));
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_.size();
  }
  Msg last() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_.back();
  }
  bool WaitForMatched() { return reader_->WaitForMatched(1, milliseconds(5000)); }

 private:
  mutable std::mutex mutex_;
  std::vector<Msg> samples_;
  std::unique_ptr<Reader<Msg>> reader_;
};

// What the plant measures now: Plant::Measure, as the agent takes it at each period's start.
runtime::Vec2 PositionNow(services::Ros2Plant& plant) {
  plant.Measure();
  return plant.Position();
}
double HeadingNow(services::Ros2Plant& plant) {
  plant.Measure();
  return plant.Heading();
}
bool FreshNow(services::Ros2Plant& plant, std::string* why) {
  plant.Measure();
  return plant.Fresh(why);
}

geometry_msgs::msg::PoseStamped Pose(double x, double y, const std::string& frame = "world") {
  geometry_msgs::msg::PoseStamped pose;
  pose.header().frame_id(frame);
  pose.pose().position().x(x);
  pose.pose().position().y(y);
  pose.pose().orientation().w(1.0);
  return pose;
}

nav_msgs::msg::Odometry Odom(double x, double y, double yaw, const std::string& frame = "odom") {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id(frame);
  odom.child_frame_id("base_link");
  odom.pose().pose().position().x(x);
  odom.pose().pose().position().y(y);
  const runtime::Quaternion q = runtime::QuaternionOfYaw(yaw);
  odom.pose().pose().orientation().x(q.x);
  odom.pose().pose().orientation().y(q.y);
  odom.pose().pose().orientation().z(q.z);
  odom.pose().pose().orientation().w(q.w);
  return odom;
}

TEST_F(Ros2PlantTest, TypesAreTheRos2Messages) {
  EXPECT_EQ(MessageTraits<geometry_msgs::msg::Twist>::PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::Twist_"));
  EXPECT_EQ(MessageTraits<geometry_msgs::msg::TwistStamped>::PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::TwistStamped_"));
  EXPECT_EQ(MessageTraits<geometry_msgs::msg::PoseStamped>::PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::PoseStamped_"));
  EXPECT_EQ(MessageTraits<nav_msgs::msg::Odometry>::PubSubType().getName(),
            std::string("nav_msgs::msg::dds_::Odometry_"));
}

// --plant driver: runtime::DefaultRos2Robot, a holonomic robot in the world frame.
TEST_F(Ros2PlantTest, DefaultInterfaceCommandReachesTheRobotAndItsPoseComesBack) {
  auto agent = Make("mocam/agent/r1", kDomainRos2Plant);
  auto robot = Make("mocam/driver/r1", kDomainRos2Plant);
  CommandLog<geometry_msgs::msg::Twist> commands(robot, RobotCmdVelTopic("r1"));
  Writer<geometry_msgs::msg::PoseStamped> pose_writer(robot, RobotPoseTopic("r1"),
                                                      MeasuredPoseQos(milliseconds(100)).writer);
  const runtime::FleetRobot fleet_robot = runtime::DefaultRos2Robot("r1");
  const core::RobotBody body{core::Kinematics::kHolonomic, 2.0, nullptr};
  {
    services::Ros2Plant plant(agent, "r1", fleet_robot, body, {3.0, 4.0}, 0.0, milliseconds(300));
    EXPECT_EQ(plant.Describe(),
              "plant ros2 for r1 (holonomic): command /mocam/robot/r1/cmd_vel "
              "(rt/mocam/robot/r1/cmd_vel, geometry_msgs/msg/Twist, frame world); pose "
              "/mocam/robot/r1/pose (rt/mocam/robot/r1/pose, geometry_msgs/msg/PoseStamped, "
              "frame_id 'world', origin (0, 0, 0 rad))");
    ASSERT_TRUE(commands.WaitForMatched());
    ASSERT_TRUE(pose_writer.WaitForMatched(1, milliseconds(5000)));
    ASSERT_TRUE(
        Eventually([&] { return plant.command_readers() == 1 && plant.pose_writers() == 1; }));

    // No pose yet: the initial position, not fresh, and the reason says so.
    std::string why;
    EXPECT_FALSE(FreshNow(plant, &why));
    EXPECT_EQ(why, "no pose of r1 on /mocam/robot/r1/pose");
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(3.0, 4.0));

    // The command in m/s, world frame (a ros2 plant runs at time scale 1 only).
    plant.Command({0.25, -1.5}, 0.02);
    ASSERT_TRUE(Eventually([&] { return commands.size() >= 1; }));
    EXPECT_DOUBLE_EQ(commands.last().linear().x(), 0.25);
    EXPECT_DOUBLE_EQ(commands.last().linear().y(), -1.5);
    EXPECT_EQ(commands.last().linear().z(), 0.0);
    EXPECT_EQ(commands.last().angular().z(), 0.0);
    // Over the robot's max_speed 2: clamped, direction kept, and counted.
    plant.Command({3.0, 4.0}, 0.02);
    ASSERT_TRUE(Eventually([&] { return commands.size() >= 2; }));
    EXPECT_NEAR(commands.last().linear().x(), 1.2, 1e-12);
    EXPECT_NEAR(commands.last().linear().y(), 1.6, 1e-12);
    EXPECT_EQ(plant.clamped_commands(), 1u);

    // A pose in another frame is rejected; one in the world frame is the position.
    ASSERT_TRUE(pose_writer.Write(Pose(7.0, 8.0, "odom")));
    ASSERT_TRUE(Eventually([&] { return plant.poses_rejected() == 1; }));
    EXPECT_FALSE(FreshNow(plant, &why));
    EXPECT_EQ(why, "no pose of r1 on /mocam/robot/r1/pose (1 rejected: frame 'odom', not 'world')");
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(3.0, 4.0));
    ASSERT_TRUE(pose_writer.Write(Pose(std::nan(""), 8.0)));
    ASSERT_TRUE(Eventually([&] { return plant.poses_rejected() == 2; }));

    // Poses at 50 Hz for a while: fresh, and the position is the latest pose.
    for (int i = 1; i <= 10; ++i) {
      ASSERT_TRUE(pose_writer.Write(Pose(3.0 + 0.01 * i, 4.0)));
      std::this_thread::sleep_for(milliseconds(20));
    }
    const double last_x = 3.0 + 0.01 * 10;
    ASSERT_TRUE(Eventually([&] { return PositionNow(plant).x() == last_x; }));
    EXPECT_TRUE(FreshNow(plant, &why));
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(last_x, 4.0));
    EXPECT_EQ(HeadingNow(plant), 0.0);  // a holonomic robot has none

    // The robot goes silent: stale after the 300 ms timeout, with the age in the reason.
    const auto silent_since = std::chrono::steady_clock::now();
    ASSERT_TRUE(Eventually([&] { return !FreshNow(plant, nullptr); }, milliseconds(2000)));
    EXPECT_GE(Ms(std::chrono::steady_clock::now() - silent_since), 250.0);
    EXPECT_FALSE(FreshNow(plant, &why));
    EXPECT_EQ(why.rfind("pose of r1 on /mocam/robot/r1/pose is ", 0), 0u) << why;
    EXPECT_NE(why.find(" ms old (timeout 300 ms)"), std::string::npos) << why;
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(last_x, 4.0));  // the last measurement stays

    // It speaks again: fresh at once.
    ASSERT_TRUE(pose_writer.Write(Pose(3.2, 4.0)));
    ASSERT_TRUE(Eventually([&] { return FreshNow(plant, nullptr); }));
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(3.2, 4.0));
    // A period works on the pose it measured at its start: a newer one counts from the next.
    const std::uint64_t accepted = plant.poses_received();
    ASSERT_TRUE(pose_writer.Write(Pose(3.3, 4.0)));
    ASSERT_TRUE(Eventually([&] { return plant.poses_received() > accepted; }));
    EXPECT_EQ(plant.Position(), runtime::Vec2(3.2, 4.0));
    EXPECT_EQ(PositionNow(plant), runtime::Vec2(3.3, 4.0));
    plant.Command({1.0, 1.0}, 0.02);
    EXPECT_EQ(plant.failed_commands(), 0u);
    ASSERT_TRUE(Eventually([&] { return commands.last().linear().x() == 1.0; }));
  }
  // The agent's plant is gone: its last word is a zero command.
  ASSERT_TRUE(Eventually(
      [&] { return commands.last().linear().x() == 0.0 && commands.last().linear().y() == 0.0; }));
}

// A TurtleBot-like differential drive: TwistStamped in the body frame, Odometry in "odom", whose
// origin lies at (1, 2) in the world turned by π/2. The prey of paper scenario 2 made a unicycle.
TEST_F(Ros2PlantTest, BodyFrameTwistStampedAndOdometryWithAnOrigin) {
  auto agent = Make("mocam/agent/tb3", kDomainRos2Plant);
  auto robot = Make("tb3_1", kDomainRos2Plant);
  runtime::FleetRobot fleet_robot;
  fleet_robot.plant = runtime::PlantType::kRos2;
  fleet_robot.command = runtime::CommandInterface{
      "/tb3_1/cmd_vel", runtime::CommandType::kTwistStamped, runtime::CommandFrame::kBody, ""};
  fleet_robot.pose = runtime::PoseSource{"/tb3_1/odom", runtime::PoseType::kOdometry, "odom",
                                         runtime::Pose2{1.0, 2.0, M_PI / 2}};
  core::Scenario s = testing::UnicyclePaperScenario2();
  s.shadowees[0].max_speed = 0.26;
  s.shadowees[0].unicycle.look_ahead = 0.1;
  s.shadowees[0].unicycle.max_turn_rate = 1.82;
  CommandLog<geometry_msgs::msg::TwistStamped> commands(robot, "rt/tb3_1/cmd_vel");
  Writer<nav_msgs::msg::Odometry> odom_writer(robot, "rt/tb3_1/odom", MeasuredPoseQos().writer);
  {
    services::Ros2Plant plant(agent, "prey", fleet_robot, core::BodyOf(s, 0), {0.0, 0.0}, 0.0,
                              milliseconds(300));
    ASSERT_TRUE(commands.WaitForMatched());
    ASSERT_TRUE(odom_writer.WaitForMatched(1, milliseconds(5000)));
    ASSERT_TRUE(Eventually([&] { return plant.pose_writers() == 1; }));

    // In odom the robot is 1 m ahead along odom x, facing odom +x: in the world it stands at
    // (1, 3) facing +y (π/2), so its control point (ℓ = 0.1) is (1, 3.1).
    ASSERT_TRUE(odom_writer.Write(Odom(1.0, 0.0, 0.0)));
    ASSERT_TRUE(Eventually([&] { return plant.poses_received() == 1; }));
    EXPECT_TRUE(FreshNow(plant, nullptr));
    EXPECT_NEAR(PositionNow(plant).x(), 1.0, 1e-12);
    EXPECT_NEAR(PositionNow(plant).y(), 3.1, 1e-12);
    EXPECT_NEAR(HeadingNow(plant), M_PI / 2, 1e-12);

    // Control-point velocity u = (0.05, 0.2) at heading π/2: v = u · e(ψ) = 0.2,
    // ω = u · e⊥(ψ) / ℓ = −0.05 / 0.1 = −0.5.
    plant.Command({0.05, 0.2}, 0.02);
    ASSERT_TRUE(Eventually([&] { return commands.size() >= 1; }));
    geometry_msgs::msg::TwistStamped c = commands.last();
    EXPECT_NEAR(c.twist().linear().x(), 0.2, 1e-12);
    EXPECT_EQ(c.twist().linear().y(), 0.0);
    EXPECT_NEAR(c.twist().angular().z(), -0.5, 1e-12);
    EXPECT_EQ(c.header().frame_id(), "base_link");
    const double stamp_s = c.header().stamp().sec() + 1e-9 * c.header().stamp().nanosec();
    const double now_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    EXPECT_NEAR(stamp_s, now_s, 5.0);  // stamped now (wall clock)
    EXPECT_EQ(plant.clamped_commands(), 0u);

    // Wrong frame and a non-unit quaternion are rejected; the position stays.
    ASSERT_TRUE(odom_writer.Write(Odom(5.0, 5.0, 0.0, "map")));
    nav_msgs::msg::Odometry unset = Odom(5.0, 5.0, 0.0);
    unset.pose().pose().orientation().w(0.0);  // all zero: ROS 2's unset orientation
    ASSERT_TRUE(odom_writer.Write(unset));
    ASSERT_TRUE(Eventually([&] { return plant.poses_rejected() == 2; }));
    EXPECT_NEAR(PositionNow(plant).y(), 3.1, 1e-12);
    EXPECT_EQ(plant.poses_received(), 1u);

    // A real-time agent on this plant: with a fresh pose it commands; once the pose is stale it
    // holds, and the robot receives a zero command.
    const core::LyapunovFunction L(s);
    runtime::RealtimeAgent prey(L, 0, &plant, 0.3, 1.0);
    runtime::RobotSample hunter;
    hunter.robot = 1;
    hunter.r = 10.0;
    hunter.theta = M_PI / 2;
    hunter.position = {0.0, 10.0};
    hunter.heading = M_PI / 2;
    auto fresh_peer = [&](int) {
      return std::optional<runtime::PeerState>(runtime::PeerState{hunter, 0.01});
    };
    ASSERT_TRUE(odom_writer.Write(Odom(1.0, 0.0, 0.0)));
    ASSERT_TRUE(Eventually([&] { return plant.poses_received() == 2; }));
    runtime::RealtimeAgent::Tick tick = prey.Step(fresh_peer, 0.02, 0.02);
    ASSERT_FALSE(tick.holding) << tick.reason;
    ASSERT_TRUE(Eventually([&] { return commands.size() >= 2; }));
    c = commands.last();
    EXPECT_NE(c.twist().linear().x() == 0.0 && c.twist().angular().z() == 0.0, true);
    EXPECT_LE(std::abs(c.twist().linear().x()), 0.26 + 1e-12);
    EXPECT_LE(std::abs(c.twist().angular().z()), 1.82 + 1e-12);
    ASSERT_TRUE(Eventually([&] { return !FreshNow(plant, nullptr); }, milliseconds(2000)));
    tick = prey.Step(fresh_peer, 0.04, 0.02);
    EXPECT_TRUE(tick.holding);
    EXPECT_EQ(tick.reason.rfind("pose of prey on /tb3_1/odom is ", 0), 0u) << tick.reason;
    ASSERT_TRUE(Eventually([&] { return commands.size() >= 3; }));
    c = commands.last();
    EXPECT_EQ(c.twist().linear().x(), 0.0);
    EXPECT_EQ(c.twist().angular().z(), 0.0);

    // Moving again, then the plant is destroyed: zero.
    ASSERT_TRUE(odom_writer.Write(Odom(1.0, 0.0, 0.0)));
    ASSERT_TRUE(Eventually([&] { return FreshNow(plant, nullptr); }));
    plant.Command({0.05, 0.2}, 0.02);
    ASSERT_TRUE(Eventually([&] { return commands.last().twist().linear().x() > 0.0; }));
  }
  ASSERT_TRUE(Eventually([&] {
    const geometry_msgs::msg::TwistStamped c = commands.last();
    return c.twist().linear().x() == 0.0 && c.twist().angular().z() == 0.0;
  }));
}

TEST_F(Ros2PlantTest, ObservedRobotHasNoCommandWriterAndItsVelocityIsMeasured) {
  auto agent = Make("mocam/agent/walker", kDomainRos2Plant);
  auto robot = Make("walker", kDomainRos2Plant);
  runtime::FleetRobot fleet_robot;
  fleet_robot.plant = runtime::PlantType::kObserved;
  fleet_robot.pose = runtime::PoseSource{"/walker/pose", runtime::PoseType::kPoseStamped, "world",
                                         runtime::Pose2{}};
  // A reader on the topic a ros2 plant would command on: nothing must ever match it.
  CommandLog<geometry_msgs::msg::Twist> commands(robot, "rt/walker/cmd_vel");
  Writer<geometry_msgs::msg::PoseStamped> pose_writer(robot, "rt/walker/pose",
                                                      MeasuredPoseQos().writer);
  services::Ros2Plant plant(agent, "walker", fleet_robot,
                            core::RobotBody{core::Kinematics::kHolonomic, std::nullopt, nullptr},
                            {0.0, 0.0}, 0.0, milliseconds(300));
  EXPECT_TRUE(plant.observed());
  ASSERT_TRUE(pose_writer.WaitForMatched(1, milliseconds(5000)));
  EXPECT_EQ(plant.command_readers(), 0u);
  plant.Command({1.0, 1.0}, 0.02);  // nothing
  plant.Stop();
  // The robot walks along x at 0.5 m/s, poses stamped every 100 ms (the velocity is timed by
  // the stamps, not by when the poses happen to arrive).
  for (int i = 0; i <= 5; ++i) {
    geometry_msgs::msg::PoseStamped pose = Pose(0.05 * i, 1.0);
    pose.header().stamp().sec(1000);
    pose.header().stamp().nanosec(static_cast<std::uint32_t>(100000000 * i));
    ASSERT_TRUE(pose_writer.Write(pose));
    std::this_thread::sleep_for(milliseconds(20));
  }
  ASSERT_TRUE(Eventually([&] { return PositionNow(plant).x() == 0.05 * 5; }));
  plant.Measure();
  const runtime::Vec2 v = *plant.ObservedVelocity();
  EXPECT_NEAR(v.x(), 0.5, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  std::this_thread::sleep_for(milliseconds(200));
  EXPECT_EQ(commands.size(), 0u);
}

}  // namespace
}  // namespace mocam::dds::test
