#pragma once

/// @file
/// The rules a distributed run applies to its scenario and run options, in one pure function:
/// the coordinator refuses a run that breaks them, and `mocam run` refuses it the same way
/// before it starts any process.

#include "common/core/scenario.h"

namespace mocam::core {

/// Checks `run` (the scenario's run block with the command line's values over it) and the
/// scenario for a distributed run; throws ScenarioError naming the first rule broken:
///   - control_rate_hz and time_scale are finite and > 0, stale_timeout_ms > 0;
///   - a lock-step run integrates with the fixed-step rk4: every process must take the same
///     steps, which an adaptive, error-controlled step cannot promise (docs/MATH.md C);
///   - no shadower is at infinity (docs/MATH.md G): the wire types and the agents do not carry
///     one yet.
void CheckDistributedRun(const Scenario& scenario, const RunOptions& run);

}  // namespace mocam::core
