#pragma once

/// @file
/// What the bag recorder records of a discovered writer (docs/OUTPUTS.md, "The bag"): the bag
/// topic of its DDS topic and type (ROS name, ROS type, the type's embedded definition) and the
/// rosbag2 form of its offered QoS. Pure: no participant, no Fast DDS header.

#include <optional>
#include <string>
#include <string_view>

#include "common/bag/bag.h"
#include "common/dds/discovered_writer.h"

namespace mocam::dds {

/// A topic to record: its bag topic (without offered QoS yet) and its type's definition.
struct BagTopicPlan {
  bag::Topic topic;
  bag::MessageDefinition definition;
};

/// Why a discovered topic is not recorded.
enum class BagSkip {
  kNotRos,       ///< not a ROS 2 topic name (no "rt/" prefix): a DDS-only topic
  kInternal,     ///< a robot's lock-step stage or resume topic, internal to the run
  kUnknownType,  ///< a type with no ROS 2 name or no embedded definition
};

/// The bag topic of DDS topic `dds_topic` of DDS type `dds_type`, or why it is not recorded.
/// Recorded: every ROS 2 topic (rt/…) of a type whose definition mocam embeds
/// (ros2::ConcatenatedDefinition), but the robots' stage and resume topics
/// (rt/mocam/robot/<id>/stage, /resume), which are the run's own machinery: the committed
/// states are on the state topics.
struct BagTopicDecision {
  std::optional<BagTopicPlan> plan;
  BagSkip skip = BagSkip::kNotRos;  ///< when plan is empty
};
BagTopicDecision PlanBagTopic(std::string_view dds_topic, std::string_view dds_type);

/// Text of a BagSkip for logs, e.g. "a lock-step stage or resume topic".
const char* ToString(BagSkip skip);

/// The rosbag2 offered QoS profile of `offered`. Discovery does not carry history and depth: they
/// are recorded as rosbag2 records them from discovery, history 3 (unknown) and depth 0.
bag::QosProfile BagQosOf(const OfferedQos& offered);

/// rmw enum values (rmw/types.h) that bag::QosProfile holds.
inline constexpr int kRmwHistoryUnknown = 3;
inline constexpr int kRmwReliable = 1;
inline constexpr int kRmwBestEffort = 2;
inline constexpr int kRmwTransientLocal = 1;
inline constexpr int kRmwVolatile = 2;
inline constexpr int kRmwLivelinessAutomatic = 1;
inline constexpr int kRmwLivelinessManualByNode = 2;  // rmw's deprecated "by node"
inline constexpr int kRmwLivelinessManualByTopic = 3;

}  // namespace mocam::dds
