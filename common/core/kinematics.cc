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

void StateDerivative(const Scenario& scenario, const StateVector& x, const std::vector<Vec2>& u,
                     StateVector* dxdt) {
  // The indices of (p, r, θ) do not depend on the headings: the holonomic layout, free to build
  // at every evaluation, serves them; x holds headings only if there are unicycles.
  const StateLayout layout(scenario.num_shadowees(), scenario.num_shadowers());
  dxdt->resize(x.size());
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    // (1): ẋ = u11, ẏ = u12.
    (*dxdt)[layout.p(k)] = u[Idx(k)].x();
    (*dxdt)[layout.p(k) + 1] = u[Idx(k)].y();
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Shadower& s = scenario.shadowers[Idx(j)];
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
    if (full.is_shadower(i)) {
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
  const StateLayout layout(scenario.num_shadowees(), scenario.num_shadowers());  // (p, r, θ)
  v->resize(Idx(layout.num_robots()));
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    (*v)[Idx(k)] = Vec2(dxdt[layout.p(k)], dxdt[layout.p(k) + 1]);
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const double theta = x[layout.theta(j)];
    // q = f + r e(θ)  ⇒  q̇ = ṙ e(θ) + r θ̇ e⊥(θ).
    (*v)[Idx(layout.shadower_robot(j))] =
        dxdt[layout.r(j)] * UnitVector(theta) +
        x[layout.r(j)] * dxdt[layout.theta(j)] * UnitNormal(theta);
  }
}

}  // namespace mocam::core
