// mocam's robot-facing endpoints and stock ROS 2 endpoints (QoS as rmw_fastrtps sets them for
// the default and sensor-data profiles, Humble and Jazzy) on one confined participant: the
// pairs the request/offered rules accept match on both sides and a sample passes; the pairs
// they refuse are reported incompatible for the predicted policy and never match.
// docs/DDS.md, "ROS 2 compatibility, checked".

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"
#include "tests/dds/dds_test_support.h"
#include "tests/ros2/ros2_qos.h"

namespace mocam::ros2wire {
namespace {

namespace fdds = eprosima::fastdds::dds;
using std::chrono::milliseconds;

/// This test's domain (docs/DDS.md, "ROS 2 compatibility, checked").
constexpr int kDomainRos2Qos = 217;
constexpr milliseconds kTimeout{5000};
// The deadline `mocam driver` offers at 50 Hz (three periods and a millisecond).
constexpr milliseconds kDriverDeadline{61};

// RTPS 2.2, 9.3.1.2: the entity kind (last octet of the entity id) of user endpoints; a keyed
// type would give WITH_KEY kinds (0x02, 0x07), which no ROS 2 endpoint has.
constexpr std::uint8_t kWriterNoKey = 0x03;
constexpr std::uint8_t kReaderNoKey = 0x04;

/// Set once from a Fast DDS thread, awaited by the test.
template <typename T>
class Latch {
 public:
  void Set(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_) value_ = value;
    cv_.notify_all();
  }
  std::optional<T> Wait(milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return value_.has_value(); });
    return value_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<T> value_;
};

geometry_msgs::msg::Twist Command() {
  geometry_msgs::msg::Twist t;
  t.linear().x(0.25);
  t.linear().y(-0.5);
  t.angular().z(1.25);
  return t;
}

// A long non-ASCII frame id: more than the 255 characters Fast DDS sizes unbounded strings for.
geometry_msgs::msg::PoseStamped Pose() {
  geometry_msgs::msg::PoseStamped p;
  p.header().stamp().sec(1766340000);
  p.header().stamp().nanosec(5);
  std::string frame = "wörld/";
  while (frame.size() < 1000) frame += "frame_";
  p.header().frame_id(frame);
  p.pose().position().x(1.5);
  p.pose().position().y(-2.25);
  p.pose().orientation().w(1.0);
  return p;
}

bool SameTwist(const geometry_msgs::msg::Twist& a, const geometry_msgs::msg::Twist& b) {
  return a.linear().x() == b.linear().x() && a.linear().y() == b.linear().y() &&
         a.angular().z() == b.angular().z();
}

bool SamePose(const geometry_msgs::msg::PoseStamped& a, const geometry_msgs::msg::PoseStamped& b) {
  return a.header().frame_id() == b.header().frame_id() &&
         a.header().stamp().sec() == b.header().stamp().sec() &&
         a.pose().position().x() == b.pose().position().x() &&
         a.pose().position().y() == b.pose().position().y();
}

class Ros2QosDdsTest : public dds::test::ConfinedDdsTest {
 protected:
  // One writer and one reader of Msg on a topic of their own: they match exactly when the
  // rules say so, and then `sample` passes; else both report the rules' first policy.
  template <typename Msg>
  void CheckPair(const std::string& what, const std::string& topic,
                 const fdds::DataWriterQos& writer_qos, const fdds::DataReaderQos& reader_qos,
                 const Msg& sample, bool (*same)(const Msg&, const Msg&),
                 std::optional<std::uint8_t> writer_kind, std::optional<std::uint8_t> reader_kind) {
    SCOPED_TRACE(what + " on " + topic);
    const std::vector<std::uint32_t> refused = IncompatiblePolicies(writer_qos, reader_qos);

    Latch<std::uint32_t> writer_incompatible, reader_incompatible;
    Latch<bool> received;
    typename dds::Writer<Msg>::Callbacks wc;
    wc.on_incompatible_qos = [&](const fdds::OfferedIncompatibleQosStatus& s) {
      writer_incompatible.Set(s.last_policy_id);
    };
    typename dds::Reader<Msg>::Callbacks rc;
    rc.on_incompatible_qos = [&](const fdds::RequestedIncompatibleQosStatus& s) {
      reader_incompatible.Set(s.last_policy_id);
    };
    rc.on_sample = [&](Msg& m, dds::SampleMeta&) {
      if (same(m, sample)) received.Set(true);
    };
    dds::Reader<Msg> reader(participant_, topic, reader_qos, std::move(rc));
    dds::Writer<Msg> writer(participant_, topic, writer_qos, std::move(wc));
    if (writer_kind) {
      EXPECT_EQ(writer.get()->guid().entityId.value[3], *writer_kind);
    }
    if (reader_kind) {
      EXPECT_EQ(reader.get()->guid().entityId.value[3], *reader_kind);
    }

    if (refused.empty()) {
      ASSERT_TRUE(writer.WaitForMatched(1, kTimeout)) << "on_publication_matched";
      ASSERT_TRUE(reader.WaitForMatched(1, kTimeout)) << "on_subscription_matched";
      EXPECT_EQ(writer.matched(), 1u);
      EXPECT_EQ(reader.matched(), 1u);
      ASSERT_TRUE(writer.Write(sample));
      EXPECT_TRUE(received.Wait(kTimeout).value_or(false)) << "the sample did not arrive";
    } else {
      const std::optional<std::uint32_t> w = writer_incompatible.Wait(kTimeout);
      const std::optional<std::uint32_t> r = reader_incompatible.Wait(kTimeout);
      ASSERT_TRUE(w.has_value() && r.has_value()) << "no incompatible-QoS report";
      EXPECT_EQ(dds::QosPolicyName(*w), dds::QosPolicyName(refused.front()));
      EXPECT_EQ(dds::QosPolicyName(*r), dds::QosPolicyName(refused.front()));
      EXPECT_EQ(writer.matched(), 0u);
      EXPECT_EQ(reader.matched(), 0u);
    }
  }

  void SetUp() override { participant_ = Make("mocam/test/ros2_qos", kDomainRos2Qos); }
  void TearDown() override {
    participant_.reset();
    dds::test::ConfinedDdsTest::TearDown();
  }

  std::shared_ptr<dds::Participant> participant_;
};

// The agent's endpoints (services/dds/driver_plant.cc) with stock ROS 2 ones, every profile:
// both match.
TEST_F(Ros2QosDdsTest, AgentEndpointsMatchStockRos2EndpointsOfEitherProfile) {
  int n = 0;
  for (Ros2Distro d : {Ros2Distro::kHumble, Ros2Distro::kJazzy}) {
    for (Ros2Profile p : {Ros2Profile::kDefault, Ros2Profile::kSensorData}) {
      const std::string profile = std::string(Name(d)) + " " + Name(p);
      const std::string robot = "agent" + std::to_string(n++);
      ASSERT_TRUE(IncompatiblePolicies(dds::CmdVelQos().writer, Ros2SubscriptionQos(p, d)).empty());
      CheckPair<geometry_msgs::msg::Twist>(
          "agent's cmd_vel writer, ROS 2 " + profile + " subscription",
          dds::RobotCmdVelTopic(robot), dds::CmdVelQos().writer, Ros2SubscriptionQos(p, d),
          Command(), SameTwist, kWriterNoKey, std::nullopt);
      ASSERT_TRUE(
          IncompatiblePolicies(Ros2PublisherQos(p, d), dds::MeasuredPoseQos().reader).empty());
      CheckPair<geometry_msgs::msg::PoseStamped>(
          "ROS 2 " + profile + " publisher, agent's pose reader", dds::RobotPoseTopic(robot),
          Ros2PublisherQos(p, d), dds::MeasuredPoseQos().reader, Pose(), SamePose, std::nullopt,
          kReaderNoKey);
    }
  }
}

// A simulated robot's endpoints (`mocam driver`, the ROS 2 robot simulator) with stock ROS 2
// ones: the pose writer matches both profiles; the reliable cmd_vel reader matches a default
// publisher and, as a stock robot's default subscription, not a sensor-data one.
TEST_F(Ros2QosDdsTest, SimulatedRobotEndpointsAgainstStockRos2Endpoints) {
  int n = 0;
  for (Ros2Distro d : {Ros2Distro::kHumble, Ros2Distro::kJazzy}) {
    for (Ros2Profile p : {Ros2Profile::kDefault, Ros2Profile::kSensorData}) {
      const std::string profile = std::string(Name(d)) + " " + Name(p);
      const std::string robot = "robot" + std::to_string(n++);
      ASSERT_TRUE(IncompatiblePolicies(dds::MeasuredPoseQos(kDriverDeadline).writer,
                                       Ros2SubscriptionQos(p, d))
                      .empty());
      ASSERT_EQ(IncompatiblePolicies(Ros2PublisherQos(p, d), dds::CmdVelQos().reader).empty(),
                p == Ros2Profile::kDefault);
      CheckPair<geometry_msgs::msg::PoseStamped>(
          "simulated robot's pose writer, ROS 2 " + profile + " subscription",
          dds::RobotPoseTopic(robot), dds::MeasuredPoseQos(kDriverDeadline).writer,
          Ros2SubscriptionQos(p, d), Pose(), SamePose, kWriterNoKey, std::nullopt);
      CheckPair<geometry_msgs::msg::Twist>(
          "ROS 2 " + profile + " publisher, simulated robot's cmd_vel reader",
          dds::RobotCmdVelTopic(robot), Ros2PublisherQos(p, d), dds::CmdVelQos().reader, Command(),
          SameTwist, std::nullopt, kReaderNoKey);
    }
  }
}

// ROS 2 endpoints sit in no partition; a mocam publisher or subscriber in one would match none,
// so the ROS 2 robot topics use the participant's partition-less pair whatever its team.
TEST_F(Ros2QosDdsTest, PublisherAndSubscriberHaveNoPartition) {
  EXPECT_TRUE(participant_->publisher(dds::EndpointScope::kRos2)->get_qos().partition().empty());
  EXPECT_TRUE(participant_->subscriber(dds::EndpointScope::kRos2)->get_qos().partition().empty());
  EXPECT_EQ(dds::MessageTraits<geometry_msgs::msg::Twist>::kScope, dds::EndpointScope::kRos2);
  EXPECT_EQ(dds::MessageTraits<geometry_msgs::msg::TwistStamped>::kScope,
            dds::EndpointScope::kRos2);
  EXPECT_EQ(dds::MessageTraits<geometry_msgs::msg::PoseStamped>::kScope, dds::EndpointScope::kRos2);
  EXPECT_EQ(dds::MessageTraits<nav_msgs::msg::Odometry>::kScope, dds::EndpointScope::kRos2);
}

}  // namespace
}  // namespace mocam::ros2wire
