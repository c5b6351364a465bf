// The robot driver seam over DDS (services/dds/driver_plant.h): an agent's DriverPlant and a
// driver stand-in, each on its own participant. A command reaches the driver as a ROS 2 Twist
// (scaled to wall-clock m/s), the driver's pose comes back as Position(), and the plant is Fresh
// only while poses keep coming; a pose in another frame is rejected.

#include "services/dds/driver_plant.h"

#include <gtest/gtest.h>

#include <mutex>
#include <thread>

#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "tests/dds/dds_test_support.h"

namespace mocam::dds::test {
namespace {

using std::chrono::milliseconds;

/// This test's domain (tests/integration/driver_run.sh uses 231; 232, the port formula's last
/// domain, did not work: "Calculated port number is too high").
constexpr int kDomainDriverPlant = 230;

class DriverPlantTest : public ConfinedDdsTest {};

template <typename Predicate>
bool Eventually(Predicate p, milliseconds timeout = milliseconds(3000)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (p()) return true;
    std::this_thread::sleep_for(milliseconds(5));
  }
  return p();
}

geometry_msgs::msg::PoseStamped Pose(double x, double y, const std::string& frame = "world") {
  geometry_msgs::msg::PoseStamped pose;
  pose.header().frame_id(frame);
  pose.pose().position().x(x);
  pose.pose().position().y(y);
  pose.pose().orientation().w(1.0);
  return pose;
}

TEST_F(DriverPlantTest, TypesAreTheRos2Messages) {
  EXPECT_EQ(MessageTraits<geometry_msgs::msg::Twist>::PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::Twist_"));
  EXPECT_EQ(MessageTraits<geometry_msgs::msg::PoseStamped>::PubSubType().getName(),
            std::string("geometry_msgs::msg::dds_::PoseStamped_"));
}

TEST_F(DriverPlantTest, CommandReachesTheDriverAndItsPoseComesBack) {
  auto agent = Make("mocam/agent/r1", kDomainDriverPlant);
  auto driver = Make("mocam/driver/r1", kDomainDriverPlant);

  std::mutex mutex;
  std::vector<geometry_msgs::msg::Twist> commands;
  Reader<geometry_msgs::msg::Twist>::Callbacks callbacks;
  callbacks.on_sample = [&](const geometry_msgs::msg::Twist& t, const SampleMeta&) {
    std::lock_guard<std::mutex> lock(mutex);
    commands.push_back(t);
  };
  Reader<geometry_msgs::msg::Twist> command_reader(driver, RobotCmdVelTopic("r1"),
                                                   CmdVelQos().reader, std::move(callbacks));
  Writer<geometry_msgs::msg::PoseStamped> pose_writer(driver, RobotPoseTopic("r1"),
                                                      MeasuredPoseQos(milliseconds(100)).writer);
  auto received = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return commands.size();
  };
  {
    services::DriverPlant plant(agent, "r1", {3.0, 4.0}, /*time_scale=*/2.0, milliseconds(300));
    ASSERT_TRUE(command_reader.WaitForMatched(1, milliseconds(5000)));
    ASSERT_TRUE(pose_writer.WaitForMatched(1, milliseconds(5000)));
    ASSERT_TRUE(
        Eventually([&] { return plant.command_readers() == 1 && plant.pose_writers() == 1; }));

    // No pose yet: the initial position, not fresh, and the reason says so.
    std::string why;
    EXPECT_FALSE(plant.Fresh(&why));
    EXPECT_EQ(why, "no pose from the driver of r1");
    EXPECT_EQ(plant.Position(), runtime::Vec2(3.0, 4.0));

    // The command, m per scenario second, arrives in m/s of wall clock (time scale 2).
    plant.Command({0.25, -1.5}, 0.02);
    ASSERT_TRUE(Eventually([&] { return received() >= 1; }));
    {
      std::lock_guard<std::mutex> lock(mutex);
      EXPECT_DOUBLE_EQ(commands.back().linear().x(), 0.5);
      EXPECT_DOUBLE_EQ(commands.back().linear().y(), -3.0);
      EXPECT_EQ(commands.back().linear().z(), 0.0);
      EXPECT_EQ(commands.back().angular().z(), 0.0);
    }

    // A pose in another frame is rejected; one in the world frame is the position.
    ASSERT_TRUE(pose_writer.Write(Pose(7.0, 8.0, "odom")));
    ASSERT_TRUE(Eventually([&] { return plant.poses_rejected() == 1; }));
    EXPECT_FALSE(plant.Fresh(&why));
    EXPECT_EQ(why, "no pose from the driver of r1 (1 rejected: frame 'odom', not 'world')");
    EXPECT_EQ(plant.Position(), runtime::Vec2(3.0, 4.0));
    ASSERT_TRUE(pose_writer.Write(Pose(std::nan(""), 8.0)));
    ASSERT_TRUE(Eventually([&] { return plant.poses_rejected() == 2; }));

    // Poses at 50 Hz for a while: fresh, and the position is the latest pose.
    for (int i = 1; i <= 10; ++i) {
      ASSERT_TRUE(pose_writer.Write(Pose(3.0 + 0.01 * i, 4.0)));
      std::this_thread::sleep_for(milliseconds(20));
    }
    const double last_x = 3.0 + 0.01 * 10;
    ASSERT_TRUE(Eventually([&] { return plant.Position().x() == last_x; }));
    EXPECT_TRUE(plant.Fresh(&why));
    EXPECT_EQ(plant.Position(), runtime::Vec2(last_x, 4.0));
    EXPECT_GE(plant.poses_received(), 1u);

    // The driver goes silent: stale after the 300 ms timeout, with the age in the reason.
    const auto silent_since = std::chrono::steady_clock::now();
    ASSERT_TRUE(Eventually([&] { return !plant.Fresh(nullptr); }, milliseconds(2000)));
    EXPECT_GE(Ms(std::chrono::steady_clock::now() - silent_since), 250.0);
    EXPECT_FALSE(plant.Fresh(&why));
    EXPECT_EQ(why.rfind("pose from the driver of r1 is ", 0), 0u) << why;
    EXPECT_NE(why.find(" ms old (timeout 300 ms)"), std::string::npos) << why;
    EXPECT_EQ(plant.Position(), runtime::Vec2(last_x, 4.0));  // the last measurement stays

    // It speaks again: fresh at once.
    ASSERT_TRUE(pose_writer.Write(Pose(3.2, 4.0)));
    ASSERT_TRUE(Eventually([&] { return plant.Fresh(nullptr); }));
    EXPECT_EQ(plant.Position(), runtime::Vec2(3.2, 4.0));
    plant.Command({1.0, 1.0}, 0.02);
    EXPECT_EQ(plant.failed_commands(), 0u);
    ASSERT_TRUE(Eventually([&] {
      std::lock_guard<std::mutex> lock(mutex);
      return !commands.empty() && commands.back().linear().x() == 2.0;
    }));
  }
  // The agent's plant is gone: its last word is a zero command.
  ASSERT_TRUE(Eventually([&] {
    std::lock_guard<std::mutex> lock(mutex);
    return commands.back().linear().x() == 0.0 && commands.back().linear().y() == 0.0;
  }));
}

}  // namespace
}  // namespace mocam::dds::test
