#pragma once

/// @file
/// The central reference simulator: integrates the closed loop (1) + (6) of every robot in one
/// process, with the fixed-step RK4 or the adaptive DOPRI5 of Boost.Odeint, records trace rows
/// and measures the run at every integration step.

#include <functional>
#include <string>
#include <vector>

#include "common/core/controller.h"
#include "common/core/measures.h"

namespace mocam::core {

/// The closed-loop vector field x ↦ dx/dt of (1) with the inputs of (6), in Boost.Odeint's
/// system signature. Holds scratch buffers: one instance per thread. Tracks every robot's
/// commanded peak (measures.h) over every evaluation, the stages of every step included.
class ClosedLoopSystem {
 public:
  explicit ClosedLoopSystem(const LyapunovFunction& L);

  /// dx/dt at x. Outside D the derivative is NaN and left_domain() becomes true.
  void operator()(const StateVector& x, StateVector& dxdt, double t);

  /// dx/dt at x and, at the same time, the inputs u (`input()`), L(x) and L̇(x).
  void Evaluate(const StateVector& x, StateVector* dxdt, double* L_value, double* L_dot);

  const std::vector<Vec2>& input() const { return u_; }
  const std::vector<Vec2>& positions() const { return ws_.z; }
  bool left_domain() const { return left_domain_; }
  /// Forgets an excursion outside D, for an integrator that undoes the step that made it.
  void ClearLeftDomain() { left_domain_ = false; }
  std::size_t evaluations() const { return evaluations_; }
  /// Every robot's largest commanded motion over every evaluation inside D so far.
  const CommandedPeakMonitor& commanded() const { return commanded_; }

 private:
  const LyapunovFunction& L_;
  ControllerWorkspace ws_;
  CommandedPeakMonitor commanded_;
  std::vector<Vec2> u_;
  bool left_domain_ = false;
  std::size_t evaluations_ = 0;
};

/// One recorded instant: what a row of trace.csv holds.
struct TraceRow {
  double t = 0.0;              ///< s
  StateVector x;               ///< the state of (1)
  std::vector<Vec2> position;  ///< z_i, m, world
  std::vector<Vec2> velocity;  ///< world velocity of each robot, m/s (kinematics.h)
  std::vector<Vec2> input;     ///< u_i of (6) after its speed-limit scale, m/s
  /// Per robot, read for unicycles only (docs/MATH.md F): heading ψ (rad), forward speed
  /// v = ż · e(ψ) (m/s) and turn rate ω = ż · e⊥(ψ) / ℓ (rad/s) that move its control point at
  /// `velocity`. Zero for a holonomic robot.
  std::vector<double> heading;
  std::vector<double> forward_speed;
  std::vector<double> turn_rate;
  double L = 0.0;      ///< L(x)
  double L_dot = 0.0;  ///< L̇ = Σ w·u = −Σ s δ|v|² (docs/MATH.md E)
};

/// Fills a TraceRow at state x (one evaluation of the closed loop).
TraceRow MakeTraceRow(ClosedLoopSystem& system, const Scenario& scenario, double t,
                      const StateVector& x);

struct SimulationResult {
  std::vector<TraceRow> rows;   ///< at the record interval, plus the final instant
  RunSummary summary;           ///< measured at every integration step; commanded peaks at every
                                ///< evaluation
  std::string stop_reason;      ///< "converged", "t_max", or why the run stopped early
  bool left_domain = false;     ///< an evaluation fell outside D (a step too large)
  std::size_t steps = 0;        ///< accepted integration steps
  std::size_t evaluations = 0;  ///< closed-loop evaluations
};

struct SimulationHooks {
  /// Called now and then with the current time; for progress display.
  std::function<void(double t_s, double t_max_s)> progress;
  /// Record trace rows (off for benchmarks of the integration alone).
  bool record = true;
};

/// Number of fixed steps of h = step_s that reach t_max (the last may be shorter).
std::size_t FixedStepCount(const IntegrationOptions& options);
/// Time of fixed step n: t_n = min(n h, t_max); computed from n so that it does not drift.
double FixedStepTime(const IntegrationOptions& options, std::size_t n);

/// Fixed-step runs record every RecordStride() steps: round(record_interval / h), at least 1.
std::size_t RecordStride(const IntegrationOptions& options);

/// Runs `scenario` (valid) with its IntegrationOptions.
SimulationResult Simulate(const Scenario& scenario, const SimulationHooks& hooks = {});

}  // namespace mocam::core
