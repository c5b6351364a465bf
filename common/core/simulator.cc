#include "common/core/simulator.h"

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

#include "common/core/kinematics.h"
#include "common/core/speed_limits.h"

namespace mocam::core {

namespace odeint = boost::numeric::odeint;

ClosedLoopSystem::ClosedLoopSystem(const LyapunovFunction& L)
    : L_(L),
      ws_(L.num_robots()),
      commanded_(L.scenario()),
      u_(static_cast<std::size_t>(L.num_robots())) {}

void ClosedLoopSystem::operator()(const StateVector& x, StateVector& dxdt, double /*t*/) {
  Evaluate(x, &dxdt, nullptr, nullptr);
}

void ClosedLoopSystem::Evaluate(const StateVector& x, StateVector* dxdt, double* L_value,
                                double* L_dot) {
  ++evaluations_;
  const double ldot = AllInputs(L_, x, &ws_, &u_, L_value);
  if (std::isnan(ldot)) {
    left_domain_ = true;
    dxdt->assign(x.size(), std::numeric_limits<double>::quiet_NaN());
  } else {
    StateDerivative(L_.scenario(), x, u_, dxdt);
    commanded_.AddClosedLoop(x, *dxdt);
  }
  if (L_dot != nullptr) *L_dot = ldot;
}

TraceRow MakeTraceRow(ClosedLoopSystem& system, const Scenario& scenario, double t,
                      const StateVector& x) {
  TraceRow row;
  row.t = t;
  row.x = x;
  StateVector dxdt;
  system.Evaluate(x, &dxdt, &row.L, &row.L_dot);
  row.position = system.positions();
  row.input = system.input();
  RobotVelocities(scenario, x, dxdt, &row.velocity);
  const StateLayout layout(scenario);
  const std::size_t n = row.velocity.size();
  row.heading.assign(n, 0.0);
  row.forward_speed.assign(n, 0.0);
  row.turn_rate.assign(n, 0.0);
  for (int i = 0; i < layout.num_robots(); ++i) {
    if (!layout.is_unicycle(i)) continue;
    // F: the (v, ω) that move the control point at its velocity.
    const double psi = x[layout.heading(i)];
    const UnicycleCommand c =
        UnicycleCommandFor(row.velocity[Idx(i)], psi, BodyOf(scenario, i).unicycle->look_ahead);
    row.heading[Idx(i)] = psi;
    row.forward_speed[Idx(i)] = c.v;
    row.turn_rate[Idx(i)] = c.omega;
  }
  return row;
}

std::size_t FixedStepCount(const IntegrationOptions& options) {
  return static_cast<std::size_t>(std::ceil(options.t_max_s / options.step_s - 1e-9));
}

double FixedStepTime(const IntegrationOptions& options, std::size_t n) {
  return std::min(static_cast<double>(n) * options.step_s, options.t_max_s);
}

std::size_t RecordStride(const IntegrationOptions& options) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(options.record_interval_s / options.step_s)));
}

namespace {

/// Shared bookkeeping of both integrators: per-step measures, recording, stopping.
class RunLoop {
 public:
  RunLoop(const LyapunovFunction& L, ClosedLoopSystem& system, const SimulationHooks& hooks,
          SimulationResult* result)
      : L_(L), system_(system), hooks_(hooks), result_(result), monitor_(L) {}

  /// Measures the state x reached at time t (an integration step end). Returns true to go on.
  bool Step(double t, const StateVector& x) {
    RobotPositions(L_.scenario(), x, &z_);
    const double L_value = L_.Value(z_);
    if (L_value == LyapunovFunction::kOutsideDomain || system_.left_domain()) {
      result_->left_domain = true;
      result_->stop_reason = "left the domain D at t = " + std::to_string(t) +
                             " s (the step is too large for the scenario)";
      return false;
    }
    const InstantMeasures& m = monitor_.Add(t, z_, L_value);
    if (hooks_.progress && (++since_progress_ >= 2000)) {
      since_progress_ = 0;
      hooks_.progress(t, L_.scenario().integration.t_max_s);
    }
    if (m.converged() && L_.scenario().integration.stop_when_converged) {
      result_->stop_reason = "converged";
      return false;
    }
    if (m.stalled && L_.scenario().integration.stop_when_stalled) {
      result_->stop_reason = "stalled";
      return false;
    }
    return true;
  }

  void Record(double t, const StateVector& x) {
    if (hooks_.record) result_->rows.push_back(MakeTraceRow(system_, L_.scenario(), t, x));
  }

  void Finish() {
    result_->summary = monitor_.summary();
    result_->summary.commanded_peak = system_.commanded().peaks();
    if (result_->stop_reason.empty()) result_->stop_reason = "t_max";
    result_->evaluations = system_.evaluations();
  }

 private:
  const LyapunovFunction& L_;
  ClosedLoopSystem& system_;
  const SimulationHooks& hooks_;
  SimulationResult* result_;
  RunMonitor monitor_;
  std::vector<Vec2> z_;
  int since_progress_ = 0;
};

void RunRk4(const Scenario& scenario, ClosedLoopSystem& system, RunLoop& loop,
            SimulationResult* result) {
  const IntegrationOptions& opt = scenario.integration;
  const std::size_t num_steps = FixedStepCount(opt);
  const std::size_t stride = RecordStride(opt);
  odeint::runge_kutta4<StateVector> stepper;
  StateVector x = InitialState(scenario);
  loop.Record(0.0, x);
  if (!loop.Step(0.0, x)) return;
  double t = 0.0;
  for (std::size_t n = 1; n <= num_steps; ++n) {
    const double t_next = FixedStepTime(opt, n);
    stepper.do_step(std::ref(system), x, t, t_next - t);
    t = t_next;
    ++result->steps;
    const bool go_on = loop.Step(t, x);
    if (!result->left_domain && (n % stride == 0 || !go_on || n == num_steps)) loop.Record(t, x);
    if (!go_on) return;
  }
}

void RunDopri5(const Scenario& scenario, ClosedLoopSystem& system, RunLoop& loop,
               SimulationResult* result) {
  const IntegrationOptions& opt = scenario.integration;
  auto stepper = odeint::make_dense_output(opt.abs_tol, opt.rel_tol,
                                           odeint::runge_kutta_dopri5<StateVector>());
  StateVector x = InitialState(scenario);
  stepper.initialize(x, 0.0, opt.step_s);
  loop.Record(0.0, x);
  if (!loop.Step(0.0, x)) return;
  std::size_t next_record = 1;
  StateVector x_record(x.size());
  constexpr int kMaxDomainRetries = 30;  // 4^-30 ≈ 1e-18 of the step: D is not reachable
  int domain_retries = 0;
  while (stepper.current_time() < opt.t_max_s) {
    // Do not step past t_max: shrink the last step.
    if (stepper.current_time() + stepper.current_time_step() > opt.t_max_s) {
      stepper.initialize(stepper.current_state(), stepper.current_time(),
                         opt.t_max_s - stepper.current_time());
    }
    const auto [t0, t1] = stepper.do_step(std::ref(system));
    if (system.left_domain() && domain_retries < kMaxDomainRetries) {
      // A stage of this step fell outside D, where the field is NaN. Odeint's error control
      // does not see NaN (it rejects a step only when its error estimate is > 1), so it accepted
      // the step: undo it and retry from t0 with a quarter of the step, as a rejected step would
      // be. After kMaxDomainRetries in a row the run stops as having left D.
      ++domain_retries;
      const StateVector x0 = stepper.previous_state();
      stepper.initialize(x0, t0, 0.25 * (t1 - t0));
      system.ClearLeftDomain();
      continue;
    }
    domain_retries = 0;
    ++result->steps;
    // Dense output at the record instants inside the step, (t0, t1). Every instant ≤ t0 was
    // consumed by an earlier step, so the loop never stalls; an instant on t1 itself is recorded
    // below from the step's own state, once, together with a final row.
    double t_rec = static_cast<double>(next_record) * opt.record_interval_s;
    for (; t_rec < t1; t_rec = static_cast<double>(++next_record) * opt.record_interval_s) {
      stepper.calc_state(t_rec, x_record);
      loop.Record(t_rec, x_record);
    }
    const bool on_record_instant = t_rec == t1;
    if (on_record_instant) ++next_record;
    const bool go_on = loop.Step(t1, stepper.current_state());
    if (result->left_domain) return;
    const bool last = !go_on || t1 >= opt.t_max_s;
    if (on_record_instant || last) loop.Record(t1, stepper.current_state());
    if (last) return;
  }
}

}  // namespace

SimulationResult Simulate(const Scenario& scenario, const SimulationHooks& hooks) {
  const LyapunovFunction L(scenario);
  ClosedLoopSystem system(L);
  SimulationResult result;
  RunLoop loop(L, system, hooks, &result);
  if (scenario.integration.method == IntegratorKind::kRk4) {
    RunRk4(scenario, system, loop, &result);
  } else {
    RunDopri5(scenario, system, loop, &result);
  }
  loop.Finish();
  return result;
}

}  // namespace mocam::core
