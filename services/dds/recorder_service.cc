#include "services/dds/recorder_service.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_writer.h"
#include "common/core/simulator.h"
#include "common/core/speed_limits.h"
#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/io/figures.h"
#include "common/io/run_directory.h"
#include "common/io/samples_csv.h"
#include "common/io/summary_json.h"
#include "common/io/trace_csv.h"
#include "common/runtime/recording_end.h"
#include "services/dds/admission_report.h"
#include "services/dds/bag_recording.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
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

/// Allowed rise of L between recorded instants, relative to max(1, L). Lock-step: rounding, as
/// `mocam simulate`. Real time: each robot acts on peers' states up to one control period old
/// (plus the delivery delay), so its velocity is a descent direction of L only up to that delay
/// (the estimate of that rise and the measured runs: docs/RELIABILITY.md, "Real-time L
/// tolerance").
constexpr double kLockstepLTolerance = 1e-12;
constexpr double kRealtimeLTolerance = 1e-3;

/// A real-time row's unicycle v and ω from the velocity the robot published for it (the row
/// carries the published velocities, not the law's at the interpolated state), at its heading.
void UnicycleRatesFromVelocity(const core::Scenario& scenario, core::TraceRow* row) {
  const core::StateLayout layout(scenario);
  for (int i = 0; i < layout.num_robots(); ++i) {
    if (!layout.is_unicycle(i)) continue;
    const core::UnicycleCommand c =
        core::UnicycleCommandFor(row->velocity[core::Idx(i)], row->heading[core::Idx(i)],
                                 core::BodyOf(scenario, i).unicycle->look_ahead);
    row->forward_speed[core::Idx(i)] = c.v;
    row->turn_rate[core::Idx(i)] = c.omega;
  }
}

class Recorder {
 public:
  Recorder(const RecorderOptions& options, const std::shared_ptr<dds::Participant>& participant,
           StatusWriter* status, Inbox* inbox, dds::ScenarioAndRun run)
      : options_(options),
        run_(std::move(run)),
        scenario_(run_.scenario),
        status_(status),
        inbox_(inbox),
        observer_(run_),
        system_(observer_.L()),
        monitor_(observer_.L(), observer_.lockstep() ? kLockstepLTolerance : kRealtimeLTolerance),
        trace_(io::RunFile(options.out_dir, io::kTraceFileName), scenario_),
        commanded_(scenario_) {
    // Real time: the raw record of every admitted sample beside the interpolated rows.
    if (!observer_.lockstep()) samples_.emplace(io::RunFile(options.out_dir, io::kSamplesFileName));
    std::ofstream(io::RunFile(options.out_dir, io::kScenarioFileName))
        << core::ScenarioToYaml(scenario_);
    std::vector<int> all;
    all.reserve(core::Idx(scenario_.num_robots()));
    for (int i = 0; i < scenario_.num_robots(); ++i) all.push_back(i);
    readers_ = std::make_unique<StateReaders>(participant, scenario_, all,
                                              dds::StateQosForRun(run_.run), inbox_);
  }

  int Run() {
    bool ready_sent = false;
    bool started = false;
    std::string end_reason;  // the coordinator's DONE/STOP reason
    runtime::RecordingEnd end(Clock::now());
    const std::size_t stride = core::RecordStride(scenario_.integration);
    std::vector<InboxEvent> events;
    while (!StopRequested()) {
      inbox_->WaitAndDrain(Clock::now() + milliseconds(50), &events);
      for (InboxEvent& e : events) {
        if (auto* a = std::get_if<StateArrival>(&e)) {
          if (const auto sample = observer_.OnState(*a)) {
            end.OnSample(Clock::now());
            newest_t_ = std::max(newest_t_, sample->t_s);
            // Real time: each sample holds the command of its period and the heading at its
            // start, from which a unicycle's (v, ω) were formed: every command is seen.
            if (!observer_.lockstep()) {
              commanded_.Add(sample->robot, sample->velocity, sample->heading);
            }
            if (samples_) {
              samples_->Append({a->topic_robot_id, a->data.incarnation(), a->data.sequence_number(),
                                sample->step, sample->t_s, sample->position, sample->velocity,
                                sample->input, sample->r, sample->theta});
            }
          }
        } else if (auto* lost = std::get_if<WriterLost>(&e)) {
          observer_.OnWriterLost(*lost);
        } else if (const auto c = ControlOf(e, run_.run.run_id)) {
          if (c->command() == msg::COMMAND_START && !started) {
            started = true;
          } else if (c->command() == msg::COMMAND_DONE || c->command() == msg::COMMAND_STOP) {
            end_reason = c->reason().to_string();
            end.OnEnd(Clock::now(), c->t(), c->command() == msg::COMMAND_STOP);
          }
        }
      }
      events.clear();
      if (!ready_sent && readers_->AllMatched()) {
        status_->Publish(msg::PROCESS_READY, "matched every robot");
        Log("ready: recording " + std::to_string(scenario_.num_robots()) + " robots into " +
            options_.out_dir);
        ready_sent = true;
      }
      if (!started || finished_) {
        if (end.ended()) break;
        continue;
      }
      if (observer_.lockstep()) {
        while (!finished_) {
          const auto step = observer_.NextStep();
          if (!step) break;
          RecordStep(step->n, step->t_s, step->x, stride);
          recorded_ = step->n;
          end.OnStep(Clock::now());
        }
        if (reports_.Poll(recorded_, Clock::now())) {
          status_->Publish(msg::PROCESS_RUNNING, "", *recorded_, observer_.filter().rejected());
        }
        if (!finished_ && end.LockstepGivesUp(Clock::now())) {
          std::string missing;
          for (int i : observer_.steps().MissingRobots()) {
            missing += " " + core::RobotId(scenario_, i);
          }
          LogError("the run ended but step " + std::to_string(observer_.steps().pending_step()) +
                   " never completed (missing:" + missing + ")");
          stop_reason_ = end_reason + " (recording incomplete)";
          break;
        }
      } else {
        RecordAligned(end.until());
        if (end.RealtimeFinished(Clock::now(), observer_.rows()->frontier())) {
          RecordAligned(end.until());
          RecordLast(end.until());
          const core::RunSummary& measured = monitor_.summary();
          const bool stalled =
              !measured.converged && measured.stall && measured.stall->t == measured.t_end;
          stop_reason_ = stalled ? "stalled" : end_reason;
          break;
        }
      }
    }
    trace_.Flush();
    if (samples_) samples_->Flush();
    if (stop_reason_.empty()) stop_reason_ = StopRequested() ? "stopped by a signal" : "ended";
    WriteSummaryAndFigures();
    const bool success = monitor_.summary().converged && !end.stopped() && !StopRequested();
    status_->Publish(msg::PROCESS_DONE, stop_reason_, 0, observer_.filter().rejected());
    // The coordinator waits for this DONE: let it arrive before the writer goes.
    if (!status_->WaitForAcknowledgments(std::chrono::seconds(2))) {
      LogWarn("the DONE status was not acknowledged within 2 s");
    }
    Log("wrote " + std::to_string(trace_.rows_written()) + " rows" +
        (samples_ ? " and " + std::to_string(samples_->rows_written()) + " samples" : "") + "; " +
        stop_reason_);
    Log(observer_.AdmissionReport());
    return success ? 0 : 1;
  }

 private:
  /// Lock-step: measure every committed step, as core::Simulate does, and keep a row every
  /// `stride` steps and at the end.
  void RecordStep(std::uint64_t n, double t, const core::StateVector& x, std::size_t stride) {
    const core::TraceRow row = core::MakeTraceRow(system_, scenario_, t, x);
    const core::InstantMeasures& m = monitor_.Add(t, row.position, row.L);
    // The commanded motion at every committed step (core::Simulate sees every RK4 stage too).
    commanded_.Add(row.velocity, row.heading);
    const bool last = observer_.EndsRun(m, n, t);
    if (n % stride == 0 || last) trace_.Append(row);
    if (last) {
      finished_ = true;
      stop_reason_ = m.converged() ? "converged" : m.stalled ? "stalled" : "t_max";
    }
  }

  /// Real time: every row the robots' samples complete (runtime::RowAligner); a row a robot is
  /// missing from is a gap of the summary instead.
  void RecordAligned(double until) {
    while (auto row = observer_.rows()->Next(until)) {
      if (row->complete()) {
        AppendRealtimeRow(*row);
      } else {
        MarkGap(row->t_s, row->missing);
      }
    }
  }

  /// Real time, at the end: the row at `until` (DONE's time), or at the latest instant every
  /// robot has reached if earlier, and a gap to the end for robots whose samples stopped early
  /// (gone for good).
  void RecordLast(double until) {
    if (auto row = observer_.rows()->Last(until); row && row->complete()) AppendRealtimeRow(*row);
    const std::vector<int> lagging = observer_.rows()->Lagging();
    if (!lagging.empty()) MarkGap(newest_t_, lagging);
    finished_ = true;
  }

  void AppendRealtimeRow(const runtime::RowAligner::Row& aligned) {
    core::TraceRow row = core::MakeTraceRow(system_, scenario_, aligned.t_s, aligned.x);
    row.velocity = aligned.velocity;  // as the robots published them
    row.input = aligned.input;
    UnicycleRatesFromVelocity(scenario_, &row);
    monitor_.Add(aligned.t_s, row.position, row.L);
    trace_.Append(row);
    last_row_t_ = aligned.t_s;
    if (gap_open_) {
      gaps_.back().t_to = aligned.t_s;
      gap_open_ = false;
      Log("gap in the recording closed at t = " + std::to_string(aligned.t_s) + " s");
    }
  }

  /// A recorded instant `t_s` that `robots` are missing from: opens a gap from the last row, or
  /// adds them to the open one.
  void MarkGap(double t_s, const std::vector<int>& robots) {
    const std::vector<std::string> ids = core::RobotIds(scenario_);
    if (!gap_open_) {
      gap_open_ = true;
      const double from = last_row_t_.value_or(t_s);
      gaps_.push_back({from, std::max(from, t_s), {}});
      std::string names;
      for (int i : robots) names += " " + ids[core::Idx(i)];
      LogWarn("gap in the recording from t = " + std::to_string(from) + " s: missing" + names);
    }
    gaps_.back().t_to = std::max(gaps_.back().t_to, t_s);
    auto& listed = gaps_.back().robots;
    for (int i : robots) {
      const std::string& id = ids[core::Idx(i)];
      if (std::find(listed.begin(), listed.end(), id) == listed.end()) listed.push_back(id);
    }
  }

  void WriteSummaryAndFigures() {
    io::RunMetadata meta;
    meta.gaps = gaps_;
    meta.producer = "recorder";
    meta.stop_reason = stop_reason_;
    meta.integration = scenario_.integration;
    meta.measured_at = observer_.lockstep() ? "integration steps" : "recorded instants";
    core::RunSummary summary = monitor_.summary();
    summary.commanded_peak = commanded_.peaks();
    io::WriteJsonFile(io::RunFile(options_.out_dir, io::kSummaryFileName),
                      io::SummaryJson(summary, scenario_, meta));
    if (!options_.plot) return;
    if (trace_.rows_written() == 0) {
      Log("figures: not drawn, the trace has no rows");
      return;
    }
    const io::FigureResult figures =
        io::DrawFigures(options_.out_dir, scenario_,
                        io::ReadTraceCsv(io::RunFile(options_.out_dir, io::kTraceFileName)));
    if (!figures.message.empty()) Log("figures: " + figures.message);
  }

  const RecorderOptions& options_;
  dds::ScenarioAndRun run_;
  const core::Scenario& scenario_;
  StatusWriter* status_;
  Inbox* inbox_;
  RunObserver observer_;
  core::ClosedLoopSystem system_;
  core::RunMonitor monitor_;
  io::TraceCsvWriter trace_;
  /// Every robot's largest commanded motion: lock-step at every committed step, real time at
  /// every admitted sample.
  core::CommandedPeakMonitor commanded_;
  std::optional<io::SamplesCsvWriter> samples_;  // real time
  std::unique_ptr<StateReaders> readers_;
  double newest_t_ = 0.0;  // newest admitted sample time (real time)
  std::optional<double> last_row_t_;
  bool finished_ = false;
  std::string stop_reason_;
  std::vector<io::RunMetadata::Gap> gaps_;
  bool gap_open_ = false;                  // the last recorded instant was a gap
  std::optional<std::uint64_t> recorded_;  // last step recorded (lock-step)
  runtime::ProgressReports reports_;       // of recorded_ to the agents (RecorderWindow)
};

}  // namespace

int RunRecorder(const RecorderOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    LogError("--out " + options.out_dir + ": cannot create the directory (" + ec.message() + ")");
    return 2;
  }
  InstallStopSignals();
  auto participant =
      MakeParticipant(options.dds, dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""}));
  std::unique_ptr<BagRecording> bag;
  if (options.bag) {
    bag = StartRunBag(participant, io::RunFile(options.out_dir, io::kBagDirName));
    if (!bag) return 2;
  }
  Inbox inbox;
  if (bag) inbox.SetTap([&bag](const InboxEvent& e) { bag->Tap(e); });
  StatusWriter status(participant, dds::ProcessRole::kRecorder, "");
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  status.Publish(msg::PROCESS_JOINED, "waiting for the scenario");
  std::vector<InboxEvent> pending;
  std::optional<dds::ScenarioAndRun> run =
      WaitForScenario(&inbox, Clock::now() + options.scenario_timeout, &pending);
  if (!run) {
    LogError("no valid scenario received");
    return 1;
  }
  status.set_run_id(run->run.run_id);
  for (InboxEvent& e : pending) inbox.Push(std::move(e));  // START may already be among them
  Recorder recorder(options, participant, &status, &inbox, std::move(*run));
  return recorder.Run();
}

}  // namespace mocam::services
