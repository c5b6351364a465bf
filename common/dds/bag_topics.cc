#include "common/dds/bag_topics.h"

#include "common/ros2/definitions.h"

namespace mocam::dds {
namespace {

bool EndsWith(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

bool IsInternalRobotTopic(std::string_view dds_topic) {
  constexpr std::string_view kRobotPrefix = "rt/mocam/robot/";
  if (dds_topic.substr(0, kRobotPrefix.size()) != kRobotPrefix) return false;
  return EndsWith(dds_topic, "/stage") || EndsWith(dds_topic, "/resume");
}

}  // namespace

BagTopicDecision PlanBagTopic(std::string_view dds_topic, std::string_view dds_type) {
  BagTopicDecision d;
  const std::optional<std::string> ros_topic = ros2::RosTopicOfDdsTopic(dds_topic);
  if (!ros_topic) {
    d.skip = BagSkip::kNotRos;
    return d;
  }
  if (IsInternalRobotTopic(dds_topic)) {
    d.skip = BagSkip::kInternal;
    return d;
  }
  const std::optional<std::string> ros_type = ros2::RosTypeOfDdsType(dds_type);
  std::optional<std::string> text;
  if (ros_type) text = ros2::ConcatenatedDefinition(*ros_type);
  if (!text) {
    d.skip = BagSkip::kUnknownType;
    return d;
  }
  BagTopicPlan plan;
  plan.topic.name = *ros_topic;
  plan.topic.type = *ros_type;
  plan.definition.topic_type = *ros_type;
  plan.definition.text = std::move(*text);
  d.plan = std::move(plan);
  return d;
}

const char* ToString(BagSkip skip) {
  switch (skip) {
    case BagSkip::kNotRos:
      return "not a ROS 2 topic name";
    case BagSkip::kInternal:
      return "a lock-step stage or resume topic";
    case BagSkip::kUnknownType:
      return "a type without an embedded ROS 2 definition";
  }
  return "?";
}

bag::QosProfile BagQosOf(const OfferedQos& offered) {
  bag::QosProfile q;
  q.history = kRmwHistoryUnknown;
  q.depth = 0;
  q.reliability = offered.reliable ? kRmwReliable : kRmwBestEffort;
  q.durability = offered.transient_local ? kRmwTransientLocal : kRmwVolatile;
  q.deadline_ns = offered.deadline_ns;
  q.lifespan_ns = offered.lifespan_ns;
  switch (offered.liveliness) {
    case OfferedQos::Liveliness::kAutomatic:
      q.liveliness = kRmwLivelinessAutomatic;
      break;
    case OfferedQos::Liveliness::kManualByParticipant:
      q.liveliness = kRmwLivelinessManualByNode;
      break;
    case OfferedQos::Liveliness::kManualByTopic:
      q.liveliness = kRmwLivelinessManualByTopic;
      break;
  }
  q.liveliness_lease_duration_ns = offered.liveliness_lease_ns;
  return q;
}

}  // namespace mocam::dds
