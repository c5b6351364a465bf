#pragma once

/// @file
/// Conversions between the model (core::Scenario, RobotStateSample, runtime::RobotSample,
/// RejectCounts) and the wire types generated from idl/mocam.idl. Scenario → message → scenario
/// is exact (doubles are copied, never recomputed). A robot state has two views of one message:
/// RobotStateSample (every field, what the admission filter checks) and runtime::RobotSample
/// (what the runtime computes with); each converts to and from msg::RobotState directly.

#include <stdexcept>

#include "common/core/scenario.h"
#include "common/dds/robot_state.h"
#include "common/dds/run_settings.h"
#include "common/dds/state_filter.h"
#include "common/runtime/robot_sample.h"
#include "idl/mocam.h"

namespace mocam::dds {

/// A value does not fit the wire type (an id longer than its bound, a shadower chasing an index
/// out of range) or a message does not describe a model (an unknown shadowee id, method or
/// mode). The message names the field and the value.
class ConversionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The scenario and run settings as one message. Throws ConversionError.
msg::Scenario ToMessage(const core::Scenario& scenario, const RunSettings& run);

/// What a process reconstructs from a scenario message.
struct ScenarioAndRun {
  core::Scenario scenario;
  RunSettings run;
};

/// Inverse of ToMessage; `shadower.chases` is resolved from the shadowee id back to its index.
/// Throws ConversionError. The result is not validated (the coordinator validated it before
/// publishing; a receiver may run ValidateScenario again).
ScenarioAndRun FromMessage(const msg::Scenario& message);

/// The scenario with its `run` block as the run goes (mode and time scale from `run.run`, which
/// the coordinator's command line may have set): what a fleet file is checked against.
core::Scenario ScenarioAsRun(const ScenarioAndRun& run);

/// Throws ConversionError if robot_id or reason exceed their bounds (64, 128 characters).
msg::RobotState ToMessage(const RobotStateSample& sample);
/// Copies every field; an out-of-range role or health value is kept (the filter rejects it).
RobotStateSample FromMessage(const msg::RobotState& message);

/// The state fields of `sample` (robot id, role, step, stage, t, position, velocity, input, r, θ,
/// heading ψ) as a message of robot `sample.robot` of `scenario`; the header fields (run,
/// incarnation, sequence, stamp, health, reason) are left zero for the writer to fill. Lock-step
/// stages map to wire stages 0..3 (stage 0 is the committed x_n); a real-time sample is
/// kStageCommitted. `sample.robot` must be a robot of `scenario`.
msg::RobotState ToMessage(const core::Scenario& scenario, const runtime::RobotSample& sample,
                          bool lockstep);
/// The runtime form of an admitted message of robot `robot` (kStageCommitted → stage 0).
runtime::RobotSample ToRobotSample(const msg::RobotState& message, int robot);

msg::RejectCounters ToMessage(const RejectCounts& counts);
RejectCounts FromMessage(const msg::RejectCounters& message);

}  // namespace mocam::dds
