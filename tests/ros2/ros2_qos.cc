#include "tests/ros2/ros2_qos.h"

#include "common/dds/qos.h"

namespace mocam::ros2wire {

namespace fdds = eprosima::fastdds::dds;

namespace {

struct Profile {
  fdds::HistoryQosPolicyKind history;
  std::int32_t depth;
  fdds::ReliabilityQosPolicyKind reliability;
  fdds::DurabilityQosPolicyKind durability;
};

Profile Of(Ros2Profile profile) {
  switch (profile) {
    case Ros2Profile::kSensorData:
      return {fdds::KEEP_LAST_HISTORY_QOS, 5, fdds::BEST_EFFORT_RELIABILITY_QOS,
              fdds::VOLATILE_DURABILITY_QOS};
    case Ros2Profile::kDefault:
    default:
      return {fdds::KEEP_LAST_HISTORY_QOS, 10, fdds::RELIABLE_RELIABILITY_QOS,
              fdds::VOLATILE_DURABILITY_QOS};
  }
}

// rmw_fastrtps_shared_cpp/src/qos.cpp, fill_entity_qos_from_profile: the depth is raised to the
// profile's, never lowered; the "default" (unspecified) durations are not touched.
template <typename EntityQos>
void FillFromProfile(Ros2Profile profile, EntityQos* q) {
  const Profile p = Of(profile);
  q->history().kind = p.history;
  q->durability().kind = p.durability;
  q->reliability().kind = p.reliability;
  if (q->history().depth < p.depth) q->history().depth = p.depth;
}

// DATA_REPRESENTATION: an empty list stands for XCDR1 (DDS-XTypes 7.6.3.1.1).
fdds::DataRepresentationId_t WriterRepresentation(const fdds::DataWriterQos& w) {
  const auto& v = w.representation().m_value;
  return v.empty() ? fdds::XCDR_DATA_REPRESENTATION : v.front();
}

bool ReaderAccepts(const fdds::DataReaderQos& r, fdds::DataRepresentationId_t id) {
  const auto& v = r.type_consistency().representation.m_value;
  if (v.empty()) return id == fdds::XCDR_DATA_REPRESENTATION;
  for (fdds::DataRepresentationId_t accepted : v) {
    if (accepted == id) return true;
  }
  return false;
}

}  // namespace

const char* Name(Ros2Profile profile) {
  return profile == Ros2Profile::kSensorData ? "sensor-data" : "default";
}

const char* Name(Ros2Distro distro) { return distro == Ros2Distro::kJazzy ? "jazzy" : "humble"; }

fdds::DataWriterQos Ros2PublisherQos(Ros2Profile profile, Ros2Distro distro) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  q.publish_mode().kind = eprosima::fastrtps::SYNCHRONOUS_PUBLISH_MODE;
  q.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  q.data_sharing().off();
  FillFromProfile(profile, &q);
  if (distro == Ros2Distro::kJazzy) {
    q.representation().m_value.clear();
    q.representation().m_value.push_back(fdds::XCDR_DATA_REPRESENTATION);
  }
  return q;
}

fdds::DataReaderQos Ros2SubscriptionQos(Ros2Profile profile, Ros2Distro distro) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  q.data_sharing().off();
  FillFromProfile(profile, &q);
  if (distro == Ros2Distro::kJazzy) {
    q.type_consistency().representation.m_value.clear();
    q.type_consistency().representation.m_value.push_back(fdds::XCDR_DATA_REPRESENTATION);
  }
  return q;
}

std::vector<std::uint32_t> IncompatiblePolicies(const fdds::DataWriterQos& offered,
                                                const fdds::DataReaderQos& requested) {
  std::vector<std::uint32_t> out;
  // BEST_EFFORT < RELIABLE in the DDS order (Fast DDS numbers them 1 and 2).
  if (offered.reliability().kind == fdds::BEST_EFFORT_RELIABILITY_QOS &&
      requested.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS) {
    out.push_back(fdds::RELIABILITY_QOS_POLICY_ID);
  }
  // VOLATILE < TRANSIENT_LOCAL < TRANSIENT < PERSISTENT, numbered so in Fast DDS.
  if (offered.durability().kind < requested.durability().kind) {
    out.push_back(fdds::DURABILITY_QOS_POLICY_ID);
  }
  if (offered.deadline().period > requested.deadline().period) {
    out.push_back(fdds::DEADLINE_QOS_POLICY_ID);
  }
  // AUTOMATIC < MANUAL_BY_PARTICIPANT < MANUAL_BY_TOPIC, numbered so in Fast DDS.
  if (offered.liveliness().kind < requested.liveliness().kind ||
      offered.liveliness().lease_duration > requested.liveliness().lease_duration) {
    out.push_back(fdds::LIVELINESS_QOS_POLICY_ID);
  }
  if (offered.ownership().kind != requested.ownership().kind) {
    out.push_back(fdds::OWNERSHIP_QOS_POLICY_ID);
  }
  if (offered.destination_order().kind < requested.destination_order().kind) {
    out.push_back(fdds::DESTINATIONORDER_QOS_POLICY_ID);
  }
  if (!ReaderAccepts(requested, WriterRepresentation(offered))) {
    out.push_back(fdds::DATAREPRESENTATION_QOS_POLICY_ID);
  }
  return out;
}

std::string PolicyNames(const std::vector<std::uint32_t>& ids) {
  if (ids.empty()) return "none";
  std::string out;
  for (std::uint32_t id : ids) {
    if (!out.empty()) out += ", ";
    out += dds::QosPolicyName(id);
  }
  return out;
}

}  // namespace mocam::ros2wire
