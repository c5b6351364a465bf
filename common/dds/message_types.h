#pragma once

/// @file
/// Which generated PubSubType serialises which message, and in which partition its endpoints
/// live (used by Writer<Msg> and Reader<Msg>).

#include <fastdds/dds/topic/TypeSupport.hpp>
#include <mutex>
#include <string_view>

#include "idl/mocamPubSubTypes.h"

namespace mocam::dds {

/// Where the endpoints of a message type live (Participant::publisher, subscriber).
enum class EndpointScope {
  /// mocam's own topics: in the partition of the participant's team, so that several teams
  /// share a domain without hearing each other.
  kTeam,
  /// ROS 2 robots' topics (cmd_vel, poses): in the default (empty) partition, the only one
  /// rmw_fastrtps uses; they are matched to a robot by topic name alone.
  kRos2,
};

/// The scope of a topic of registered type name `dds_type` whose message type mocam may not know
/// (a bag's topic on replay): mocam's own types (`mocam::msg::…`) in the team's partition, every
/// other type, as ROS 2's, in the default one.
inline EndpointScope ScopeOfDdsType(std::string_view dds_type) {
  return dds_type.rfind("mocam::msg::", 0) == 0 ? EndpointScope::kTeam : EndpointScope::kRos2;
}

template <typename Msg>
struct MessageTraits;  // specialised for every top-level message of idl/mocam.idl

template <>
struct MessageTraits<msg::Scenario> {
  using PubSubType = msg::ScenarioPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kTeam;
};
template <>
struct MessageTraits<msg::RobotState> {
  using PubSubType = msg::RobotStatePubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kTeam;
};
template <>
struct MessageTraits<msg::RunControl> {
  using PubSubType = msg::RunControlPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kTeam;
};
template <>
struct MessageTraits<msg::ProcessStatus> {
  using PubSubType = msg::ProcessStatusPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kTeam;
};
// ROS 2 robots: ROS 2's own messages (idl/mocam.idl).
template <>
struct MessageTraits<geometry_msgs::msg::Twist> {
  using PubSubType = geometry_msgs::msg::TwistPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kRos2;
};
template <>
struct MessageTraits<geometry_msgs::msg::PoseStamped> {
  using PubSubType = geometry_msgs::msg::PoseStampedPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kRos2;
};
template <>
struct MessageTraits<geometry_msgs::msg::TwistStamped> {
  using PubSubType = geometry_msgs::msg::TwistStampedPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kRos2;
};
template <>
struct MessageTraits<nav_msgs::msg::Odometry> {
  using PubSubType = nav_msgs::msg::OdometryPubSubType;
  static constexpr EndpointScope kScope = EndpointScope::kRos2;
};

/// A generated PubSubType whose getKey may be called from several threads at once.
///
/// fastddsgen's getKey serialises the key into a buffer and an MD5 state that are members of
/// the PubSubType object, and a participant's readers and writers of a type all share the one
/// registered object. Two threads computing a key at once (a write on an agent's own thread, a
/// sample on a Fast DDS receive thread, two receive threads) then garble each other's
/// instance handle: a reader with max_instances 1 (lock-step) rejects the sample as a new
/// instance, and acknowledges it, so it is lost for good; a writer fails the write with
/// TIMEOUT. One uncontended lock per key prevents it; ctest
/// bench.exchange_paper1_main_thread_writes (`dds_bench exchange --main-thread-writes`) keeps it
/// so, and docs/PERFORMANCE.md has the figures. No mocam type has a key today (ROS 2 tools match
/// only unkeyed topics; docs/DDS.md), so Fast DDS never calls it; it guards any keyed type added.
template <typename PubSubType>
class KeySafeType : public PubSubType {
 public:
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return PubSubType::getKey(data, handle, force_md5);
  }

 private:
  std::mutex mutex_;
};

/// The type support that readers and writers of `Msg` register (KeySafeType).
template <typename Msg>
eprosima::fastdds::dds::TypeSupport MakeTypeSupport() {
  return eprosima::fastdds::dds::TypeSupport(
      new KeySafeType<typename MessageTraits<Msg>::PubSubType>());
}

}  // namespace mocam::dds
