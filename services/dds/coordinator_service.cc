#include "services/dds/coordinator_service.h"

#include <cstdio>
#include <random>
#include <set>

#include "common/core/distributed_run.h"
#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_error.h"
#include "common/core/scenario_loader.h"
#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "common/runtime/fleet.h"
#include "common/runtime/run_supervisor.h"
#include "services/dds/admission_report.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/process_state.h"
#include "services/dds/resume_server.h"
#include "services/dds/run_observer.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/state_readers.h"
#include "services/dds/state_writer.h"
#include "services/dds/status_writer.h"
#include "services/dds/wait_for_scenario.h"
#include "services/dds/wall_clock.h"

namespace mocam::services {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::set<std::string> AgentNames(const core::Scenario& scenario) {
  std::set<std::string> agents;
  for (const std::string& id : core::RobotIds(scenario))
    agents.insert(dds::AgentParticipantName(id));
  return agents;
}

dds::RunSettings MakeRunSettings(const CoordinatorOptions& o, const core::Scenario& scenario) {
  dds::RunSettings run;
  std::random_device random;
  run.run_id = (static_cast<std::uint64_t>(random()) << 32) | random() | 1u;
  // The scenario's run block, then the command line.
  const core::RunOptions& defaults = scenario.run;
  run.mode =
      defaults.mode == core::RunMode::kRealtime ? dds::RunMode::kRealtime : dds::RunMode::kLockstep;
  if (o.mode) {
    if (*o.mode == "lockstep") {
      run.mode = dds::RunMode::kLockstep;
    } else if (*o.mode == "realtime") {
      run.mode = dds::RunMode::kRealtime;
    } else {
      throw core::ScenarioError({}, "--mode", *o.mode, "must be lockstep or realtime");
    }
  }
  run.control_rate_hz = o.control_rate_hz.value_or(defaults.control_rate_hz);
  run.time_scale = o.time_scale.value_or(defaults.time_scale);
  run.stale_timeout = milliseconds(o.stale_timeout_ms.value_or(defaults.stale_timeout_ms));
  run.start_unix_ns = NowUnixNs();
  run.recorded = o.expect_recorder;
  // The same rule as `mocam run` applies before it starts a process.
  core::CheckDistributedRun(
      scenario,
      {run.mode == dds::RunMode::kRealtime ? core::RunMode::kRealtime : core::RunMode::kLockstep,
       run.control_rate_hz, run.time_scale, static_cast<int>(run.stale_timeout.count())});
  return run;
}

/// A restarted coordinator takes over the run its predecessor started: if, within `wait`, an
/// agent of one of this scenario's robots reports it is running (or holding) in a run, that
/// run's id; nullopt otherwise (a new run). The other settings come from the same command line
/// as before. Ends early once every robot's agent has reported a status and none is running.
std::optional<std::uint64_t> FindRunUnderWay(const std::shared_ptr<dds::Participant>& participant,
                                             const core::Scenario& scenario,
                                             std::chrono::milliseconds wait) {
  Inbox inbox;
  ControlReaders status(participant, &inbox, false, false, /*status=*/true);
  runtime::RunUnderWayFinder finder(AgentNames(scenario));
  const Clock::time_point deadline = Clock::now() + wait;
  std::vector<InboxEvent> events;
  while (Clock::now() < deadline && !StopRequested() && !finder.heard_all()) {
    inbox.WaitAndDrain(std::min(deadline, Clock::now() + milliseconds(50)), &events);
    for (const InboxEvent& e : events) {
      const auto* s = std::get_if<msg::ProcessStatus>(&e);
      if (s == nullptr) continue;
      if (const auto id =
              finder.OnStatus(s->process_name().to_string(), StateOf(*s), s->run_id())) {
        return id;
      }
    }
    events.clear();
  }
  return std::nullopt;
}

/// The processes that must be ready before START: every robot's agent, and the recorder if
/// one is expected.
std::set<std::string> ExpectedProcesses(const core::Scenario& scenario, bool recorder) {
  std::set<std::string> expected = AgentNames(scenario);
  if (recorder) expected.insert(dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""}));
  return expected;
}

class Coordinator {
 public:
  /// `adopted`: the run was under way when this process started (a restarted coordinator): no
  /// ready check and no START, the agents are running.
  Coordinator(const CoordinatorOptions& options, std::shared_ptr<dds::Participant> participant,
              dds::ScenarioAndRun run, bool adopted)
      : options_(options),
        run_(std::move(run)),
        adopted_(adopted),
        participant_(std::move(participant)),
        status_(participant_, dds::ProcessRole::kCoordinator, ""),
        scenario_writer_(participant_, std::string(dds::kScenarioTopic), dds::ScenarioQos().writer),
        control_writer_(participant_, std::string(dds::kRunControlTopic),
                        dds::RunControlQos().writer),
        control_readers_(participant_, &inbox_, false, false, /*status=*/true),
        observer_(run_),
        roll_(ExpectedProcesses(run_.scenario, options.expect_recorder),
              dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""})),
        silence_(options.lost_timeout) {
    std::vector<int> all;
    all.reserve(core::Idx(run_.scenario.num_robots()));
    for (int i = 0; i < run_.scenario.num_robots(); ++i) all.push_back(i);
    state_readers_ = std::make_unique<StateReaders>(participant_, run_.scenario, all,
                                                    dds::StateQosForRun(run_.run), &inbox_);
    status_.set_run_id(run_.run.run_id);
  }

  int Run() {
    scenario_writer_.Write(dds::ToMessage(run_.scenario, run_.run));
    status_.Publish(msg::PROCESS_RUNNING, "waiting for processes to be ready");
    Log("published scenario " + run_.scenario.name + " (run " + std::to_string(run_.run.run_id) +
        ", " + dds::ToString(run_.run.mode) + ") in team " + participant_->team() +
        ", waiting for " + std::to_string(roll_.expected()) + " processes");
    int status = 1;  // the ready check failed: STOP sent, delivered below like DONE
    if (adopted_) {
      Log("adopted run " + std::to_string(run_.run.run_id) + " under way; watching it");
      started_ = true;
    } else if (WaitReady()) {
      Command(msg::COMMAND_START, 0.0, 0, "");
      started_ = true;
      Log("all ready; start");
    }
    if (started_) status = Watch();
    if (started_ && options_.expect_recorder && status != 2) WaitForRecorder();
    status_.Publish(msg::PROCESS_DONE, end_reason_);
    // DONE/STOP and this status must reach everyone before the writers go with this process:
    // a sample lost now would never be repaired, and an agent would wait for DONE for good.
    if (!control_writer_.WaitForAcknowledgments(std::chrono::seconds(5)) ||
        !status_.WaitForAcknowledgments(std::chrono::seconds(1))) {
      LogWarn("not every process acknowledged the end of the run within 5 s");
    }
    Log(observer_.AdmissionReport());
    return status;
  }

 private:
  void Command(std::uint8_t command, double t, std::uint64_t step, const std::string& reason) {
    msg::RunControl c;
    c.run_id(run_.run.run_id);
    c.sequence_number(++control_sequence_);
    c.command(command);
    c.t(t);
    c.step(step);
    c.stamp_unix_ns(NowUnixNs());
    c.reason(reason.substr(0, 256).c_str());
    control_writer_.Write(c);
  }

  /// Handles status and state events; returns false on a stop signal.
  void Drain(Clock::time_point deadline) {
    std::vector<InboxEvent> events;
    inbox_.WaitAndDrain(deadline, &events);
    for (InboxEvent& e : events) {
      if (auto* s = std::get_if<msg::ProcessStatus>(&e)) {
        if (s->run_id() != run_.run.run_id) continue;
        const std::string name = s->process_name().to_string();
        const runtime::ProcessRoll::Note note = roll_.OnStatus(name, StateOf(*s), s->step());
        if (note.first_failure) LogError(name + " failed: " + s->reason().to_string());
        if (note.holding) LogWarn(name + " holds: " + s->reason().to_string());
      } else if (auto* a = std::get_if<StateArrival>(&e)) {
        if (observer_.OnState(*a)) resume_.Keep(*a);
      } else if (auto* lost = std::get_if<WriterLost>(&e)) {
        // Only the loss of the robot's bound source counts (not of a rejected impostor's).
        if (!observer_.OnWriterLost(*lost) || !end_reason_.empty()) continue;
        const std::string& id = lost->topic_robot_id;
        LogWarn("robot " + id + " lost (its state writer is gone)");
        if (started_) resume_.OnLost(id, lost->writer, Clock::now());
      }
    }
  }

  bool WaitReady() {
    const Clock::time_point t0 = Clock::now();
    const Clock::time_point deadline = t0 + options_.ready_timeout;
    while (!StopRequested() && Clock::now() < deadline) {
      Drain(Clock::now() + milliseconds(50));
      if (state_readers_->AllMatched() && roll_.AllReady()) {
        // The steady clock (CLOCK_MONOTONIC, one clock for every process of a host) lets a
        // script on this host count from when it started the processes, whatever the delay of
        // the line through the launcher (tests/bench/scale_bench).
        const Clock::time_point now = Clock::now();
        char steady[48];
        std::snprintf(steady, sizeof steady, " (steady clock %.3f s)",
                      std::chrono::duration<double>(now.time_since_epoch()).count());
        Log("ready check passed after " +
            std::to_string(std::chrono::duration_cast<milliseconds>(now - t0).count()) + " ms" +
            steady);
        return true;
      }
    }
    end_reason_ = "not ready:" + roll_.NotReady();
    LogError(end_reason_);
    Command(msg::COMMAND_STOP, 0.0, 0, end_reason_);
    return false;
  }

  int Watch() {
    core::RunMonitor monitor(observer_.L());
    Clock::time_point last_progress = Clock::now();
    std::vector<core::Vec2> z;
    while (!StopRequested()) {
      Drain(Clock::now() + milliseconds(50));
      const Clock::time_point now = Clock::now();
      double t = 0.0;
      std::uint64_t step = 0;
      bool end = false;
      if (observer_.lockstep()) {
        std::uint64_t skipped = 0;
        // The coordinator watches progress; a step it lacks a sample of (the recorder, which
        // needs every step, reports such a loss) must not keep it from seeing the end.
        while (auto s = observer_.NextStepSkippingGaps(&skipped)) {
          if (skipped > 0) LogWarn("skipped " + std::to_string(skipped) + " incomplete step(s)");
          core::RobotPositions(run_.scenario, s->x, &z);
          const core::InstantMeasures& m = monitor.Add(s->t_s, z, observer_.L().Value(z));
          t = s->t_s;
          step = s->n;
          if (observer_.EndsRun(m, s->n, s->t_s)) {
            end = true;
            break;
          }
        }
      } else {
        // The rows the recorder writes (RunObserver::rows): the run ends on a row, and DONE
        // carries its time, at which the recorder then writes its last row.
        while (auto row = observer_.rows()->Next()) {
          if (!row->complete()) {
            // A robot missing (lost, starved): nothing to judge, but the run still ends at
            // t_max (the row comes once the others are a wait past it, RowAligner).
            if (row->t_s >= run_.scenario.integration.t_max_s) {
              t = row->t_s;
              end = true;
              break;
            }
            continue;
          }
          t = row->t_s;
          core::RobotPositions(run_.scenario, row->x, &z);
          if (observer_.EndsRun(monitor.Add(t, z, observer_.L().Value(z)), 0, t)) {
            end = true;
            break;
          }
        }
      }
      if (end) {
        const core::RunSummary& summary = monitor.summary();
        end_reason_ = runtime::DoneReason(run_.scenario, summary);
        Command(msg::COMMAND_DONE, summary.t_end, step, end_reason_);
        Log("done: " + end_reason_ + ", final L = " + std::to_string(summary.final_L));
        return summary.converged ? 0 : 1;
      }
      const auto is_stale = [&](const std::string& id) {
        return observer_.filter().IsStale(id, now);
      };
      resume_.Serve(now, roll_.recorder_first_missing(),
                    [&](const std::string& id) { return !is_stale(id); });
      std::vector<std::string> stale;  // of the robots that have started publishing
      for (const std::string& id : observer_.filter().StaleRobots(now)) {
        if (observer_.filter().LastFresh(id)) stale.push_back(id);
      }
      const runtime::SilenceWatch::Report silence = silence_.Update(now, stale, is_stale);
      for (const std::string& id : silence.silent)
        Log("robot " + id + " is silent (no fresh state)");
      if (silence.stop) {
        end_reason_ = runtime::SilentReason(*silence.stop, silence_.lost_timeout());
        Command(msg::COMMAND_STOP, t, step, end_reason_);
        LogError(end_reason_);
        return 1;
      }
      for (const std::string& id : silence.back) Log("robot " + id + " is back");
      if (const auto failed = roll_.Failed()) {
        end_reason_ = "a process failed: " + *failed;
        Command(msg::COMMAND_STOP, t, step, end_reason_);
        return 1;
      }
      if (now - last_progress > std::chrono::seconds(1)) {
        last_progress = now;
        const core::RunSummary& s = monitor.summary();
        std::printf("progress: t = %.2f / %g s, L = %.6g\n", s.t_end,
                    run_.scenario.integration.t_max_s, s.final_L);
        std::fflush(stdout);
      }
    }
    end_reason_ = "stopped by a signal";
    Command(msg::COMMAND_STOP, 0.0, 0, end_reason_);
    return 1;
  }

  void WaitForRecorder() {
    const std::string recorder = dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""});
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(60);
    while (!StopRequested() && Clock::now() < deadline && !roll_.done(recorder) &&
           !roll_.failed(recorder)) {
      Drain(Clock::now() + milliseconds(100));
    }
    if (!roll_.done(recorder)) LogWarn("the recorder did not report done");
  }

  const CoordinatorOptions& options_;
  dds::ScenarioAndRun run_;
  const bool adopted_;
  std::shared_ptr<dds::Participant> participant_;
  Inbox inbox_;
  StatusWriter status_;
  dds::Writer<msg::Scenario> scenario_writer_;
  dds::Writer<msg::RunControl> control_writer_;
  ControlReaders control_readers_;
  RunObserver observer_;
  std::unique_ptr<StateReaders> state_readers_;
  runtime::ProcessRoll roll_;
  runtime::SilenceWatch silence_;
  std::uint64_t control_sequence_ = 0;
  bool started_ = false;
  ResumeServer resume_{participant_, run_};
  std::string end_reason_;
};

}  // namespace

int RunCoordinator(const CoordinatorOptions& options) {
  dds::ScenarioAndRun run;
  run.scenario = core::LoadScenarioFile(options.scenario_file);  // ScenarioError → exit 2
  run.run = MakeRunSettings(options, run.scenario);
  if (!options.fleet_file.empty()) {
    const runtime::Fleet fleet = runtime::LoadFleetFile(options.fleet_file);  // → exit 2
    runtime::ValidateFleetAgainst(fleet, dds::ScenarioAsRun(run));
    runtime::ApplyFleet(fleet, &run.scenario);
  }
  InstallStopSignals();
  auto participant =
      MakeParticipant(options.dds, dds::ParticipantName({dds::ProcessRole::kCoordinator, "", ""}));
  const std::optional<std::uint64_t> under_way =
      FindRunUnderWay(participant, run.scenario, options.adopt_wait);
  if (under_way) run.run.run_id = *under_way;
  Coordinator coordinator(options, std::move(participant), std::move(run), under_way.has_value());
  return coordinator.Run();
}

}  // namespace mocam::services
