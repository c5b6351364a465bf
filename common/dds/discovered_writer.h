#pragma once

/// @file
/// A remote DataWriter as discovery describes it (topic, type, offered QoS), in plain types: what
/// the bag recorder subscribes to and records as a topic's offered QoS (docs/OUTPUTS.md, "The
/// bag"). No Fast DDS header.

#include <cstdint>
#include <string>

#include "common/dds/guid.h"

namespace mocam::dds {

/// The QoS a writer offers, as far as discovery carries it. History and depth are not among
/// them: DDS does not announce a writer's history.
struct OfferedQos {
  enum class Liveliness { kAutomatic, kManualByParticipant, kManualByTopic };
  bool reliable = true;
  bool transient_local = false;   ///< transient local or stronger
  std::int64_t deadline_ns = -1;  ///< -1: infinite
  std::int64_t lifespan_ns = -1;
  Liveliness liveliness = Liveliness::kAutomatic;
  std::int64_t liveliness_lease_ns = -1;
};

struct DiscoveredWriter {
  Guid guid{};
  std::string topic;  ///< DDS name, e.g. "rt/mocam/robot/a/state"
  std::string type;   ///< DDS name, e.g. "mocam::msg::dds_::RobotState_"
  OfferedQos qos;
  bool alive = true;  ///< false: the writer was removed or its participant lost
};

}  // namespace mocam::dds
