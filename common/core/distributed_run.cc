#include "common/core/distributed_run.h"

#include <cmath>
#include <string>

#include "common/core/scenario_error.h"
#include "common/core/scenario_validation.h"

namespace mocam::core {
namespace {

void RequireFinitePositive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ScenarioError({}, field, FormatNumber(value), "must be finite and > 0");
  }
}

}  // namespace

void CheckDistributedRun(const Scenario& scenario, const RunOptions& run) {
  RequireFinitePositive("control_rate_hz", run.control_rate_hz);
  RequireFinitePositive("time_scale", run.time_scale);
  if (run.stale_timeout_ms <= 0) {
    throw ScenarioError({}, "stale_timeout_ms", std::to_string(run.stale_timeout_ms),
                        "must be > 0");
  }
  for (std::size_t j = 0; j < scenario.shadowers.size(); ++j) {
    const Shadower& h = scenario.shadowers[j];
    if (!h.at_infinity()) continue;
    throw ScenarioError({scenario.source, 0, 0},
                        "shadowers[" + std::to_string(j) + "].focal_direction",
                        FormatPoint(*h.focal_direction),
                        "a shadower at infinity (docs/MATH.md G) runs in mocam simulate only; "
                        "the distributed runs do not carry it yet");
  }
  if (run.mode == RunMode::kLockstep && scenario.integration.method != IntegratorKind::kRk4) {
    throw ScenarioError({scenario.source, 0, 0}, "integration.method", "dopri5",
                        "a lock-step run integrates with the fixed-step rk4 (an adaptive step "
                        "cannot be shared by separate processes)");
  }
}

}  // namespace mocam::core
