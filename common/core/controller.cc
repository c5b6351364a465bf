#include "common/core/controller.h"

#include <algorithm>
#include <cmath>

#include "common/core/index.h"
#include "common/core/speed_limits.h"

namespace mocam::core {

namespace {

/// ψ of `robot` from x if it is a unicycle (its limits turn with it), else 0 (unread).
double HeadingOf(const StateLayout& layout, int robot, const StateVector& x) {
  return layout.is_unicycle(robot) ? x[layout.heading(robot)] : 0.0;
}

/// Whether a shadowee or shadower has any limit (docs/MATH.md E, F): a cheap test that spares
/// the unlimited robots LimitsOf in the control loop.
template <typename Robot>
bool HasLimits(const Robot& robot) {
  return robot.max_speed ||
         (robot.kinematics == Kinematics::kUnicycle && robot.unicycle.max_turn_rate);
}

/// Positions of the robots in `robots` (ascending, so shadowees first: a shadower at infinity
/// finds its shadowee's position, which its list holds) only; the others keep whatever they held.
void PositionsOf(const Scenario& scenario, const StateLayout& layout,
                 const std::vector<int>& robots, const StateVector& x, std::vector<Vec2>* z) {
  for (int i : robots) {
    if (layout.is_shadower(i)) {
      const int j = i - layout.num_shadowees();
      const Shadower& s = scenario.shadowers[Idx(j)];
      (*z)[Idx(i)] = ShadowerPosition(s, layout, j, x, (*z)[Idx(s.chases)]);
    } else {
      (*z)[Idx(i)] = Vec2(x[layout.p(i)], x[layout.p(i) + 1]);
    }
  }
}

}  // namespace

Vec2 ApplySpeedLimit(const Vec2& u, const std::optional<double>& max_speed) {
  if (!max_speed) return u;
  const double speed = u.norm();
  return speed > *max_speed ? Vec2((*max_speed / speed) * u) : u;
}

ControlInput RobotInput(const LyapunovFunction& L, int robot, const StateVector& x,
                        const std::vector<Vec2>& z, const std::vector<Vec2>& grad,
                        const Vec2& u_chased) {
  const Scenario& scenario = L.scenario();
  const StateLayout& layout = L.layout();
  ControlInput out;
  if (layout.is_shadower(robot)) {
    const int j = robot - layout.num_shadowees();
    const Shadower& s = scenario.shadowers[Idx(j)];
    if (layout.at_infinity(j)) {
      const Vec2& d = *s.focal_direction;
      // G: ∂L/∂s_j = (∂L/∂U_j) s_j − ∇_{q_j} L|_U · d_j = −∇_{q_j} L · d_j, the gradient in z
      // holding U_j = ½|q_j − p_σ(j)|². w = −L_s d and ṡ = −u · d give w · u = L_s ṡ, and with
      // δ_j1 = δ_j2 = δ_j the law ṡ_j = −(1/δ_j) ∂L/∂s_j of G.
      const double L_s = -grad[Idx(robot)].dot(d);
      out.w = -L_s * d;
      out.u = -out.w.cwiseQuotient(s.gains.delta);
      if (HasLimits(s)) {
        // E at infinity: the true velocity is s a + t, a = (v · d) d the part along d that
        // ṡ uses and t = ṗ_σ(j), the whole velocity of the scaled shadowee.
        const VelocityLimits limits = LimitsOf(scenario, robot, HeadingOf(layout, robot, x));
        out.scale = ShadowerScale(limits, out.u.dot(d) * d, u_chased);
        if (out.scale < 1.0) out.u *= out.scale;
      }
      return out;
    }
    const double theta = x[layout.theta(j)];
    const Vec2 e = UnitVector(theta);
    // (6): u01 = −(1/δ1) L_r cos θ, u02 = −(1/δ2) L_r sin θ, with L_r = ∇_q L · e(θ).
    const double L_r = grad[Idx(robot)].dot(e);
    out.w = L_r * e;
    out.u = -out.w.cwiseQuotient(s.gains.delta);
    if (HasLimits(s)) {
      const VelocityLimits limits = LimitsOf(scenario, robot, HeadingOf(layout, robot, x));
      // E: the true velocity is s a + t, a = (v · e) e the radial part (1) uses and
      // t = r θ̇ e⊥ = (r / ρ)(u_σ · e⊥) e⊥ the tangential part the scaled shadowee sets.
      const Vec2 e_perp = UnitNormal(theta);
      const double rho = (z[Idx(s.chases)] - s.focal_point).norm();
      const Vec2 radial = out.u.dot(e) * e;
      const Vec2 tangential = (x[layout.r(j)] / rho) * u_chased.dot(e_perp) * e_perp;
      out.scale = ShadowerScale(limits, radial, tangential);
      if (out.scale < 1.0) out.u *= out.scale;
    }
    return out;
  }
  const int k = robot;
  const Shadowee& s = scenario.shadowees[Idx(k)];
  const Vec2& p = z[Idx(k)];
  out.w = grad[Idx(k)];
  for (int j : L.Chasers(k)) {
    if (layout.at_infinity(j)) {
      // G: q_j = p_k − s_j d_j moves with p_k, so ∂L/∂p_k adds ∇_{q_j} L.
      out.w += grad[Idx(layout.shadower_robot(j))];
      continue;
    }
    const double theta = x[layout.theta(j)];
    const Vec2 e_perp = UnitNormal(theta);
    // L_θ = ∂L/∂θ_j = r_j ∇_{q_j} L · e⊥(θ_j), and ρ = √(2S) = |p − f_j|.
    const double L_theta = x[layout.r(j)] * grad[Idx(layout.shadower_robot(j))].dot(e_perp);
    const double rho = (p - scenario.shadowers[Idx(j)].focal_point).norm();
    out.w += (L_theta / rho) * e_perp;
  }
  // (6): u11 = −(1/δ3)(L_x − L_θ sin θ / √(2S)), u12 = −(1/δ4)(L_y + L_θ cos θ / √(2S)).
  out.u = -out.w.cwiseQuotient(s.gains.delta);
  // E: s_k = ShadoweeScale of its own limits and its chasers' loads b_j, taken one by one so
  // that the control loop does not allocate.
  if (HasLimits(s)) out.scale = ScaleWithin(LimitsOf(scenario, k, HeadingOf(layout, k, x)), out.u);
  for (int j : L.Chasers(k)) {
    if (!HasLimits(scenario.shadowers[Idx(j)])) continue;
    const int chaser = layout.shadower_robot(j);
    const VelocityLimits limits = LimitsOf(scenario, chaser, HeadingOf(layout, chaser, x));
    if (layout.at_infinity(j)) {
      // E at infinity: a chaser at infinity moves with its shadowee, b_j = v.
      out.scale = std::min(out.scale, ScaleWithin(limits, out.u, kTangentialShare));
      continue;
    }
    const double theta = x[layout.theta(j)];
    const Vec2 e_perp = UnitNormal(theta);
    const double rho = (p - scenario.shadowers[Idx(j)].focal_point).norm();
    // b_j = (r_j / ρ_j)(v · e⊥(θ_j)) e⊥(θ_j): the chaser's tangential velocity per unit of s_k.
    const Vec2 b = (x[layout.r(j)] / rho) * out.u.dot(e_perp) * e_perp;
    out.scale = std::min(out.scale, ScaleWithin(limits, b, kTangentialShare));
  }
  if (out.scale < 1.0) out.u *= out.scale;
  return out;
}

double AllInputs(const LyapunovFunction& L, const StateVector& x, ControllerWorkspace* ws,
                 std::vector<Vec2>* u, double* L_value) {
  RobotPositions(L.scenario(), x, &ws->z);
  const double value = L.ValueAndGradient(ws->z, &ws->grad);
  if (L_value != nullptr) *L_value = value;
  const int n = L.num_robots();
  u->resize(Idx(n));
  if (value == LyapunovFunction::kOutsideDomain) {
    for (Vec2& ui : *u) ui.setZero();
    return std::nan("");
  }
  ws->input.resize(Idx(n));
  const StateLayout& layout = L.layout();
  double L_dot = 0.0;
  // Robots are numbered shadowees first: every shadower finds its shadowee's scaled input.
  for (int i = 0; i < n; ++i) {
    const Vec2 u_chased =
        layout.is_shadower(i)
            ? (*u)[Idx(L.scenario().shadowers[Idx(i - layout.num_shadowees())].chases)]
            : Vec2::Zero();
    const ControlInput& in = ws->input[Idx(i)] = RobotInput(L, i, x, ws->z, ws->grad, u_chased);
    (*u)[Idx(i)] = in.u;
    L_dot += in.w.dot(in.u);  // L̇ = Σ w·u = −Σ s δ v² with u = s v, v = −w./δ
  }
  return L_dot;
}

bool ShareInput(const LyapunovFunction& L, int robot, const StateVector& x, ControllerWorkspace* ws,
                ControlInput* input, const Vec2& u_chased) {
  const Scenario& scenario = L.scenario();
  const StateLayout& layout = L.layout();
  ws->z.resize(Idx(L.num_robots()));
  ws->grad.resize(Idx(L.num_robots()));
  PositionsOf(scenario, layout, L.RequiredRobots(robot), x, &ws->z);
  if (!L.ShareGradient(robot, ws->z, &ws->grad)) return false;
  *input = RobotInput(L, robot, x, ws->z, ws->grad, u_chased);
  return true;
}

}  // namespace mocam::core
