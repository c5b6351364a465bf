#pragma once

/// @file
/// The agent's shell (services/dds/agent_service.h runs it): reads samples, hands them to the
/// runtime's policies, and writes what they decide.

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/core/lyapunov.h"
#include "common/core/robot_ids.h"
#include "common/dds/conversions.h"
#include "common/dds/qos.h"
#include "common/log/log.h"
#include "common/runtime/fleet.h"
#include "common/runtime/lockstep_session.h"
#include "common/runtime/start_gate.h"
#include "services/dds/admission_report.h"
#include "services/dds/agent_service.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/ros2_plant.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/state_readers.h"
#include "services/dds/state_writer.h"
#include "services/dds/status_writer.h"
#include "services/dds/wait_for_scenario.h"
#include "services/dds/wall_clock.h"

namespace mocam::services {

/// Everything an agent holds once it knows its scenario: the DDS endpoints, and the runtime's
/// policies they feed (runtime::StartGate, LockstepSession, RealtimeAgent, ControlPeriods).
class Agent {
 public:
  /// `embodiment`: how the robot is embodied (its fleet entry; `plant: sim` simulates it here,
  /// ros2 and observed make a Ros2Plant before READY, so that its pose is there at START).
  Agent(const std::shared_ptr<dds::Participant>& participant, dds::ScenarioAndRun run, int robot,
        StatusWriter* status, Inbox* inbox, const runtime::FleetRobot& embodiment);

  /// The readers go first: their callbacks use everything else. (Not under mutex_: ~Reader
  /// waits for running callbacks, which may wait for mutex_.)
  ~Agent() { readers_.reset(); }
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// Handles every event in `events`; false once the run is over.
  bool HandleAll(std::vector<InboxEvent>* events);

  /// The exit status of a run that is over: 0 after DONE, 1 after STOP.
  int exit_status();

  int Run();

 private:
  /// A peer's sample or stage point, on the Fast DDS thread that received it. Once a lock-step
  /// run is under way it also takes every step the sample completes and publishes it, so a
  /// stage costs one hand-off between processes and none inside one (docs/PERFORMANCE.md).
  void OnArrival(InboxEvent& event);

  /// Handles one event; returns false once the run is over (DONE or STOP). Under mutex_.
  bool Handle(InboxEvent& event);

  /// HandleAll, under mutex_.
  bool HandleAllLocked(std::vector<InboxEvent>* events);

  /// Until every peer's writer is matched and START has arrived, or, rejoining a run under
  /// way, a resume point has (runtime::StartGate). False if the run ended first.
  bool WaitUntilStarted();

  int RunLockstep();
  int RunRealtime();

  struct Latest {
    runtime::RobotSample sample;
    std::chrono::steady_clock::time_point received;
  };

  /// Publishes one state. A write can fail under load (Fast DDS returns TIMEOUT when the
  /// transport does not take the sample within max_blocking_time); it is never retried here, so
  /// that the loop stays responsive (DONE, STOP, signals): a lock-step agent sends its last step
  /// again (LockstepSession), a real-time agent publishes a newer state next period.
  bool Publish(const runtime::RobotSample& sample, dds::Health health = dds::Health::kOk,
               const std::string& reason = "");

  /// A resume point from the coordinator (runtime::AdmitResumePoint); the first one admitted
  /// is kept.
  void OnResumePoint(const ResumeArrival& point);

  /// The recorder's status: its progress moves the window; its end releases it.
  void OnStatus(const msg::ProcessStatus& status);

  void NoteRejection(dds::RejectCause cause, const std::string& topic_robot, bool stage_topic);

  /// Rejected peer samples by cause, both topics.
  dds::RejectCounts Rejected() const;

  void ReportRejections() const;

  // Set in the constructor, then read-only:
  dds::ScenarioAndRun run_;
  const core::Scenario& scenario_;
  const int robot_;
  const std::string id_;
  const bool lockstep_;
  const core::LyapunovFunction L_;
  const dds::TopicQos qos_;
  StatusWriter* status_;
  Inbox* inbox_;
  // Everything below is used by the service thread and the Fast DDS threads that deliver
  // state samples (OnArrival): under mutex_ (but readers_ itself, see ~Agent).
  std::mutex mutex_;
  StateWriter writer_;
  dds::StateFilter filter_;        // the peers' state topics
  dds::StateFilter stage_filter_;  // their stage topics (lock-step)
  std::vector<int> peers_;
  std::unique_ptr<StateReaders> readers_;
  std::optional<runtime::LockstepSession> session_;  // lock-step
  const std::int64_t process_start_unix_ns_ = NowUnixNs();
  runtime::StartGate gate_;
  const std::string recorder_name_;
  std::unique_ptr<dds::Reader<msg::RobotState>> resume_reader_;
  std::optional<runtime::RobotSample> resume_;  // set when rejoining a run under way
  std::unique_ptr<Ros2Plant> ros2_plant_;       // plant ros2 or observed (real time), else null
  std::map<int, Latest> latest_;  ///< real time: the newest admitted state of each peer
  int exit_status_ = 1;
  std::uint64_t failed_writes_ = 0;
  // Repeated events are logged at most once per interval (docs/LOGGING.md).
  static constexpr std::chrono::seconds kRepeatLogInterval{1};
  log::RateLimiter write_failure_log_{kRepeatLogInterval};
  log::RateLimiter stall_log_{kRepeatLogInterval};
  std::map<std::pair<bool, int>, log::RateLimiter> rejection_log_;  // (stage topic, cause)
  bool advancing_ = false;  // lock-step: arrivals advance the agent (the run is under way)
};

}  // namespace mocam::services
