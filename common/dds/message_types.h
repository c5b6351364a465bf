#pragma once

/// @file
/// Which generated PubSubType serialises which message (used by Writer<Msg> and Reader<Msg>).

#include "idl/mocamPubSubTypes.h"

namespace mocam::dds {

template <typename Msg>
struct MessageTraits;  // specialised for every top-level message of idl/mocam.idl

template <>
struct MessageTraits<msg::Scenario> {
  using PubSubType = msg::ScenarioPubSubType;
};
template <>
struct MessageTraits<msg::RobotState> {
  using PubSubType = msg::RobotStatePubSubType;
};
template <>
struct MessageTraits<msg::RunControl> {
  using PubSubType = msg::RunControlPubSubType;
};
template <>
struct MessageTraits<msg::ProcessStatus> {
  using PubSubType = msg::ProcessStatusPubSubType;
};
// The robot driver seam: ROS 2's own messages (idl/mocam.idl).
template <>
struct MessageTraits<geometry_msgs::msg::Twist> {
  using PubSubType = geometry_msgs::msg::TwistPubSubType;
};
template <>
struct MessageTraits<geometry_msgs::msg::PoseStamped> {
  using PubSubType = geometry_msgs::msg::PoseStampedPubSubType;
};

}  // namespace mocam::dds
