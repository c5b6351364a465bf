#pragma once

/// @file
/// The QoS of every mocam topic, writer and reader side together (docs/DDS.md gives the reasons).
///
/// | topic                      | reliability | durability      | history      | liveliness      |
/// |----------------------------|-------------|-----------------|--------------|-----------------|
/// | rt/mocam/scenario          | reliable    | transient local | keep last 1  | default         |
/// | rt/mocam/robot/<id>/state  | reliable    | transient local | keep last 32 | manual by topic,|
/// |                            |             |                 | (lock-step:  | lease 300 ms    |
/// |                            |             |                 | see below)   |                 |
/// | rt/mocam/robot/<id>/cmd_vel| reliable    | volatile        | keep last 1  | default         |
/// | rt/mocam/robot/<id>/pose   | best effort | volatile        | keep last 5  | default         |
/// | rt/mocam/run_control       | reliable    | transient local | keep last 8  | default         |
/// | rt/mocam/process_status    | reliable    | transient local | keep last 1  | automatic 500 ms|
/// |                            |             |                 | per writer;  | (StatusQos)     |
/// |                            |             |                 | readers 1024 |                 |
///
/// The state topic has deadline = RunSettings::stale_timeout on both sides; in lock-step its
/// writers keep the last 1024 samples and its readers keep all (StateQosForRun). Every reliable
/// writer heartbeats every 100 ms while samples are unacknowledged (Fast DDS default: 3 s),
/// which bounds the repair of a lost sample; lock-step state writers every 10 ms, real-time ones
/// every 2 control periods. Data-sharing is off on every topic but the state topics (RobotState
/// is keyless and bounded, as Fast DDS requires), and there only where the participant allows it
/// (LimitDataSharing; off by default, docs/DDS.md).

#include <chrono>
#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <optional>

#include "common/dds/identity.h"
#include "common/dds/run_settings.h"

namespace mocam::dds {

/// Writer and reader QoS of one topic; use both as they are, or the two sides may not match.
struct TopicQos {
  eprosima::fastdds::dds::DataWriterQos writer;
  eprosima::fastdds::dds::DataReaderQos reader;
};

/// Parameters of the robot state topic.
struct StateQosOptions {
  /// Offered (writer) and requested (reader) deadline: the reader's deadline-missed callback
  /// fires when a robot is silent this long (also for a live robot waiting in lock-step).
  /// Use RunSettings::stale_timeout, the same on every process, or the endpoints do not match.
  std::chrono::milliseconds deadline{500};
  /// Manual-by-topic liveliness lease: a killed robot process is noticed within about this
  /// long (its writes and Writer::AssertLiveliness assert it; docs/RELIABILITY.md asks for
  /// detection within 0.5 s).
  std::chrono::milliseconds liveliness_lease{300};
  /// Real time: keep last `depth` on both sides (the latest state matters). Lock-step: every
  /// sample must reach every reader; history and limits are kLockstepStateDepth (StateQosForRun).
  RunMode mode = RunMode::kRealtime;
  std::int32_t depth = 32;
};

/// Lock-step state history: writers keep the last 1024 samples, readers keep all, bounded by
/// it. runtime::RecorderWindow keeps an agent's unacknowledged backlog well inside it.
inline constexpr std::int32_t kLockstepStateDepth = 1024;

/// rt/mocam/scenario: a late-joining or restarted process receives the current scenario.
TopicQos ScenarioQos();
/// rt/mocam/robot/<id>/state.
TopicQos RobotStateQos(const StateQosOptions& options = {});

/// Who reads a state topic: a watcher that needs every sample (coordinator, recorder), or a
/// robot's controller.
enum class StateReaderUse { kWatch, kControl };

/// State topic QoS for a run (the writer side is the same for every use). Lock-step: every
/// stage sample must reach every reader (reliable, transient local, deep writer history,
/// keep-all bounded reader history, fast repair; the recorder paces the agents,
/// runtime::RecorderWindow). Real time: watchers read reliably; a controller reads best effort,
/// the newest state that arrived, never one held back behind a lost one.
TopicQos StateQosForRun(const RunSettings& run, StateReaderUse use = StateReaderUse::kWatch);
/// rt/mocam/run_control: the last 8 commands reach a late joiner, in order.
TopicQos RunControlQos();

/// Resume points (RobotResumeTopic): reliable, transient local, keep last 1, so a restarted
/// agent gets the latest at once.
TopicQos ResumeQos();
/// The most processes whose latest status a process-status reader holds at once: the depth of
/// its (unkeyed, shared) history.
inline constexpr std::int32_t kMaxStatusProcesses = 1024;
/// rt/mocam/process_status: the latest status of every process. Not keyed (ROS 2 tools match
/// only unkeyed topics): writers keep last 1 (one writer per process), readers keep the last
/// kMaxStatusProcesses samples of all writers together, so a late joiner gets every process's.
TopicQos ProcessStatusQos();

/// ProcessStatusQos with liveliness where it is watched: the writer of `writer_role` (nullopt:
/// the reader side). Only the recorder's status writer is watched (a lock-step agent stops
/// waiting for a recorder whose writer is lost; a robot's loss is seen on its state topic), so
/// only it keeps the automatic 500 ms lease; every other writer offers an infinite one, and
/// readers request an infinite one (an offered lease must not exceed the requested one). Why:
/// automatic liveliness costs every participant messages to every other, P² in all, which
/// overflowed the sockets of large runs on one host (docs/PERFORMANCE.md, "Scale on one host").
TopicQos StatusQos(std::optional<ProcessRole> writer_role);

/// rt/mocam/robot/<id>/cmd_vel (agent → robot driver): reliable, volatile, keep last 1. Only the
/// newest command matters (a superseded one is never repaired); volatile, so that a driver that
/// starts or restarts is never handed an old command; reliable on the writer so that it matches
/// ROS 2 subscribers of either reliability (ROS 2 default QoS is reliable, volatile). No
/// deadline or liveliness: a ROS 2 subscription requests none, and a driver must stop on its own
/// when commands stop (`mocam robot`: the fleet's simulated.cmd_timeout_ms).
TopicQos CmdVelQos();

/// rt/mocam/robot/<id>/pose (robot driver → agent): volatile, keep last 5. The reader is ROS 2's
/// sensor-data QoS, best effort: the newest pose, never one held back behind a lost one. The
/// writer is reliable, so that it matches ROS 2 subscribers of either reliability, as a stock
/// robot's reliable odometry publisher does (to a best-effort reader it sends best effort, and
/// keep last never blocks it). The reader requests no
/// deadline: a ROS 2 publisher offers none by default, and a requested deadline would not match
/// it (DEADLINE is request-offered: offered ≤ requested). The writer (`mocam robot`) offers
/// `writer_deadline` (zero: none), so that a driver that falls behind its rate reports it.
/// A silent driver is noticed by the agent from the age of the last pose it received
/// (services::DriverPlant::Fresh), which works with any publisher.
TopicQos MeasuredPoseQos(std::chrono::milliseconds writer_deadline = std::chrono::milliseconds(0));

/// Heartbeat period of the lock-step state writers: every agent waits for each stage sample of
/// its peers, so a lost one stalls the whole run until it is repaired (docs/RELIABILITY.md).
inline constexpr std::chrono::milliseconds kLockstepStateHeartbeat{10};

/// Control periods between two heartbeats of a real-time state writer (RealtimeStateRepair).
inline constexpr int kRealtimeHeartbeatPeriods = 2;

/// Loss repair of the lock-step state topic: heartbeat every kLockstepStateHeartbeat while a
/// sample is unacknowledged, and neither side delays its answer (Fast DDS waits 5 ms before
/// answering a heartbeat or an acknack, to merge answers).
void LockstepStateRepair(TopicQos* q);

/// Loss repair of the real-time state topic: one heartbeat every kRealtimeHeartbeatPeriods
/// control periods (`control_period`, wall clock; never faster than lock-step's), answers not
/// delayed. The repair traffic is then a fixed share of the data traffic at every control rate,
/// and answered only by the readers that need every sample (the recorder's and coordinator's,
/// reliable); the controllers read best effort and never answer.
/// A lost sample gets depth / kRealtimeHeartbeatPeriods chances of repair (16 for keep last 32)
/// before the writer's history lets it go.
void RealtimeStateRepair(TopicQos* q, std::chrono::nanoseconds control_period);

/// `qos` as a participant creates it: data-sharing turned off unless the participant allows it
/// (`allowed`: Participant::data_sharing, MOCAM_DDS_DATA_SHARING). dds::Writer and dds::Reader
/// apply it to every endpoint.
eprosima::fastdds::dds::DataWriterQos LimitDataSharing(eprosima::fastdds::dds::DataWriterQos qos,
                                                       bool allowed);
eprosima::fastdds::dds::DataReaderQos LimitDataSharing(eprosima::fastdds::dds::DataReaderQos qos,
                                                       bool allowed);

/// Name of a QoS policy id (IncompatibleQosStatus::last_policy_id), e.g. "DEADLINE".
const char* QosPolicyName(std::uint32_t policy_id);

/// A Fast DDS duration from a std::chrono duration (negative → 0).
eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds d);

}  // namespace mocam::dds
