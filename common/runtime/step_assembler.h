#pragma once

/// @file
/// Assembles the committed states x_n of a lock-step run from the robots' samples, which arrive
/// robot by robot and out of step with one another, into whole steps in order. The coordinator
/// (to watch the run) and the recorder (to write the trace) both use it.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "common/core/state.h"
#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

class StepAssembler {
 public:
  explicit StepAssembler(const core::Scenario& scenario);

  /// Keeps `sample` if it is a committed state (stage 0) of a step not yet handed out.
  void Add(const RobotSample& sample);

  struct Step {
    std::uint64_t n = 0;
    double t_s = 0.0;
    core::StateVector x;  ///< the state of (1) at t_n, every robot (unicycle headings included)
  };

  /// The next step, in order, once every robot's committed state of it has arrived.
  std::optional<Step> Next();

  /// As Next(), but when the next step is incomplete and a later one is complete, drops the
  /// incomplete ones and returns the later: for a watcher that needs the run's progress, not
  /// every step (the coordinator). Returns the number of steps skipped in `skipped`.
  std::optional<Step> NextSkippingGaps(std::uint64_t* skipped);

  /// The next step not yet complete, and the robots still missing from it.
  std::uint64_t pending_step() const { return next_; }
  std::vector<int> MissingRobots() const;

 private:
  core::StateLayout layout_;
  std::uint64_t next_ = 0;
  /// Per step: the robots' committed samples (by robot index).
  std::map<std::uint64_t, std::map<int, RobotSample>> steps_;
};

}  // namespace mocam::runtime
