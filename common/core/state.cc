#include "common/core/state.h"

#include <cmath>

#include "common/core/controller.h"

namespace mocam::core {

namespace {

/// The heading of the control point's velocity at x0 under (6) with every limit ignored, for
/// each unicycle robot without a given heading (0 when that velocity is zero or x0 is outside
/// D); the given heading for the others; 0 for holonomic robots. Per robot.
std::vector<double> DefaultHeadings(const Scenario& scenario, const StateVector& x0) {
  const StateLayout layout(scenario);
  const int n = layout.num_robots();
  std::vector<double> psi(Idx(n), 0.0);
  bool wanted = false;
  for (int i = 0; i < n; ++i) {
    const RobotBody body = BodyOf(scenario, i);
    if (body.kinematics != Kinematics::kUnicycle) continue;
    if (body.unicycle->heading) {
      psi[Idx(i)] = *body.unicycle->heading;
    } else {
      wanted = true;
    }
  }
  if (!wanted) return psi;
  const LyapunovFunction L(scenario);
  std::vector<Vec2> z;
  std::vector<Vec2> grad;
  RobotPositions(scenario, x0, &z);
  if (L.ValueAndGradient(z, &grad) == LyapunovFunction::kOutsideDomain) return psi;
  // v = −w ./ δ of (6), unscaled: w does not depend on the limits.
  std::vector<Vec2> v(Idx(n));
  for (int i = 0; i < n; ++i) {
    const Gains& gains = layout.is_shadower(i)
                             ? scenario.shadowers[Idx(i - layout.num_shadowees())].gains
                             : scenario.shadowees[Idx(i)].gains;
    v[Idx(i)] = -RobotInput(L, i, x0, z, grad).w.cwiseQuotient(gains.delta);
  }
  for (int i = 0; i < n; ++i) {
    const RobotBody body = BodyOf(scenario, i);
    if (body.kinematics != Kinematics::kUnicycle || body.unicycle->heading) continue;
    Vec2 z_dot = v[Idx(i)];
    if (layout.is_shadower(i) && layout.at_infinity(i - layout.num_shadowees())) {
      // G: q̇ = ṗ_σ − ṡ d with ṡ = −v_j · d.
      const Shadower& s = scenario.shadowers[Idx(i - layout.num_shadowees())];
      const Vec2& d = *s.focal_direction;
      z_dot = v[Idx(s.chases)] + v[Idx(i)].dot(d) * d;
    } else if (layout.is_shadower(i)) {
      // q̇ = ṙ e + r θ̇ e⊥ with ṙ = v_j · e and θ̇ = v_σ · e⊥ / ρ (1).
      const int j = i - layout.num_shadowees();
      const Shadower& s = scenario.shadowers[Idx(j)];
      const double theta = x0[layout.theta(j)];
      const Vec2 e = UnitVector(theta);
      const Vec2 e_perp = UnitNormal(theta);
      const double rho = (z[Idx(s.chases)] - s.focal_point).norm();
      z_dot =
          v[Idx(i)].dot(e) * e + (x0[layout.r(j)] / rho) * v[Idx(s.chases)].dot(e_perp) * e_perp;
    }
    if (z_dot.x() != 0.0 || z_dot.y() != 0.0) psi[Idx(i)] = std::atan2(z_dot.y(), z_dot.x());
  }
  return psi;
}

/// x(0) without the headings.
StateVector PositionState(const Scenario& scenario) {
  const StateLayout layout(scenario);
  StateVector x(layout.size());
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    const Vec2& p0 = scenario.shadowees[Idx(k)].initial_position;
    x[layout.p(k)] = p0.x();
    x[layout.p(k) + 1] = p0.y();
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Shadower& s = scenario.shadowers[Idx(j)];
    if (layout.at_infinity(j)) {
      x[layout.s(j)] = s.initial_distance;
      continue;
    }
    x[layout.r(j)] = s.initial_r;
    x[layout.theta(j)] = s.initial_theta;
  }
  return x;
}

}  // namespace

StateLayout StateLayout::WithoutHeadings(const Scenario& scenario) {
  StateLayout layout(scenario.num_shadowees(), scenario.num_shadowers());
  bool any = false;
  for (const Shadower& s : scenario.shadowers) any = any || s.at_infinity();
  if (!any) return layout;
  layout.shadower_at_.resize(Idx(layout.num_shadowers_));
  layout.at_infinity_.resize(Idx(layout.num_shadowers_));
  std::size_t next = 2 * Idx(layout.num_shadowees_);
  for (int j = 0; j < layout.num_shadowers_; ++j) {
    const bool at_infinity = scenario.shadowers[Idx(j)].at_infinity();
    layout.shadower_at_[Idx(j)] = next;
    layout.at_infinity_[Idx(j)] = at_infinity ? 1 : 0;
    next += at_infinity ? 1 : 2;  // s_j, or (r_j, θ_j)
  }
  layout.base_size_ = next;
  return layout;
}

StateLayout::StateLayout(const Scenario& scenario) : StateLayout(WithoutHeadings(scenario)) {
  // Built at every evaluation of the closed loop: read the kinematics directly, not BodyOf.
  const auto add = [this](int robot, Kinematics kinematics) {
    if (kinematics != Kinematics::kUnicycle) return;
    if (heading_slot_.empty()) heading_slot_.assign(Idx(num_robots()), -1);
    heading_slot_[Idx(robot)] = num_unicycles_++;
  };
  for (int k = 0; k < num_shadowees_; ++k) add(k, scenario.shadowees[Idx(k)].kinematics);
  for (int j = 0; j < num_shadowers_; ++j) {
    add(shadower_robot(j), scenario.shadowers[Idx(j)].kinematics);
  }
}

RobotBody BodyOf(const Scenario& scenario, int robot) {
  RobotBody body;
  const auto fill = [&body](const auto& r) {
    body.kinematics = r.kinematics;
    body.max_speed = r.max_speed;
    if (r.kinematics == Kinematics::kUnicycle) body.unicycle = &r.unicycle;
  };
  if (robot < scenario.num_shadowees()) {
    fill(scenario.shadowees[Idx(robot)]);
  } else {
    fill(scenario.shadowers[Idx(robot - scenario.num_shadowees())]);
  }
  return body;
}

double InitialHeading(const Scenario& scenario, int robot) {
  const RobotBody body = BodyOf(scenario, robot);
  if (body.kinematics != Kinematics::kUnicycle) return 0.0;
  if (body.unicycle->heading) return *body.unicycle->heading;
  return DefaultHeadings(scenario, PositionState(scenario))[Idx(robot)];
}

StateVector InitialState(const Scenario& scenario) {
  const StateLayout layout(scenario);
  StateVector x = PositionState(scenario);
  if (layout.num_unicycles() == 0) return x;
  const std::vector<double> psi = DefaultHeadings(scenario, x);
  for (int i = 0; i < layout.num_robots(); ++i) {
    if (layout.is_unicycle(i)) x[layout.heading(i)] = psi[Idx(i)];
  }
  return x;
}

Vec2 ShadowerPosition(const Shadower& s, const StateLayout& layout, int j, const StateVector& x,
                      const Vec2& p_chased) {
  // G: q_j = p_σ(j) − s_j d_j.
  if (layout.at_infinity(j)) return p_chased - x[layout.s(j)] * *s.focal_direction;
  // q_j = f_j + r_j e(θ_j)  (Section II of the paper)
  return s.focal_point + x[layout.r(j)] * UnitVector(x[layout.theta(j)]);
}

void RobotPositions(const Scenario& scenario, const StateVector& x, std::vector<Vec2>* z) {
  const StateLayout layout = StateLayout::WithoutHeadings(scenario);
  z->resize(Idx(layout.num_robots()));
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    (*z)[Idx(k)] = Vec2(x[layout.p(k)], x[layout.p(k) + 1]);
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Shadower& s = scenario.shadowers[Idx(j)];
    (*z)[Idx(layout.shadower_robot(j))] = ShadowerPosition(s, layout, j, x, (*z)[Idx(s.chases)]);
  }
}

}  // namespace mocam::core
