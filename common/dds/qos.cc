#include "common/dds/qos.h"

#include <algorithm>
#include <cmath>

namespace mocam::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr std::chrono::milliseconds kHeartbeatPeriod{100};
constexpr std::chrono::milliseconds kDefaultLease{500};

// The policies every mocam topic shares: reliable, transient local, keep last `depth`.
TopicQos ReliableTransientLocal(std::int32_t depth) {
  TopicQos q;
  q.writer = fdds::DATAWRITER_QOS_DEFAULT;
  q.reader = fdds::DATAREADER_QOS_DEFAULT;
  q.writer.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.reader.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.writer.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.reader.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.writer.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.reader.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.writer.history().depth = depth;
  q.reader.history().depth = depth;
  q.writer.reliable_writer_qos().times.heartbeatPeriod = ToDuration(kHeartbeatPeriod);
  q.writer.data_sharing().off();
  q.reader.data_sharing().off();
  return q;
}

void AutomaticLiveliness(TopicQos* q, std::chrono::milliseconds lease) {
  for (fdds::LivelinessQosPolicy* l : {&q->writer.liveliness(), &q->reader.liveliness()}) {
    l->kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    l->lease_duration = ToDuration(lease);
  }
  // Fast DDS asserts automatic liveliness every announcement_period (< lease, ≤ 0.7 lease).
  q->writer.liveliness().announcement_period = ToDuration(lease / 2);
}

}  // namespace

eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds d) {
  if (d.count() < 0) d = std::chrono::nanoseconds(0);
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(d);
  const auto ns = d - s;
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(s.count()),
                                        static_cast<std::uint32_t>(ns.count()));
}

const char* QosPolicyName(std::uint32_t policy_id) {
  switch (policy_id) {
    case fdds::DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case fdds::DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case fdds::OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case fdds::LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case fdds::RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case fdds::DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case fdds::PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    default:
      return "other";
  }
}

TopicQos ScenarioQos() { return ReliableTransientLocal(1); }

TopicQos RobotStateQos(const StateQosOptions& options) {
  TopicQos q = ReliableTransientLocal(options.depth);
  // Manual by topic, not automatic: Fast DDS 2.9.1 asserts every automatic writer of a reader's
  // participant whenever any remote participant asserts its automatic writers (eProsima/Fast-DDS
  // #4373, fixed in 2.10+ by #4501), so a killed robot would stay "alive" while any other
  // process lived. A manual-by-topic writer is asserted by its own writes and
  // Writer::AssertLiveliness, per writer.
  for (fdds::LivelinessQosPolicy* l : {&q.writer.liveliness(), &q.reader.liveliness()}) {
    l->kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    l->lease_duration = ToDuration(options.liveliness_lease);
  }
  q.writer.deadline().period = ToDuration(options.deadline);
  q.reader.deadline().period = ToDuration(options.deadline);
  if (options.mode == RunMode::kLockstep) {
    // Every stage sample must reach every reader, the recorder and the coordinator included.
    //  * Writers: keep last, transient local, so that a reader matched a moment late (or
    //    restarted) still gets the samples it lacks. Not keep-all: a transient-local keep-all
    //    writer keeps even acknowledged samples for late joiners, so its history only grows
    //    and writes end up blocked.
    //  * Readers: keep all, bounded. A keep-last reader drops its oldest unread sample when
    //    full, whoever sent the new one: a flood of bad samples on a robot's topic would push
    //    the genuine ones out before the filter sees them. A full keep-all reader refuses the
    //    sample instead, does not acknowledge it, and the writer sends it again.
    //  * The type has no key (one topic per robot): a sample naming another robot goes into
    //    the same bounded cache and is taken and refused by the admission filter (wrong topic).
    //  * The recorder reports its progress and agents stay within runtime::RecorderWindow of
    //    it, so no writer drops a sample the recorder has not received (docs/DDS.md).
    q.writer.history().depth = kLockstepStateDepth;
    q.reader.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    for (fdds::ResourceLimitsQosPolicy* r :
         {&q.writer.resource_limits(), &q.reader.resource_limits()}) {
      r->max_samples = kLockstepStateDepth;
      r->max_instances = 1;
      r->max_samples_per_instance = kLockstepStateDepth;
      r->allocated_samples = 64;
    }
  } else {
    // Real time: the keyless topic is one instance; a misaddressed sample shares its history
    // and reaches the filter, which counts it.
    for (fdds::ResourceLimitsQosPolicy* r :
         {&q.writer.resource_limits(), &q.reader.resource_limits()}) {
      r->max_instances = 1;
      r->max_samples_per_instance = options.depth;
      r->max_samples = options.depth;
    }
  }
  // The one keyless, bounded type of the high-rate topics: data-sharing is allowed here (AUTO:
  // used between same-host endpoints that both allow it). A participant created without
  // data-sharing (ResolvedParticipantOptions::data_sharing, the default) turns it off in
  // dds::Writer and dds::Reader.
  q.writer.data_sharing().automatic();
  q.reader.data_sharing().automatic();
  return q;
}

TopicQos StateQosForRun(const RunSettings& run, StateReaderUse use) {
  StateQosOptions options;
  options.deadline = run.stale_timeout;
  options.mode = run.mode;
  TopicQos q = RobotStateQos(options);
  // Repair (LockstepStateRepair, RealtimeStateRepair; docs/DDS.md). Lock-step: every agent
  // waits for each stage sample of its peers, so a lost one is repaired within ~10 ms. Real
  // time: a keep-last writer lets a sample go `depth` control periods after writing it, so the
  // repair period is counted in control periods too, not in milliseconds.
  if (run.mode == RunMode::kRealtime && run.control_rate_hz > 0 &&
      std::isfinite(run.control_rate_hz)) {
    RealtimeStateRepair(&q, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::duration<double>(1.0 / run.control_rate_hz)));
  } else {
    LockstepStateRepair(&q);
  }
  if (run.mode == RunMode::kRealtime && use == StateReaderUse::kControl) {
    // A reliable reader delivers in order: one lost sample holds back every newer one until
    // the writer's next heartbeat repairs it, and the controller would act on a state that
    // old. Best effort hands it the newest sample that arrived, as ROS 2's sensor-data profile
    // does; the requested policies (best effort, volatile) are below the offered ones, so it
    // matches the same writers as the reliable watchers, which still receive every sample.
    q.reader.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    q.reader.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  }
  return q;
}

void LockstepStateRepair(TopicQos* q) {
  q->writer.reliable_writer_qos().times.heartbeatPeriod = ToDuration(kLockstepStateHeartbeat);
  q->writer.reliable_writer_qos().times.nackResponseDelay = ToDuration({});
  q->reader.reliable_reader_qos().times.heartbeatResponseDelay = ToDuration({});
}

void RealtimeStateRepair(TopicQos* q, std::chrono::nanoseconds control_period) {
  const std::chrono::nanoseconds period = std::max<std::chrono::nanoseconds>(
      control_period * kRealtimeHeartbeatPeriods, kLockstepStateHeartbeat);
  q->writer.reliable_writer_qos().times.heartbeatPeriod = ToDuration(period);
  q->writer.reliable_writer_qos().times.nackResponseDelay = ToDuration({});
  q->reader.reliable_reader_qos().times.heartbeatResponseDelay = ToDuration({});
}

fdds::DataWriterQos LimitDataSharing(fdds::DataWriterQos qos, bool allowed) {
  if (!allowed) qos.data_sharing().off();
  return qos;
}

fdds::DataReaderQos LimitDataSharing(fdds::DataReaderQos qos, bool allowed) {
  if (!allowed) qos.data_sharing().off();
  return qos;
}

TopicQos RunControlQos() { return ReliableTransientLocal(8); }

TopicQos ResumeQos() { return ReliableTransientLocal(1); }

TopicQos ProcessStatusQos() {
  TopicQos q = ReliableTransientLocal(1);
  AutomaticLiveliness(&q, kDefaultLease);
  // Unkeyed (rmw_fastrtps matches only unkeyed topics): each process has its own writer, whose
  // keep last 1 is that process's latest status. A reader shares one history among all writers,
  // so it keeps one sample per process: a late joiner is handed every process's latest at once.
  q.writer.resource_limits().max_instances = 1;
  q.writer.resource_limits().max_samples_per_instance = 1;
  q.writer.resource_limits().max_samples = 1;
  q.reader.history().depth = kMaxStatusProcesses;
  q.reader.resource_limits().max_instances = 1;
  q.reader.resource_limits().max_samples_per_instance = kMaxStatusProcesses;
  q.reader.resource_limits().max_samples = kMaxStatusProcesses;
  return q;
}

TopicQos StatusQos(std::optional<ProcessRole> writer_role) {
  TopicQos q = ProcessStatusQos();
  q.reader.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  if (writer_role != ProcessRole::kRecorder) {
    q.writer.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
    q.writer.liveliness().announcement_period = eprosima::fastrtps::c_TimeInfinite;
  }
  return q;
}

TopicQos CmdVelQos() {
  TopicQos q = ReliableTransientLocal(1);
  q.writer.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.reader.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  return q;
}

TopicQos MeasuredPoseQos(std::chrono::milliseconds writer_deadline) {
  TopicQos q = ReliableTransientLocal(5);
  q.reader.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.writer.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.reader.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  if (writer_deadline.count() > 0) q.writer.deadline().period = ToDuration(writer_deadline);
  return q;
}

}  // namespace mocam::dds
