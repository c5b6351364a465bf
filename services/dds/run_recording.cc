#include "services/dds/run_recording.h"

#include <algorithm>
#include <fstream>

#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_writer.h"
#include "common/io/figures.h"
#include "common/io/run_directory.h"
#include "services/dds/signals_and_log.h"

namespace mocam::services {
namespace {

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

}  // namespace

RunRecording::RunRecording(Options options, dds::ScenarioAndRun run, Clock::time_point now)
    : options_(std::move(options)),
      run_(std::move(run)),
      scenario_(run_.scenario),
      observer_(run_),
      system_(observer_.L()),
      monitor_(observer_.L(), observer_.lockstep() ? kLockstepLTolerance : kRealtimeLTolerance),
      trace_(io::RunFile(options_.out_dir, io::kTraceFileName), scenario_),
      commanded_(scenario_),
      end_(now),
      stride_(core::RecordStride(scenario_.integration)) {
  // Real time: the raw record of every admitted sample beside the interpolated rows.
  if (!observer_.lockstep()) {
    samples_.emplace(io::RunFile(options_.out_dir, io::kSamplesFileName));
  }
  std::ofstream(io::RunFile(options_.out_dir, io::kScenarioFileName))
      << core::ScenarioToYaml(scenario_);
}

void RunRecording::OnEvent(const InboxEvent& event, Clock::time_point at) {
  if (ended_) return;
  if (const auto* a = std::get_if<StateArrival>(&event)) {
    OnState(*a, at);
  } else if (const auto* lost = std::get_if<WriterLost>(&event)) {
    observer_.OnWriterLost(*lost);
  } else if (const auto c = ControlOf(event, run_.run.run_id)) {
    if (c->command() == msg::COMMAND_START && !started_) {
      started_ = true;
    } else if (c->command() == msg::COMMAND_DONE || c->command() == msg::COMMAND_STOP) {
      end_reason_ = c->reason().to_string();
      end_.OnEnd(at, c->t(), c->command() == msg::COMMAND_STOP);
    }
  }
}

void RunRecording::OnState(const StateArrival& arrival, Clock::time_point at) {
  const auto sample = observer_.OnState(arrival);
  if (!sample) return;
  end_.OnSample(at);
  newest_t_ = std::max(newest_t_, sample->t_s);
  // Real time: each sample holds the command of its period and the heading at its start, from
  // which a unicycle's (v, ω) were formed: every command is seen.
  if (!observer_.lockstep()) commanded_.Add(sample->robot, sample->velocity, sample->heading);
  if (samples_) {
    samples_->Append({arrival.topic_robot_id, arrival.data.incarnation(),
                      arrival.data.sequence_number(), sample->step, sample->t_s, sample->position,
                      sample->velocity, sample->input, sample->r, sample->theta});
  }
}

void RunRecording::Advance(Clock::time_point now) {
  if (ended_) return;
  if (!started_ || finished_) {
    ended_ = end_.ended();
    return;
  }
  if (observer_.lockstep()) {
    while (!finished_) {
      const auto step = observer_.NextStep();
      if (!step) break;
      RecordStep(step->n, step->t_s, step->x);
      recorded_ = step->n;
      end_.OnStep(now);
    }
    if (!finished_ && end_.LockstepGivesUp(now)) {
      std::string missing;
      for (int i : observer_.steps().MissingRobots()) missing += " " + core::RobotId(scenario_, i);
      LogError("the run ended but step " + std::to_string(observer_.steps().pending_step()) +
               " never completed (missing:" + missing + ")");
      stop_reason_ = end_reason_ + " (recording incomplete)";
      ended_ = true;
    }
    return;
  }
  RecordAligned(end_.until());
  if (end_.RealtimeFinished(now, observer_.rows()->frontier())) {
    RecordAligned(end_.until());
    RecordLast(end_.until());
    const core::RunSummary& measured = monitor_.summary();
    const bool stalled =
        !measured.converged && measured.stall && measured.stall->t == measured.t_end;
    stop_reason_ = stalled ? "stalled" : end_reason_;
    ended_ = true;
  }
}

bool RunRecording::Finish(const std::string& interrupted) {
  trace_.Flush();
  if (samples_) samples_->Flush();
  if (stop_reason_.empty()) stop_reason_ = interrupted.empty() ? "ended" : interrupted;
  WriteSummaryAndFigures();
  return monitor_.summary().converged && !end_.stopped() && interrupted.empty();
}

/// Lock-step: measure every committed step, as core::Simulate does, and keep a row every
/// `stride_` steps and at the end.
void RunRecording::RecordStep(std::uint64_t n, double t, const core::StateVector& x) {
  const core::TraceRow row = core::MakeTraceRow(system_, scenario_, t, x);
  const core::InstantMeasures& m = monitor_.Add(t, row.position, row.L);
  // The commanded motion at every committed step (core::Simulate sees every RK4 stage too).
  commanded_.Add(row.velocity, row.heading);
  const bool last = observer_.EndsRun(m, n, t);
  if (n % stride_ == 0 || last) trace_.Append(row);
  if (last) {
    finished_ = true;
    stop_reason_ = m.converged() ? "converged" : m.stalled ? "stalled" : "t_max";
  }
}

/// Real time: every row the robots' samples complete (runtime::RowAligner); a row a robot is
/// missing from is a gap of the summary instead.
void RunRecording::RecordAligned(double until) {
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
void RunRecording::RecordLast(double until) {
  if (auto row = observer_.rows()->Last(until); row && row->complete()) AppendRealtimeRow(*row);
  const std::vector<int> lagging = observer_.rows()->Lagging();
  if (!lagging.empty()) MarkGap(newest_t_, lagging);
  finished_ = true;
}

void RunRecording::AppendRealtimeRow(const runtime::RowAligner::Row& aligned) {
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
void RunRecording::MarkGap(double t_s, const std::vector<int>& robots) {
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

void RunRecording::WriteSummaryAndFigures() {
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

}  // namespace mocam::services
