// The QoS, type names and keys of mocam's robot-facing endpoints against ROS 2's default and
// sensor-data profiles as rmw_fastrtps puts them on the wire, by the DDS request/offered rules
// (no participant; ros2_qos_dds_test checks the same pairs on one). docs/DDS.md, "ROS 2
// compatibility, checked".

#include "tests/ros2/ros2_qos.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "common/dds/qos.h"
#include "idl/mocamPubSubTypes.h"

namespace mocam::ros2wire {
namespace {

namespace fdds = eprosima::fastdds::dds;
using std::chrono::milliseconds;

constexpr Ros2Profile kProfiles[] = {Ros2Profile::kDefault, Ros2Profile::kSensorData};
constexpr Ros2Distro kDistros[] = {Ros2Distro::kHumble, Ros2Distro::kJazzy};

// The deadline `mocam driver` offers at 50 Hz (three periods and a millisecond).
constexpr milliseconds kDriverDeadline{61};

TEST(Ros2QosTest, ProfilesAreRmwFastrtpsMapping) {
  for (Ros2Distro d : kDistros) {
    SCOPED_TRACE(Name(d));
    const fdds::DataWriterQos w = Ros2PublisherQos(Ros2Profile::kDefault, d);
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
    EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(w.history().depth, 10);
    const fdds::DataReaderQos r = Ros2SubscriptionQos(Ros2Profile::kSensorData, d);
    EXPECT_EQ(r.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
    EXPECT_EQ(r.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
    EXPECT_EQ(r.history().depth, 5);
    // "Default" durations: Fast DDS's own.
    EXPECT_EQ(w.deadline().period, eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(w.lifespan().duration, eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(w.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
    EXPECT_EQ(w.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(r.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(w.endpoint().history_memory_policy,
              eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
    EXPECT_EQ(w.data_sharing().kind(), fdds::OFF);
    EXPECT_EQ(w.representation().m_value.size(), d == Ros2Distro::kJazzy ? 1u : 0u);
    EXPECT_EQ(r.type_consistency().representation.m_value.size(),
              d == Ros2Distro::kJazzy ? 1u : 0u);
  }
}

// The rules themselves, on pairs whose outcome the DDS specification fixes.
TEST(Ros2QosTest, RulesAreRequestOffered) {
  const fdds::DataWriterQos reliable_w =
      Ros2PublisherQos(Ros2Profile::kDefault, Ros2Distro::kJazzy);
  const fdds::DataWriterQos best_effort_w =
      Ros2PublisherQos(Ros2Profile::kSensorData, Ros2Distro::kJazzy);
  const fdds::DataReaderQos reliable_r =
      Ros2SubscriptionQos(Ros2Profile::kDefault, Ros2Distro::kJazzy);
  const fdds::DataReaderQos best_effort_r =
      Ros2SubscriptionQos(Ros2Profile::kSensorData, Ros2Distro::kJazzy);
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, reliable_r)), "none");
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, best_effort_r)), "none");
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(best_effort_w, best_effort_r)), "none");
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(best_effort_w, reliable_r)), "RELIABILITY");

  fdds::DataReaderQos transient_r = reliable_r;
  transient_r.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, transient_r)), "DURABILITY");

  fdds::DataWriterQos deadline_w = reliable_w;
  deadline_w.deadline().period = dds::ToDuration(milliseconds(100));
  fdds::DataReaderQos deadline_r = reliable_r;
  deadline_r.deadline().period = dds::ToDuration(milliseconds(50));
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(deadline_w, reliable_r)), "none");
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, deadline_r)), "DEADLINE");
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(deadline_w, deadline_r)), "DEADLINE");

  fdds::DataReaderQos manual_r = reliable_r;
  manual_r.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, manual_r)), "LIVELINESS");
  fdds::DataReaderQos lease_r = reliable_r;
  lease_r.liveliness().lease_duration = dds::ToDuration(milliseconds(500));
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(reliable_w, lease_r)), "LIVELINESS");

  fdds::DataWriterQos xcdr2_w = reliable_w;
  xcdr2_w.representation().m_value = {fdds::XCDR2_DATA_REPRESENTATION};
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(xcdr2_w, reliable_r)), "DATA_REPRESENTATION");
  // No representation set (Humble, and every mocam endpoint) is XCDR1.
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(
                Ros2PublisherQos(Ros2Profile::kDefault, Ros2Distro::kHumble), reliable_r)),
            "none");
  fdds::DataWriterQos exclusive_w = reliable_w;
  exclusive_w.ownership().kind = fdds::EXCLUSIVE_OWNERSHIP_QOS;
  EXPECT_EQ(PolicyNames(IncompatiblePolicies(exclusive_w, reliable_r)), "OWNERSHIP");
}

// Every robot-facing endpoint of mocam and what it must match. The agent's cmd_vel writer and
// pose reader match a stock ROS 2 endpoint of either profile; so does the simulated robot's
// pose writer. The simulated robot's cmd_vel reader is reliable, as a stock robot's default
// subscription is, and like it does not match a best-effort (sensor-data) publisher.
TEST(Ros2QosTest, RobotFacingEndpointsAgainstRos2Profiles) {
  for (Ros2Distro d : kDistros) {
    for (Ros2Profile p : kProfiles) {
      SCOPED_TRACE(std::string(Name(d)) + ", " + Name(p) + " profile");
      const bool sensor = p == Ros2Profile::kSensorData;
      EXPECT_EQ(
          PolicyNames(IncompatiblePolicies(dds::CmdVelQos().writer, Ros2SubscriptionQos(p, d))),
          "none")
          << "agent's cmd_vel writer, ROS 2 subscription";
      EXPECT_EQ(
          PolicyNames(IncompatiblePolicies(Ros2PublisherQos(p, d), dds::MeasuredPoseQos().reader)),
          "none")
          << "agent's pose reader, ROS 2 publisher";
      EXPECT_EQ(PolicyNames(IncompatiblePolicies(dds::MeasuredPoseQos(kDriverDeadline).writer,
                                                 Ros2SubscriptionQos(p, d))),
                "none")
          << "simulated robot's pose writer, ROS 2 subscription";
      EXPECT_EQ(PolicyNames(IncompatiblePolicies(Ros2PublisherQos(p, d), dds::CmdVelQos().reader)),
                sensor ? "RELIABILITY" : "none")
          << "simulated robot's cmd_vel reader, ROS 2 publisher";
    }
  }
  // And mocam with itself.
  EXPECT_TRUE(IncompatiblePolicies(dds::CmdVelQos().writer, dds::CmdVelQos().reader).empty());
  EXPECT_TRUE(IncompatiblePolicies(dds::MeasuredPoseQos(kDriverDeadline).writer,
                                   dds::MeasuredPoseQos().reader)
                  .empty());
}

// A Header's frame_id is an unbounded string: a history of preallocated fixed-size payloads
// could not hold a long one (Fast DDS sizes them for 255-character strings).
TEST(Ros2QosTest, RobotFacingEndpointsReallocateTheirHistory) {
  const auto fixed = eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
  EXPECT_NE(dds::CmdVelQos().writer.endpoint().history_memory_policy, fixed);
  EXPECT_NE(dds::CmdVelQos().reader.endpoint().history_memory_policy, fixed);
  EXPECT_NE(dds::MeasuredPoseQos().writer.endpoint().history_memory_policy, fixed);
  EXPECT_NE(dds::MeasuredPoseQos().reader.endpoint().history_memory_policy, fixed);
}

// A keyed type would make Fast DDS announce the topic as WITH_KEY, which no ROS 2 endpoint
// matches (ROS 2 messages have no key).
TEST(Ros2QosTest, RobotFacingTypesAreUnkeyed) {
  EXPECT_FALSE(geometry_msgs::msg::TwistPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(geometry_msgs::msg::TwistStampedPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(geometry_msgs::msg::PoseStampedPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(nav_msgs::msg::OdometryPubSubType().m_isGetKeyDefined);
}

// The same for mocam's own topics, so that `ros2 topic echo` and `ros2 bag record` match them.
TEST(Ros2QosTest, MocamTypesAreUnkeyedWithRos2Names) {
  EXPECT_FALSE(msg::ScenarioPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::RobotStatePubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::RunControlPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::ProcessStatusPubSubType().m_isGetKeyDefined);
  EXPECT_STREQ(msg::ScenarioPubSubType().getName(), "mocam::msg::dds_::Scenario_");
  EXPECT_STREQ(msg::RobotStatePubSubType().getName(), "mocam::msg::dds_::RobotState_");
  EXPECT_STREQ(msg::RunControlPubSubType().getName(), "mocam::msg::dds_::RunControl_");
  EXPECT_STREQ(msg::ProcessStatusPubSubType().getName(), "mocam::msg::dds_::ProcessStatus_");
}

// The names DDS matches on: ROS 2's "<pkg>::msg::dds_::<Type>_".
TEST(Ros2QosTest, RobotFacingTypesHaveRos2Names) {
  EXPECT_STREQ(geometry_msgs::msg::TwistPubSubType().getName(), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(geometry_msgs::msg::TwistStampedPubSubType().getName(),
               "geometry_msgs::msg::dds_::TwistStamped_");
  EXPECT_STREQ(geometry_msgs::msg::PoseStampedPubSubType().getName(),
               "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(nav_msgs::msg::OdometryPubSubType().getName(), "nav_msgs::msg::dds_::Odometry_");
}

}  // namespace
}  // namespace mocam::ros2wire
