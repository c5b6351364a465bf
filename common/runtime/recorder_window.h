#pragma once

/// @file
/// Lock-step flow control towards the recorder (docs/DDS.md, "Lock-step flow control").
///
/// A lock-step run is paced by its agents only: each waits for the peers it needs, none for
/// the recorder. A loaded recorder could fall behind without bound, and a state sample it has
/// not yet received would then leave the writer's bounded history before it arrives: lost for
/// good, and the trace incomplete. So when a recorder takes part (RunSettings::recorded), it
/// reports the steps it has recorded, and each agent
///  * computes no step beyond `first missing + window` (first missing: the first step the
///    recorder still lacks), which bounds every writer's unacknowledged backlog well inside
///    its history; and
///  * keeps its own samples of the steps the recorder lacks, so that when it stalls at the
///    window's edge it can publish the first missing step again (an application-level repair
///    of a sample the transport lost).
/// Once the recorder leaves (done, failed, or its process gone) nothing is held back.

#include <cstdint>
#include <deque>
#include <vector>

#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

class RecorderWindow {
 public:
  /// Steps an agent may run ahead of the recorder. 4 RK4 stage samples per step: 64 steps
  /// keep at most ~260 samples (plus republications) unacknowledged, a quarter of the
  /// lock-step state history (services::StateQosForRun, 1024).
  static constexpr std::uint64_t kDefaultWindowSteps = 64;

  /// `enabled`: a recorder takes part in the run. A disabled window allows every step.
  explicit RecorderWindow(bool enabled, std::uint64_t window_steps = kDefaultWindowSteps);

  /// The recorder reports it has recorded every step up to and including `step`.
  void OnRecorded(std::uint64_t step);
  /// The recorder left the run: nothing is held back any more, nothing is kept.
  void OnRecorderGone();

  /// Whether the agent may compute and publish samples of step `step`.
  bool Allows(std::uint64_t step) const;
  /// The window holds the agent back (enabled and the recorder still there).
  bool active() const { return enabled_ && !gone_; }
  /// The first step the recorder has not reported recorded (0 before any report).
  std::uint64_t first_missing() const { return first_missing_; }
  /// The last step the agent may compute.
  std::uint64_t last_allowed() const { return first_missing_ + window_; }

  /// Keeps a sample this agent published (only while active and only of steps the recorder
  /// lacks).
  void Keep(const RobotSample& sample);
  /// The kept samples of the first missing step, oldest first: what a stalled agent publishes
  /// again.
  std::vector<RobotSample> FirstMissingStep() const;
  /// Samples kept (bounded by about (window + 1) × 4 while the recorder reports).
  std::size_t kept() const { return kept_.size(); }

 private:
  bool enabled_;
  bool gone_ = false;
  std::uint64_t window_;
  std::uint64_t first_missing_ = 0;
  std::deque<RobotSample> kept_;  // in publication order, steps ≥ first_missing_
};

}  // namespace mocam::runtime
