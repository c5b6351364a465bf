#include "services/dds/recorder_service.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/core/scenario_writer.h"
#include "common/core/simulator.h"
#include "common/dds/identity.h"
#include "common/io/figures.h"
#include "common/io/run_directory.h"
#include "common/io/summary_json.h"
#include "common/io/trace_csv.h"
#include "services/dds/run_observer.h"

namespace mocam::services {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

/// Allowed rise of L between recorded instants, relative to max(1, L). Lock-step: rounding, as
/// `mocam simulate`. Real time: each robot acts on peers' states up to one control period old,
/// and a recorded row joins the robots' latest samples, which may be one period apart (0.2 s of
/// scenario time at 50 Hz and time scale 10), so L is non-increasing only up to that skew.
constexpr double kLockstepLTolerance = 1e-12;
constexpr double kRealtimeLTolerance = 1e-3;

class Recorder {
 public:
  Recorder(const RecorderOptions& options, std::shared_ptr<dds::Participant> participant,
           StatusWriter* status, Inbox* inbox, dds::ScenarioAndRun run)
      : options_(options),
        run_(std::move(run)),
        scenario_(run_.scenario),
        status_(status),
        inbox_(inbox),
        observer_(run_),
        system_(observer_.L()),
        monitor_(observer_.L(), observer_.lockstep() ? kLockstepLTolerance : kRealtimeLTolerance),
        trace_(io::RunFile(options.out_dir, io::kTraceFileName), scenario_) {
    std::ofstream(io::RunFile(options.out_dir, io::kScenarioFileName))
        << core::ScenarioToYaml(scenario_);
    std::vector<int> all;
    for (int i = 0; i < scenario_.num_robots(); ++i) all.push_back(i);
    readers_ = std::make_unique<StateReaders>(participant, scenario_, all, StateQosForRun(run_.run),
                                              inbox_);
  }

  int Run() {
    bool ready_sent = false;
    bool started = false;
    std::optional<std::string> end;  // the coordinator's DONE/STOP reason
    bool stopped = false;
    const std::size_t stride = core::RecordStride(scenario_.integration);
    const auto record_period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
            scenario_.integration.record_interval_s / run_.run.time_scale));
    Clock::time_point start{};
    Clock::time_point next_record{};
    Clock::time_point end_seen{};
    std::vector<InboxEvent> events;
    while (!StopRequested()) {
      inbox_->WaitAndDrain(Clock::now() + milliseconds(50), &events);
      for (InboxEvent& e : events) {
        if (auto* a = std::get_if<StateArrival>(&e)) {
          observer_.OnState(*a);
        } else if (auto* lost = std::get_if<WriterLost>(&e)) {
          observer_.OnWriterLost(*lost);
        } else if (const auto c = ControlOf(e, run_.run.run_id)) {
          if (c->command() == msg::COMMAND_START && !started) {
            started = true;
            start = Clock::now();
            next_record = start;
          } else if (c->command() == msg::COMMAND_DONE || c->command() == msg::COMMAND_STOP) {
            end = c->reason().to_string();
            stopped = c->command() == msg::COMMAND_STOP;
            end_seen = Clock::now();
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
        if (finished_ && end) break;
        if (end && !started) break;
        continue;
      }
      if (observer_.lockstep()) {
        while (!finished_) {
          const auto step = observer_.NextStep();
          if (!step) break;
          RecordStep(step->n, step->t_s, step->x, stride);
          recorded_ = step->n;
          end_seen = Clock::now();  // progress: keep waiting for the rest
        }
        ReportProgress();
        // The coordinator ends on the same step as this recorder; after its DONE keep recording
        // while steps still arrive, and give up only when none has for a while.
        if (end && !finished_ && Clock::now() - end_seen > std::chrono::seconds(10)) {
          std::string missing;
          for (int i : observer_.steps().MissingRobots()) {
            missing += " " + RobotIds(scenario_)[static_cast<std::size_t>(i)];
          }
          Log("error: the run ended but step " + std::to_string(observer_.steps().pending_step()) +
              " never completed (missing:" + missing + ")");
          stop_reason_ = *end + " (recording incomplete)";
          break;
        }
      } else {
        const Clock::time_point now = Clock::now();
        if (now >= next_record) {
          TrackGaps(now);
          if (!gap_open_) RecordLatest(/*last=*/end.has_value());
          next_record += record_period;
          if (next_record < now) next_record = now + record_period;
        }
        if (end) {
          RecordLatest(/*last=*/true);
          stop_reason_ = *end;
          break;
        }
      }
    }
    trace_.Flush();
    if (stop_reason_.empty()) stop_reason_ = StopRequested() ? "stopped by a signal" : "ended";
    WriteSummaryAndFigures();
    const bool success = monitor_.summary().converged && !stopped && !StopRequested();
    status_->Publish(msg::PROCESS_DONE, stop_reason_, 0, observer_.filter().rejected());
    // The coordinator waits for this DONE: let it arrive before the writer goes.
    if (!status_->WaitForAcknowledgments(std::chrono::seconds(2))) {
      Log("warning: the DONE status was not acknowledged within 2 s");
    }
    Log("wrote " + std::to_string(trace_.rows_written()) + " rows; " + stop_reason_);
    return success ? 0 : 1;
  }

 private:
  /// Lock-step: tells the agents which steps are recorded (they stay within
  /// runtime::RecorderWindow of it). Every kReportEverySteps steps, and sooner when progress
  /// is slow (an agent waiting at the window's edge is then released within kReportAfter).
  void ReportProgress() {
    static constexpr std::uint64_t kReportEverySteps = 16;
    static constexpr milliseconds kReportAfter{20};
    if (!recorded_ || (reported_ && *recorded_ <= *reported_)) return;
    const Clock::time_point now = Clock::now();
    if (reported_ && *recorded_ < *reported_ + kReportEverySteps &&
        now - reported_at_ < kReportAfter) {
      return;
    }
    status_->Publish(msg::PROCESS_RUNNING, "", *recorded_, observer_.filter().rejected());
    reported_ = recorded_;
    reported_at_ = now;
  }

  /// Lock-step: measure every committed step, as core::Simulate does, and keep a row every
  /// `stride` steps and at the end.
  void RecordStep(std::uint64_t n, double t, const core::StateVector& x, std::size_t stride) {
    const core::TraceRow row = core::MakeTraceRow(system_, scenario_, t, x);
    const core::InstantMeasures& m = monitor_.Add(t, row.position, row.L);
    const bool last = observer_.EndsRun(m, n, t);
    if (n % stride == 0 || last) trace_.Append(row);
    if (last) {
      finished_ = true;
      stop_reason_ = m.converged() ? "converged" : "t_max";
    }
  }

  /// Real time: a row from the latest state of every robot, aligned to the newest sample's time
  /// (RunObserver::AlignedLatestState), with the velocities and inputs they published.
  void RecordLatest(bool last) {
    double t = 0.0;
    const auto x = observer_.AlignedLatestState(&t);
    if (!x || (last_row_t_ && t <= *last_row_t_)) return;
    core::TraceRow row = core::MakeTraceRow(system_, scenario_, t, *x);
    for (const auto& [robot, s] : observer_.latest()) {
      row.velocity[static_cast<std::size_t>(robot)] = s.velocity;
      row.input[static_cast<std::size_t>(robot)] = s.input;
    }
    monitor_.Add(t, row.position, row.L);
    trace_.Append(row);
    last_row_t_ = t;
    if (gap_closing_) {
      gaps_.back().t_to = t;
      gap_closing_ = false;
      Log("gap in the recording closed at t = " + std::to_string(t) + " s");
    }
    if (last) finished_ = true;
  }

  /// Real time: no row while a robot's state is stale, or older than three of its control
  /// periods (a row would extrapolate it further than that from its last velocity: a killed
  /// robot before its loss is detected, a starved one); the interval is a gap of the summary.
  void TrackGaps(Clock::time_point now) {
    if (!last_row_t_) return;  // not recording yet
    const auto fresh_for_a_row = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(3.0 / run_.run.control_rate_hz));
    std::vector<std::string> stale;
    for (const std::string& id : RobotIds(scenario_)) {
      const auto last = observer_.filter().LastFresh(id);
      if (observer_.filter().IsStale(id, now) || !last || now - *last > fresh_for_a_row) {
        stale.push_back(id);
      }
    }
    if (!stale.empty() && !gap_open_) {
      gap_open_ = true;
      gaps_.push_back({*last_row_t_, *last_row_t_, stale});
      std::string names;
      for (const std::string& id : stale) names += " " + id;
      Log("gap in the recording from t = " + std::to_string(*last_row_t_) + " s: stale" + names);
    } else if (!stale.empty()) {
      for (const std::string& id : stale) {
        auto& robots = gaps_.back().robots;
        if (std::find(robots.begin(), robots.end(), id) == robots.end()) robots.push_back(id);
      }
    } else if (gap_open_) {
      gap_open_ = false;
      gap_closing_ = true;  // the next row's time closes it
    }
  }

  void WriteSummaryAndFigures() {
    io::RunMetadata meta;
    if (gap_open_ && !gaps_.empty()) gaps_.back().t_to = monitor_.summary().t_end;
    meta.gaps = gaps_;
    meta.producer = "recorder";
    meta.stop_reason = stop_reason_;
    meta.integration = scenario_.integration;
    meta.measured_at = observer_.lockstep() ? "integration steps" : "recorded instants";
    io::WriteJsonFile(io::RunFile(options_.out_dir, io::kSummaryFileName),
                      io::SummaryJson(monitor_.summary(), scenario_, meta));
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
  std::unique_ptr<StateReaders> readers_;
  std::optional<double> last_row_t_;
  bool finished_ = false;
  std::string stop_reason_;
  std::vector<io::RunMetadata::Gap> gaps_;
  bool gap_open_ = false;
  bool gap_closing_ = false;
  std::optional<std::uint64_t> recorded_;  // last step recorded (lock-step)
  std::optional<std::uint64_t> reported_;  // last step reported to the agents
  Clock::time_point reported_at_{};
};

}  // namespace

int RunRecorder(const RecorderOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    Log("error: --out " + options.out_dir + ": cannot create the directory (" + ec.message() + ")");
    return 2;
  }
  InstallStopSignals();
  auto participant =
      MakeParticipant(options.dds, dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""}));
  Inbox inbox;
  StatusWriter status(participant, dds::ProcessRole::kRecorder, "");
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  status.Publish(msg::PROCESS_JOINED, "waiting for the scenario");
  std::vector<InboxEvent> pending;
  std::optional<dds::ScenarioAndRun> run =
      WaitForScenario(&inbox, Clock::now() + options.scenario_timeout, &pending);
  if (!run) {
    Log("error: no valid scenario received");
    return 1;
  }
  status.set_run_id(run->run.run_id);
  for (InboxEvent& e : pending) inbox.Push(std::move(e));  // START may already be among them
  Recorder recorder(options, participant, &status, &inbox, std::move(*run));
  return recorder.Run();
}

}  // namespace mocam::services
