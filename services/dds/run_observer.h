#pragma once

/// @file
/// Watching a run from outside the robots (coordinator, recorder): every robot's state topic
/// through the admission filter, whole lock-step steps in order, the latest state of each robot
/// in real time, and the rule that ends a run.

#include <map>
#include <optional>

#include "common/core/lyapunov.h"
#include "common/core/measures.h"
#include "common/runtime/step_assembler.h"
#include "services/dds/service_support.h"

namespace mocam::services {

class RunObserver {
 public:
  /// `run` must outlive the observer.
  explicit RunObserver(const dds::ScenarioAndRun& run);

  /// Admits a state sample; returns whether it was admitted.
  bool OnState(const StateArrival& arrival);
  /// True if the lost writer was the robot's bound source (StateFilter::OnWriterLost).
  bool OnWriterLost(const WriterLost& lost);

  /// Lock-step: the next whole committed step x_n, if every robot's has arrived.
  std::optional<runtime::StepAssembler::Step> NextStep() { return steps_.Next(); }
  /// Lock-step, for watching progress only: skips steps a sample of which never arrived.
  std::optional<runtime::StepAssembler::Step> NextStepSkippingGaps(std::uint64_t* skipped) {
    return steps_.NextSkippingGaps(skipped);
  }
  const runtime::StepAssembler& steps() const { return steps_; }

  /// Real time: the state of (1) from the latest admitted sample of every robot, or nullopt
  /// while a robot has published none.
  std::optional<core::StateVector> LatestState() const;
  /// Real time: the state of (1) at the time of the newest latest sample, every robot's
  /// position extrapolated from its latest sample with the velocity it published
  /// (z + v (t − t_s)), so that a recorded row does not join robots as they were at different
  /// instants. nullopt while a robot has published none. `t_s` receives the time.
  std::optional<core::StateVector> AlignedLatestState(double* t_s) const;

  /// Latest admitted sample of every robot that has one, by robot index.
  const std::map<int, runtime::RobotSample>& latest() const { return latest_; }

  /// Whether the run ends at this instant: converged (if the scenario stops on convergence) or
  /// its end reached — the last fixed step (lock-step) or t_max (real time). Same rule as
  /// core::Simulate, so a lock-step run ends on the same step.
  bool EndsRun(const core::InstantMeasures& m, std::uint64_t step, double t_s) const;

  dds::StateFilter& filter() { return filter_; }
  const core::LyapunovFunction& L() const { return L_; }
  bool lockstep() const { return run_.run.mode == dds::RunMode::kLockstep; }

 private:
  const dds::ScenarioAndRun& run_;
  core::LyapunovFunction L_;
  dds::StateFilter filter_;
  runtime::StepAssembler steps_;
  std::map<int, runtime::RobotSample> latest_;
};

}  // namespace mocam::services
