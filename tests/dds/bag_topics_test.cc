// dds::PlanBagTopic and dds::BagQosOf: what the bag recorder records of a discovered writer.

#include "common/dds/bag_topics.h"

#include <gtest/gtest.h>

namespace mocam::dds {
namespace {

TEST(PlanBagTopicTest, RobotStateTopicIsRecordedUnderItsRosNames) {
  const BagTopicDecision d =
      PlanBagTopic("rt/mocam/robot/hunter_1/state", "mocam::msg::dds_::RobotState_");
  ASSERT_TRUE(d.plan.has_value());
  EXPECT_EQ(d.plan->topic.name, "/mocam/robot/hunter_1/state");
  EXPECT_EQ(d.plan->topic.type, "mocam/msg/RobotState");
  EXPECT_EQ(d.plan->topic.serialization_format, "cdr");
  EXPECT_TRUE(d.plan->topic.offered_qos.empty());
  EXPECT_EQ(d.plan->definition.topic_type, "mocam/msg/RobotState");
  EXPECT_EQ(d.plan->definition.encoding, "ros2msg");
  // The definition holds the type's own fields first.
  EXPECT_NE(d.plan->definition.text.find("robot_id"), std::string::npos);
  EXPECT_NE(d.plan->definition.text.find("sequence_number"), std::string::npos);
}

TEST(PlanBagTopicTest, RunTopicsAreRecorded) {
  const struct {
    const char* dds_topic;
    const char* dds_type;
    const char* ros_topic;
    const char* ros_type;
  } cases[] = {
      {"rt/mocam/scenario", "mocam::msg::dds_::Scenario_", "/mocam/scenario", "mocam/msg/Scenario"},
      {"rt/mocam/run_control", "mocam::msg::dds_::RunControl_", "/mocam/run_control",
       "mocam/msg/RunControl"},
      {"rt/mocam/process_status", "mocam::msg::dds_::ProcessStatus_", "/mocam/process_status",
       "mocam/msg/ProcessStatus"},
      {"rt/tb3_1/cmd_vel", "geometry_msgs::msg::dds_::TwistStamped_", "/tb3_1/cmd_vel",
       "geometry_msgs/msg/TwistStamped"},
      {"rt/mocam/robot/prey/cmd_vel", "geometry_msgs::msg::dds_::Twist_",
       "/mocam/robot/prey/cmd_vel", "geometry_msgs/msg/Twist"},
      {"rt/tb3_1/odom", "nav_msgs::msg::dds_::Odometry_", "/tb3_1/odom", "nav_msgs/msg/Odometry"},
      {"rt/mocap/omni_1/pose", "geometry_msgs::msg::dds_::PoseStamped_", "/mocap/omni_1/pose",
       "geometry_msgs/msg/PoseStamped"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.dds_topic);
    const BagTopicDecision d = PlanBagTopic(c.dds_topic, c.dds_type);
    ASSERT_TRUE(d.plan.has_value()) << ToString(d.skip);
    EXPECT_EQ(d.plan->topic.name, c.ros_topic);
    EXPECT_EQ(d.plan->topic.type, c.ros_type);
    EXPECT_FALSE(d.plan->definition.text.empty());
  }
}

TEST(PlanBagTopicTest, StageAndResumeTopicsAreInternal) {
  for (const char* topic : {"rt/mocam/robot/a/stage", "rt/mocam/robot/a/resume"}) {
    const BagTopicDecision d = PlanBagTopic(topic, "mocam::msg::dds_::RobotState_");
    EXPECT_FALSE(d.plan.has_value()) << topic;
    EXPECT_EQ(d.skip, BagSkip::kInternal) << topic;
  }
  // Only a robot's own: a ROS topic elsewhere that happens to end so is recorded.
  EXPECT_TRUE(PlanBagTopic("rt/other/stage", "geometry_msgs::msg::dds_::Twist_").plan);
}

TEST(PlanBagTopicTest, NonRosTopicsAndUnknownTypesAreSkipped) {
  BagTopicDecision d = PlanBagTopic("mocam/robot/a/state", "mocam::msg::dds_::RobotState_");
  EXPECT_FALSE(d.plan.has_value());
  EXPECT_EQ(d.skip, BagSkip::kNotRos);
  d = PlanBagTopic("rt/", "mocam::msg::dds_::RobotState_");
  EXPECT_EQ(d.skip, BagSkip::kNotRos);
  d = PlanBagTopic("rt/chatter", "std_msgs::msg::dds_::Unknown_");
  EXPECT_FALSE(d.plan.has_value());
  EXPECT_EQ(d.skip, BagSkip::kUnknownType);
  d = PlanBagTopic("rt/chatter", "NotARosType");
  EXPECT_EQ(d.skip, BagSkip::kUnknownType);
}

TEST(BagQosOfTest, EveryPolicyInRmwValues) {
  OfferedQos o;
  o.reliable = false;
  o.transient_local = true;
  o.deadline_ns = 500'000'000;
  o.lifespan_ns = -1;
  o.liveliness = OfferedQos::Liveliness::kManualByTopic;
  o.liveliness_lease_ns = 300'000'000;
  const bag::QosProfile q = BagQosOf(o);
  EXPECT_EQ(q.history, kRmwHistoryUnknown);
  EXPECT_EQ(q.depth, 0);
  EXPECT_EQ(q.reliability, kRmwBestEffort);
  EXPECT_EQ(q.durability, kRmwTransientLocal);
  EXPECT_EQ(q.deadline_ns, 500'000'000);
  EXPECT_EQ(q.lifespan_ns, -1);
  EXPECT_EQ(q.liveliness, kRmwLivelinessManualByTopic);
  EXPECT_EQ(q.liveliness_lease_duration_ns, 300'000'000);
  EXPECT_FALSE(q.avoid_ros_namespace_conventions);
}

TEST(BagQosOfTest, AllReliabilityDurabilityAndLivelinessCombinations) {
  for (bool reliable : {false, true}) {
    for (bool transient_local : {false, true}) {
      for (auto liveliness :
           {OfferedQos::Liveliness::kAutomatic, OfferedQos::Liveliness::kManualByParticipant,
            OfferedQos::Liveliness::kManualByTopic}) {
        OfferedQos o;
        o.reliable = reliable;
        o.transient_local = transient_local;
        o.liveliness = liveliness;
        const bag::QosProfile q = BagQosOf(o);
        EXPECT_EQ(q.reliability, reliable ? 1 : 2);
        EXPECT_EQ(q.durability, transient_local ? 1 : 2);
        const int want = liveliness == OfferedQos::Liveliness::kAutomatic             ? 1
                         : liveliness == OfferedQos::Liveliness::kManualByParticipant ? 2
                                                                                      : 3;
        EXPECT_EQ(q.liveliness, want);
        EXPECT_EQ(q.deadline_ns, -1);
        EXPECT_EQ(q.liveliness_lease_duration_ns, -1);
      }
    }
  }
}

}  // namespace
}  // namespace mocam::dds
