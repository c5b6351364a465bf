#include "common/core/kinematics.h"

#include "common/core/index.h"
#include "common/core/speed_limits.h"

namespace mocam::core {

Vec2 ShadowerRates(const Shadower& s, double theta, const Vec2& u_own, const Vec2& p_chased,
                   const Vec2& u_chased) {
  // (1): ṙ = u01 cos θ + u02 sin θ;  θ̇ = (u12 cos θ − u11 sin θ) / |p − f|.
  const double r_dot = u_own.dot(UnitVector(theta));
  const double theta_dot = u_chased.dot(UnitNormal(theta)) / (p_chased - s.focal_point).norm();
  return {r_dot, theta_dot};
}

double DistanceRate(const Shadower& s, const Vec2& u_own) {
  // G: ṡ_j = −u_j · d_j; with u_j = −(1/δ) w_j, w_j = −L_s d_j, this is ṡ_j = −(1/δ_j) L_s.
  return -u_own.dot(*s.focal_direction);
}

void StateDerivative(const Scenario& scenario, const StateVector& x, const std::vector<Vec2>& u,
                     StateVector* dxdt) {
  // The indices of (p, r, θ, s) do not depend on the headings: the layout without them serves;
  // x holds headings only if there are unicycles.
  const StateLayout layout = StateLayout::WithoutHeadings(scenario);
  dxdt->resize(x.size());
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    // (1): ẋ = u11, ẏ = u12.
    (*dxdt)[layout.p(k)] = u[Idx(k)].x();
    (*dxdt)[layout.p(k) + 1] = u[Idx(k)].y();
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Shadower& s = scenario.shadowers[Idx(j)];
    if (layout.at_infinity(j)) {
      (*dxdt)[layout.s(j)] = DistanceRate(s, u[Idx(layout.shadower_robot(j))]);
      continue;
    }
    const Vec2 p(x[layout.p(s.chases)], x[layout.p(s.chases) + 1]);
    const Vec2 rates =
        ShadowerRates(s, x[layout.theta(j)], u[Idx(layout.shadower_robot(j))], p, u[Idx(s.chases)]);
    (*dxdt)[layout.r(j)] = rates.x();
    (*dxdt)[layout.theta(j)] = rates.y();
  }
  if (x.size() == layout.size()) return;
  const StateLayout full(scenario);
  for (int i = 0; i < full.num_robots(); ++i) {
    if (!full.is_unicycle(i)) continue;
    Vec2 z_dot = u[Idx(i)];
    if (full.is_shadower(i) && full.at_infinity(i - full.num_shadowees())) {
      const Shadower& s = scenario.shadowers[Idx(i - full.num_shadowees())];
      const Vec2 p_dot((*dxdt)[full.p(s.chases)], (*dxdt)[full.p(s.chases) + 1]);
      // G: q̇ = ṗ_σ − ṡ d.
      z_dot = p_dot - (*dxdt)[full.s(i - full.num_shadowees())] * *s.focal_direction;
    } else if (full.is_shadower(i)) {
      // q̇ = ṙ e(θ) + r θ̇ e⊥(θ): the control point's true velocity, not the input.
      const int j = i - full.num_shadowees();
      const double theta = x[full.theta(j)];
      z_dot = (*dxdt)[full.r(j)] * UnitVector(theta) +
              x[full.r(j)] * (*dxdt)[full.theta(j)] * UnitNormal(theta);
    }
    (*dxdt)[full.heading(i)] =
        HeadingRate(z_dot, x[full.heading(i)], BodyOf(scenario, i).unicycle->look_ahead);
  }
}

double HeadingRate(const Vec2& z_dot, double heading, double look_ahead) {
  return UnicycleCommandFor(z_dot, heading, look_ahead).omega;
}

void RobotVelocities(const Scenario& scenario, const StateVector& x, const StateVector& dxdt,
                     std::vector<Vec2>* v) {
  const StateLayout layout = StateLayout::WithoutHeadings(scenario);  // (p, r, θ, s)
  v->resize(Idx(layout.num_robots()));
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    (*v)[Idx(k)] = Vec2(dxdt[layout.p(k)], dxdt[layout.p(k) + 1]);
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    if (layout.at_infinity(j)) {
      const Shadower& s = scenario.shadowers[Idx(j)];
      // q = p_σ − s d  ⇒  q̇ = ṗ_σ − ṡ d  (docs/MATH.md G).
      (*v)[Idx(layout.shadower_robot(j))] =
          (*v)[Idx(s.chases)] - dxdt[layout.s(j)] * *s.focal_direction;
      continue;
    }
    const double theta = x[layout.theta(j)];
    // q = f + r e(θ)  ⇒  q̇ = ṙ e(θ) + r θ̇ e⊥(θ).
    (*v)[Idx(layout.shadower_robot(j))] =
        dxdt[layout.r(j)] * UnitVector(theta) +
        x[layout.r(j)] * dxdt[layout.theta(j)] * UnitNormal(theta);
  }
}

}  // namespace mocam::core
