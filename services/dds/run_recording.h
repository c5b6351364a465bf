#pragma once

/// @file
/// The recorder's trace logic: a run's events, each with the time it arrived, in; trace.csv,
/// samples.csv (real time), summary.json, scenario.yaml and the figures out. No DDS entity and
/// no clock of its own: the live recorder (`mocam recorder`) feeds it what its readers receive
/// with the steady clock, `mocam summary BAG` feeds it a bag's messages in receive order with
/// the bag's receive timestamps, so the two write the same files from the same events.
///
/// The shell calls OnEvent for every event, Advance after each event and whenever it wakes
/// without one (the live loop every 50 ms, kIdleWake), and Finish once ended() or it gives up.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/core/lyapunov.h"
#include "common/core/measures.h"
#include "common/core/simulator.h"
#include "common/core/speed_limits.h"
#include "common/dds/conversions.h"
#include "common/io/samples_csv.h"
#include "common/io/summary_json.h"
#include "common/io/trace_csv.h"
#include "common/runtime/recording_end.h"
#include "services/dds/inbox.h"
#include "services/dds/run_observer.h"

namespace mocam::services {

class RunRecording {
 public:
  using Clock = std::chrono::steady_clock;
  /// How long the live recorder waits for an event before it advances anyway; a bag's reader
  /// advances at the same instants between two messages.
  static constexpr std::chrono::milliseconds kIdleWake{50};

  struct Options {
    std::string out_dir;  ///< existing directory for the files
    bool plot = true;     ///< draw the figures at Finish
  };

  /// Writes out_dir/scenario.yaml and opens the trace; `now` is when the scenario arrived.
  /// Throws io::IoError if a file cannot be written.
  RunRecording(Options options, dds::ScenarioAndRun run, Clock::time_point now);

  /// One event as it arrived at `at` (state samples carry their own arrival time in
  /// meta.received, which the admission filter uses). Events after ended() change nothing.
  void OnEvent(const InboxEvent& event, Clock::time_point at);
  /// Records what the events so far complete (whole steps, aligned rows) and decides, at
  /// `now`, whether the recording has ended.
  void Advance(Clock::time_point now);
  /// Nothing more will be recorded: the run ended and its last step or row is in, or the
  /// recorder gave up waiting for it (then stop_reason() says so), or DONE/STOP came before
  /// START.
  bool ended() const { return ended_; }

  /// Flushes the trace and writes summary.json and the figures. `interrupted`, if not empty,
  /// says why the shell stops ("stopped by a signal", "the bag ends"): the stop reason unless
  /// the run's end gave one. Returns true if the run converged and was neither stopped nor
  /// interrupted.
  bool Finish(const std::string& interrupted);

  const std::string& stop_reason() const { return stop_reason_; }
  /// Lock-step: the last step recorded (what the agents are told, RecorderWindow).
  std::optional<std::uint64_t> recorded() const { return recorded_; }
  RunObserver& observer() { return observer_; }
  const core::Scenario& scenario() const { return run_.scenario; }
  const dds::ScenarioAndRun& run() const { return run_; }
  std::size_t rows_written() const { return trace_.rows_written(); }
  /// Real time: the samples written to samples.csv; 0 in lock-step.
  std::size_t samples_written() const { return samples_ ? samples_->rows_written() : 0; }

 private:
  void OnState(const StateArrival& arrival, Clock::time_point at);
  void RecordStep(std::uint64_t n, double t, const core::StateVector& x);
  void RecordAligned(double until);
  void RecordLast(double until);
  void AppendRealtimeRow(const runtime::RowAligner::Row& aligned);
  void MarkGap(double t_s, const std::vector<int>& robots);
  void WriteSummaryAndFigures();

  Options options_;
  dds::ScenarioAndRun run_;
  const core::Scenario& scenario_;
  RunObserver observer_;
  core::ClosedLoopSystem system_;
  core::RunMonitor monitor_;
  io::TraceCsvWriter trace_;
  /// Every robot's largest commanded motion: lock-step at every committed step, real time at
  /// every admitted sample.
  core::CommandedPeakMonitor commanded_;
  std::optional<io::SamplesCsvWriter> samples_;  // real time
  runtime::RecordingEnd end_;
  std::size_t stride_;
  bool started_ = false;
  bool ended_ = false;
  std::string end_reason_;  // the coordinator's DONE/STOP reason
  double newest_t_ = 0.0;   // newest admitted sample time (real time)
  std::optional<double> last_row_t_;
  bool finished_ = false;  // the last step or row is recorded
  std::string stop_reason_;
  std::vector<io::RunMetadata::Gap> gaps_;
  bool gap_open_ = false;                  // the last recorded instant was a gap
  std::optional<std::uint64_t> recorded_;  // last step recorded (lock-step)
};

}  // namespace mocam::services
