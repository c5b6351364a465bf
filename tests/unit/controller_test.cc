// Properties of the controller (6), generalised (common/core/controller.h): L̇ = −Σ δ|u|², L̇ as
// the directional derivative of L along the closed loop (which checks (1) and (6) together), the
// reduction to the paper's (6), the equilibrium, each robot's share against the full evaluation,
// the exactness of RequiredRobots, and the speed limits on the true velocity (docs/MATH.md E, F)
// for teams mixing holonomic and unicycle robots, and for teams mixing shadowers with focal
// points and at infinity (docs/MATH.md G).

#include "common/core/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "common/core/index.h"
#include "common/core/kinematics.h"
#include "common/core/speed_limits.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"
#include "tests/support/random_scenarios.h"

namespace mocam::core {

namespace {

using testing::Random;
using testing::RandomScenario;
using testing::RandomScenarioOptions;
using testing::RandomState;
using testing::RandomStateOptions;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Sample = testing::StateSample;
using testing::MultiRobotSamples;
using testing::PaperSamples;

std::vector<Sample> AllSamples(std::uint64_t seed) {
  std::vector<Sample> out = PaperSamples(seed, 200);
  for (Sample& s : MultiRobotSamples(seed + 1, 40, 5)) out.push_back(std::move(s));
  for (Sample& s : testing::InfinitySamples(seed + 2, 30, 5)) out.push_back(std::move(s));
  return out;
}

const Gains& GainsOf(const Scenario& s, int robot) {
  const int M = s.num_shadowees();
  return robot < M ? s.shadowees[Idx(robot)].gains : s.shadowers[Idx(robot - M)].gains;
}

double LOfState(const LyapunovFunction& L, const Scenario& s, const StateVector& x) {
  std::vector<Vec2> z;
  RobotPositions(s, x, &z);
  return L.Value(z);
}

// −Σ_i (δ_i1 u_i1² + δ_i2 u_i2²).
double MinusDeltaWeightedSpeed(const Scenario& s, const std::vector<Vec2>& u) {
  double sum = 0.0;
  for (int i = 0; i < s.num_robots(); ++i) {
    const Vec2& d = GainsOf(s, i).delta;
    sum += d.x() * u[Idx(i)].x() * u[Idx(i)].x() + d.y() * u[Idx(i)].y() * u[Idx(i)].y();
  }
  return -sum;
}

TEST(ControllerTest, LdotIsMinusDeltaWeightedSpeed) {
  double worst = 0.0;
  for (const Sample& sample : AllSamples(101)) {
    const LyapunovFunction L(sample.scenario);
    ControllerWorkspace ws(L.num_robots());
    std::vector<Vec2> u;
    double value = 0.0;
    const double L_dot = AllInputs(L, sample.x, &ws, &u, &value);
    EXPECT_DOUBLE_EQ(value, LOfState(L, sample.scenario, sample.x));
    const double expected = MinusDeltaWeightedSpeed(sample.scenario, u);
    // Σ w·u against −Σ δ u² with u = −w./δ: equal up to rounding of the sums, 1e-13 relative.
    EXPECT_NEAR(L_dot, expected, 1e-13 * std::abs(expected));
    EXPECT_LE(L_dot, 0.0);
    worst = std::max(worst, std::abs(L_dot - expected) / std::max(1e-300, std::abs(expected)));
  }
  std::printf("L_dot vs -sum delta u^2, 550 points: max rel err %.3g\n", worst);
}

// The L̇ of AllInputs against the directional derivative of L along the closed-loop field
// F = dx/dt of (1) with the inputs of (6): (L(x + εF) − L(x − εF)) / 2ε. This checks the
// kinematics (1) and the law (6) together: any error in either breaks the identity.
// ε = 1e-6·max(1, |x|∞) / |F|∞ moves the state by 1e-6 of its scale. The truncation error is
// O(ε² |F|³ |∂³L|), the rounding error ε_mach |L| / ε; the tolerance is 1e-6·max(1, |L̇|) plus
// the rounding floor 1e-15·|L| / ε (ε_mach |L| / ε with a factor 5).
double WorstDirectionalError(const std::vector<Sample>& samples, double* worst_in_tol) {
  double worst = 0.0;
  *worst_in_tol = 0.0;
  for (const Sample& sample : samples) {
    const Scenario& s = sample.scenario;
    const LyapunovFunction L(s);
    ControllerWorkspace ws(L.num_robots());
    std::vector<Vec2> u;
    double value = 0.0;
    const double L_dot = AllInputs(L, sample.x, &ws, &u, &value);
    StateVector F;
    StateDerivative(s, sample.x, u, &F);
    double x_scale = 1.0;
    double F_scale = 0.0;
    for (std::size_t i = 0; i < F.size(); ++i) {
      x_scale = std::max(x_scale, std::abs(sample.x[i]));
      F_scale = std::max(F_scale, std::abs(F[i]));
    }
    if (F_scale == 0.0) continue;
    const double eps = 1e-6 * x_scale / F_scale;
    StateVector xp = sample.x;
    StateVector xm = sample.x;
    for (std::size_t i = 0; i < F.size(); ++i) {
      xp[i] += eps * F[i];
      xm[i] -= eps * F[i];
    }
    const double fd = (LOfState(L, s, xp) - LOfState(L, s, xm)) / (2.0 * eps);
    const double tol = 1e-6 * std::max(1.0, std::abs(L_dot)) + 1e-15 * std::abs(value) / eps;
    EXPECT_NEAR(fd, L_dot, tol);
    worst = std::max(worst, std::abs(fd - L_dot) / std::max(1.0, std::abs(L_dot)));
    *worst_in_tol = std::max(*worst_in_tol, std::abs(fd - L_dot) / tol);
  }
  return worst;
}

TEST(ControllerTest, LdotIsDirectionalDerivativeAlongClosedLoop) {
  double in_tol = 0.0;
  const double worst = WorstDirectionalError(AllSamples(102), &in_tol);
  std::printf(
      "L_dot vs d/de L(x + e dx/dt), 550 points: max err / max(1, |L_dot|) = %.3g "
      "(%.3g of tol)\n",
      worst, in_tol);
}

// The paper's partial derivatives of (5), derived by hand in its own variables (x, y, r, θ),
// independently of the core's ∇_z L and chain rule, and (6) from them.
struct PaperInputs {
  double u01, u02, u11, u12, L_dot;
};

PaperInputs PaperControlLaw(double x, double y, double r, double theta, const Scenario& s) {
  const Gains& g1 = s.shadowers[0].gains;  // α1, β1l, γ, δ1, δ2
  const Gains& g2 = s.shadowees[0].gains;  // α2, β2l, δ3, δ4
  const double a = s.shadowers[0].focal_point.x();
  const double b = s.shadowers[0].focal_point.y();
  const double p1 = s.shadowees[0].target.x();
  const double p2 = s.shadowees[0].target.y();
  const double c = std::cos(theta);
  const double sn = std::sin(theta);
  const double dX = a + r * c - x;  // x0 − x
  const double dY = b + r * sn - y;
  // (2a) V1 and its partials.
  const double V1 = 0.5 * (dX * dX + dY * dY);
  const double V1_x = -dX, V1_y = -dY;
  const double V1_r = dX * c + dY * sn;
  const double V1_th = r * (-dX * sn + dY * c);
  // (2b) V2, (3) S.
  const double V2 = 0.5 * ((x - p1) * (x - p1) + (y - p2) * (y - p2));
  const double V2_x = x - p1, V2_y = y - p2;
  const double S = 0.5 * ((x - a) * (x - a) + (y - b) * (y - b));
  const double S_x = x - a, S_y = y - b;
  const double gamma = g1.gamma;
  double L_x = g1.alpha * V1_x + g2.alpha * V2_x + gamma * (V2_x * S - V2 * S_x) / (S * S);
  double L_y = g1.alpha * V1_y + g2.alpha * V2_y + gamma * (V2_y * S - V2 * S_y) / (S * S);
  double L_r = g1.alpha * V1_r;
  double L_th = g1.alpha * V1_th;
  for (const Obstacle& o : s.obstacles) {
    const double o1 = o.center.x(), o2 = o.center.y(), ro = o.radius;
    const double eX = a + r * c - o1, eY = b + r * sn - o2;
    // (4a) W1l and its partials in r and θ.
    const double W1 = 0.5 * (eX * eX + eY * eY - ro * ro);
    const double W1_r = eX * c + eY * sn;
    const double W1_th = r * (-eX * sn + eY * c);
    // (4b) W2l and its partials in x and y.
    const double W2 = 0.5 * ((x - o1) * (x - o1) + (y - o2) * (y - o2) - ro * ro);
    const double W2_x = x - o1, W2_y = y - o2;
    // β1l V1/W1l depends on x, y through V1 only; β2l V2/W2l on x, y only.
    L_x += g1.beta * V1_x / W1 + g2.beta * (V2_x * W2 - V2 * W2_x) / (W2 * W2);
    L_y += g1.beta * V1_y / W1 + g2.beta * (V2_y * W2 - V2 * W2_y) / (W2 * W2);
    L_r += g1.beta * (V1_r * W1 - V1 * W1_r) / (W1 * W1);
    L_th += g1.beta * (V1_th * W1 - V1 * W1_th) / (W1 * W1);
  }
  const double root2S = std::sqrt(2.0 * S);
  PaperInputs out;
  // (6)
  out.u01 = -(1.0 / g1.delta.x()) * L_r * c;
  out.u02 = -(1.0 / g1.delta.y()) * L_r * sn;
  out.u11 = -(1.0 / g2.delta.x()) * (L_x - L_th * sn / root2S);
  out.u12 = -(1.0 / g2.delta.y()) * (L_y + L_th * c / root2S);
  out.L_dot = -g1.delta.x() * out.u01 * out.u01 - g1.delta.y() * out.u02 * out.u02 -
              g2.delta.x() * out.u11 * out.u11 - g2.delta.y() * out.u12 * out.u12;
  return out;
}

TEST(ControllerTest, ReducesToPaperControlLaw) {
  Random rng(103);
  double worst = 0.0;
  int checked = 0;
  while (checked < 300) {
    Scenario s = testing::PaperScenario1();
    s.shadowers[0].focal_point = rng.InBox(10.0);
    s.shadowees[0].target = rng.InBox(30.0);
    const int q = rng.Int(0, 3);
    for (int l = 0; l < q; ++l)
      s.obstacles.push_back({"o", rng.InBox(30.0), rng.Uniform(0.5, 3.0)});
    for (Gains* g : {&s.shadowees[0].gains, &s.shadowers[0].gains}) {
      g->alpha = rng.Uniform(0.1, 3.0);
      g->beta = rng.Uniform(0.0, 3.0);
      g->gamma = rng.Uniform(0.01, 1.0);
      const double d1 = rng.Uniform(1.0, 20.0);
      const double d2 = rng.Uniform(1.0, 20.0);
      g->delta = {d1, d2};
    }
    RandomStateOptions so;
    so.half_width = 40.0;
    so.max_r_factor = 0.7;
    const StateVector x = RandomState(s, rng, so);
    const LyapunovFunction L(s);
    ControllerWorkspace ws(2);
    std::vector<Vec2> u;
    const double L_dot = AllInputs(L, x, &ws, &u);
    if (std::isnan(L_dot)) continue;  // target or f inside an obstacle: not a valid scenario
    const PaperInputs p = PaperControlLaw(x[0], x[1], x[2], x[3], s);
    // Same quantities through different algebra (quotient rule in x vs ∇_z and chain rule):
    // rounding only, 1e-11 of max(1, |u|) (the 1/W² terms amplify ulps of W by ≤ 1e2 here).
    const double scale =
        std::max({1.0, std::abs(p.u01), std::abs(p.u02), std::abs(p.u11), std::abs(p.u12)});
    const double tol = 1e-11 * scale;
    EXPECT_NEAR(u[1].x(), p.u01, tol);  // robot 1: the shadower, v0 = (u01, u02)
    EXPECT_NEAR(u[1].y(), p.u02, tol);
    EXPECT_NEAR(u[0].x(), p.u11, tol);  // robot 0: the shadowee, v1 = (u11, u12)
    EXPECT_NEAR(u[0].y(), p.u12, tol);
    EXPECT_NEAR(L_dot, p.L_dot, 1e-11 * std::max(1.0, std::abs(p.L_dot)));
    worst = std::max({worst, std::abs(u[1].x() - p.u01) / scale, std::abs(u[1].y() - p.u02) / scale,
                      std::abs(u[0].x() - p.u11) / scale, std::abs(u[0].y() - p.u12) / scale});
    ++checked;
  }
  std::printf("(6) in paper variables vs RobotInput, 300 points: max rel err %.3g\n", worst);
}

// The generalised input w of each robot (u = −w./δ) rebuilt from central differences of L(x):
// w_j = (∂L/∂r_j) e(θ_j) for a shadower; w_k = ∂L/∂p_k + Σ_{σ(j)=k} (∂L/∂θ_j) e⊥(θ_j)/|p_k − f_j|.
TEST(ControllerTest, InputMatchesFiniteDifferenceLaw) {
  double worst = 0.0;
  for (const Sample& sample : AllSamples(104)) {
    const Scenario& s = sample.scenario;
    const StateLayout layout(s);
    const LyapunovFunction L(s);
    ControllerWorkspace ws(L.num_robots());
    std::vector<Vec2> z;
    RobotPositions(s, sample.x, &z);
    std::vector<Vec2> grad;
    const double value = L.ValueAndGradient(z, &grad);
    StateVector dL(layout.size());
    for (std::size_t i = 0; i < layout.size(); ++i) {
      StateVector xp = sample.x;
      StateVector xm = sample.x;
      const double h = 1e-6 * std::max(1.0, std::abs(sample.x[i]));  // as in lyapunov_test
      xp[i] += h;
      xm[i] -= h;
      dL[i] = (LOfState(L, s, xp) - LOfState(L, s, xm)) / (xp[i] - xm[i]);
    }
    for (int i = 0; i < L.num_robots(); ++i) {
      const ControlInput in = RobotInput(L, i, sample.x, z, grad);
      Vec2 w;
      double lever = 1.0;  // the θ_j differences are divided by ρ_j
      if (layout.is_shadower(i)) {
        const int j = i - layout.num_shadowees();
        // G: w = −(∂L/∂s) d at infinity.
        w = layout.at_infinity(j) ? Vec2(-dL[layout.s(j)] * *s.shadowers[Idx(j)].focal_direction)
                                  : Vec2(dL[layout.r(j)] * UnitVector(sample.x[layout.theta(j)]));
      } else {
        // ∂L/∂p_k of L(x) is G's total derivative: the chasers at infinity move with p_k.
        w = Vec2(dL[layout.p(i)], dL[layout.p(i) + 1]);
        for (int j : L.Chasers(i)) {
          if (layout.at_infinity(j)) continue;
          const double theta = sample.x[layout.theta(j)];
          const double rho = (z[Idx(i)] - s.shadowers[Idx(j)].focal_point).norm();
          w += dL[layout.theta(j)] / rho * UnitNormal(theta);
          lever = std::max(lever, 1.0 / rho);
        }
      }
      // Tolerance as for the gradient (lyapunov_test): 1e-6·max(1, |w|) plus the rounding
      // floor 1e-9·|L| (ε_mach |L| / h, ×5), times 1/ρ for the θ terms.
      const double tol = 1e-6 * std::max(1.0, w.norm()) + 1e-9 * std::abs(value) * lever;
      EXPECT_LE((in.w - w).norm(), tol) << "robot " << i;
      EXPECT_LE((in.u - (-w.cwiseQuotient(GainsOf(s, i).delta))).norm(), tol);
      worst = std::max(worst, (in.w - w).norm() / std::max(1.0, w.norm()));
    }
  }
  std::printf("w from central differences of L(x), 550 points: max rel err %.3g\n", worst);
}

TEST(ControllerTest, ZeroInputAtEquilibrium) {
  const std::vector<Scenario> scenarios = testing::PaperAndRandomScenarios(105, 50);
  for (const Scenario& s : scenarios) {
    const LyapunovFunction L(s);
    ControllerWorkspace ws(L.num_robots());
    std::vector<Vec2> u;
    double value = 0.0;
    const double L_dot = AllInputs(L, testing::EquilibriumState(s), &ws, &u, &value);
    // q_j reproduces τ only to rounding (≲ 1e-14 m), so u = O(1e-14), L = O(1e-28).
    EXPECT_LE(value, 1e-24);
    EXPECT_LE(std::abs(L_dot), 1e-24);
    for (const Vec2& ui : u) EXPECT_LE(ui.norm(), 1e-12);
  }
}

TEST(ControllerTest, OutsideDomainGivesNaN) {
  const Scenario s = testing::PaperScenario2();
  const LyapunovFunction L(s);
  ControllerWorkspace ws(2);
  std::vector<Vec2> u;
  // The shadowee inside the obstacle at (10, 17), radius 2.
  const StateVector x{10.5, 17.0, 10.0, 0.3};
  EXPECT_TRUE(std::isnan(AllInputs(L, x, &ws, &u)));
  for (const Vec2& ui : u) EXPECT_EQ(ui, Vec2::Zero());
  ControlInput in;
  EXPECT_FALSE(ShareInput(L, 0, x, &ws, &in));
}

// What the distributed agents rely on: ShareInput(robot) equals the entry of AllInputs.
TEST(ControllerTest, ShareInputEqualsAllInputs) {
  std::vector<Sample> samples = MultiRobotSamples(106, 60, 4);
  for (Sample& s : MultiRobotSamples(107, 20, 5, /*speed_limits=*/true)) samples.push_back(s);
  for (Sample& s : testing::MixedSamples(1071, 30, 5)) samples.push_back(s);
  for (Sample& s : testing::InfinitySamples(1072, 20, 4)) samples.push_back(s);
  for (Sample& s : testing::InfinitySamples(1073, 20, 4, /*speed_limits=*/true)) {
    samples.push_back(s);
  }
  for (const Sample& s : PaperSamples(108, 50)) samples.push_back(s);
  for (const Sample& sample : samples) {
    const LyapunovFunction L(sample.scenario);
    const StateLayout& layout = L.layout();
    ControllerWorkspace all_ws(L.num_robots());
    std::vector<Vec2> u;
    ASSERT_FALSE(std::isnan(AllInputs(L, sample.x, &all_ws, &u)));
    ControllerWorkspace ws(L.num_robots());  // reused across robots, as an agent would not
    for (int i = 0; i < L.num_robots(); ++i) {
      ControlInput in;
      // A shadower's scale needs its shadowee's scaled input (lock-step: it evaluates it itself).
      const Vec2 u_chased =
          layout.is_shadower(i)
              ? u[Idx(sample.scenario.shadowers[Idx(i - layout.num_shadowees())].chases)]
              : Vec2::Zero();
      ASSERT_TRUE(ShareInput(L, i, sample.x, &ws, &in, u_chased));
      EXPECT_EQ(in.scale, all_ws.input[Idx(i)].scale);
      // ≤ 1e-12 relative (the two sum the same terms; in practice they agree bit for bit).
      EXPECT_LE((in.u - u[Idx(i)]).norm(), 1e-12 * u[Idx(i)].norm()) << "robot " << i;
    }
  }
}

// Whether robot i has one state entry (a shadower at infinity, s_j) rather than two.
bool OneEntry(const StateLayout& layout, int i) {
  return layout.is_shadower(i) && layout.at_infinity(i - layout.num_shadowees());
}

// Sets the state of robot i (x_k, y_k or r_j, θ_j; s_j alone at infinity) to (v0, v1).
void SetRobotState(const StateLayout& layout, int i, double v0, double v1, StateVector* x) {
  const std::size_t at = layout.is_shadower(i) ? layout.r(i - layout.num_shadowees()) : layout.p(i);
  (*x)[at] = v0;
  if (!OneEntry(layout, i)) (*x)[at + 1] = v1;
}

// Whether one of robots a, b is a shadower at infinity chasing the other.
bool AtInfinityWithItsShadowee(const Scenario& s, const StateLayout& layout, int a, int b) {
  const auto chases_at_infinity = [&](int j_robot, int k) {
    if (!OneEntry(layout, j_robot)) return false;
    return s.shadowers[Idx(j_robot - layout.num_shadowees())].chases == k;
  };
  return chases_at_infinity(a, b) || chases_at_infinity(b, a);
}

bool BitIdentical(const ControlInput& a, const ControlInput& b) {
  return a.u.x() == b.u.x() && a.u.y() == b.u.y() && a.w.x() == b.w.x() && a.w.y() == b.w.y();
}

// RequiredRobots(i) is exact: (a) robot i's share reads nothing else — with the state of every
// other robot set to NaN, and the workspace filled with NaN, its input is bit-identical; (b) it
// is not too large — perturbing any required robot (by 1e-3 of its state) changes the input.
TEST(ControllerTest, RequiredRobotsAreExact) {
  std::vector<Sample> samples = MultiRobotSamples(109, 60, 3);
  for (Sample& s : testing::MixedSamples(1091, 20, 3)) samples.push_back(s);
  for (Sample& s : testing::InfinitySamples(1092, 20, 3)) samples.push_back(s);
  Random rng(110);
  for (int n = 0; n < 20; ++n) {  // also larger scenarios with η = 0, where the sets are small
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(2, 4);
    o.num_shadowers = rng.Int(2, 8);
    o.num_obstacles = rng.Int(0, 2);
    o.eta = n % 2 == 0 ? 0.0 : 0.5;
    const Scenario s = RandomScenario(rng, o);
    samples.push_back({s, RandomState(s, rng)});
  }
  int proper_subsets = 0;
  for (const Sample& sample : samples) {
    const Scenario& s = sample.scenario;
    const StateLayout layout(s);
    const LyapunovFunction L(s);
    for (int i = 0; i < L.num_robots(); ++i) {
      const std::vector<int>& required = L.RequiredRobots(i);
      ASSERT_TRUE(std::is_sorted(required.begin(), required.end()));
      ASSERT_TRUE(std::binary_search(required.begin(), required.end(), i));
      ControllerWorkspace ws(L.num_robots());
      ControlInput reference;
      ASSERT_TRUE(ShareInput(L, i, sample.x, &ws, &reference));

      StateVector masked = sample.x;
      for (int b = 0; b < L.num_robots(); ++b) {
        if (!std::binary_search(required.begin(), required.end(), b)) {
          SetRobotState(layout, b, kNaN, kNaN, &masked);
          if (layout.is_unicycle(b)) masked[layout.heading(b)] = kNaN;
        }
      }
      ControllerWorkspace nan_ws(L.num_robots());
      for (Vec2& z : nan_ws.z) z.setConstant(kNaN);
      for (Vec2& g : nan_ws.grad) g.setConstant(kNaN);
      ControlInput masked_input;
      ASSERT_TRUE(ShareInput(L, i, masked, &nan_ws, &masked_input));
      EXPECT_TRUE(BitIdentical(masked_input, reference)) << "robot " << i;
      if (static_cast<int>(required.size()) < L.num_robots()) ++proper_subsets;

      for (int b : required) {
        if (b == i) continue;
        // A shadower at infinity and its shadowee read each other's state to form
        // q_j = p − s_j d_j, yet may not depend on it: U_j = ½ s_j² does not involve p, so
        // without obstacle and pair terms of q_j the dependence cancels exactly (G).
        if (AtInfinityWithItsShadowee(s, layout, i, b)) continue;
        StateVector moved = sample.x;
        const std::size_t at =
            layout.is_shadower(b) ? layout.r(b - layout.num_shadowees()) : layout.p(b);
        moved[at] *= 1.0 + 1e-3;
        if (!OneEntry(layout, b)) moved[at + 1] += 1e-3;
        ControlInput changed;
        if (!ShareInput(L, i, moved, &ws, &changed)) continue;  // left D: nothing to compare
        EXPECT_FALSE(BitIdentical(changed, reference))
            << "robot " << i << " lists " << b << " as required but does not depend on it";
      }
    }
  }
  EXPECT_GT(proper_subsets, 50);  // the exactness claim was exercised on sets smaller than all
}

TEST(ControllerTest, ApplySpeedLimitScalesUniformly) {
  EXPECT_EQ(ApplySpeedLimit({3.0, 4.0}, std::nullopt), Vec2(3.0, 4.0));
  EXPECT_EQ(ApplySpeedLimit({3.0, 4.0}, 5.0), Vec2(3.0, 4.0));
  EXPECT_EQ(ApplySpeedLimit({3.0, 4.0}, 6.0), Vec2(3.0, 4.0));
  const Vec2 limited = ApplySpeedLimit({3.0, 4.0}, 2.5);
  EXPECT_NEAR(limited.x(), 1.5, 1e-15);
  EXPECT_NEAR(limited.y(), 2.0, 1e-15);
  EXPECT_EQ(ApplySpeedLimit({0.0, 0.0}, 1.0), Vec2(0.0, 0.0));
}

// With speed limits (docs/MATH.md E, F): u = s v with v = −w./δ unchanged and s ∈ (0, 1]; every
// robot's true velocity (a shadower's tangential part included, a unicycle's limits at its
// heading) within its limits; the tangential velocity a shadowee forces on each chaser within
// kTangentialShare of the chaser's limits; each scale maximal (1, or a limit is reached);
// L̇ = −Σ s δ |v|² ≤ 0, between L̇_free and 0, and still the directional derivative of L along the
// limited closed loop.
double TrueVelocityGauge(const Scenario& s, const StateVector& x, int robot, const Vec2& z_dot) {
  const StateLayout layout(s);
  const double psi = layout.is_unicycle(robot) ? x[layout.heading(robot)] : 0.0;
  return LimitsOf(s, robot, psi).Gauge(z_dot);
}

// The part of shadower j's true velocity its shadowee sets (docs/MATH.md E): r θ̇ e⊥(θ), or at
// infinity the shadowee's whole velocity ṗ_σ(j) (G: q̇ = ṗ_σ − ṡ d).
Vec2 ForcedVelocity(const Scenario& s, const StateLayout& layout, const StateVector& x,
                    const StateVector& dxdt, const std::vector<Vec2>& z_dot, int j) {
  if (layout.at_infinity(j)) return z_dot[Idx(s.shadowers[Idx(j)].chases)];
  const double theta = x[layout.theta(j)];
  return x[layout.r(j)] * dxdt[layout.theta(j)] * UnitNormal(theta);
}

TEST(ControllerTest, SpeedLimitsBoundTheTrueVelocityAndKeepLyapunovDecrease) {
  std::vector<Sample> samples = MultiRobotSamples(111, 60, 5, /*speed_limits=*/true);
  for (Sample& s : testing::MixedSamples(1111, 80, 5)) samples.push_back(s);
  for (Sample& s : testing::InfinitySamples(1112, 60, 5, /*speed_limits=*/true)) {
    samples.push_back(s);
  }
  int limited = 0;
  int limited_by_chaser = 0;
  for (const Sample& sample : samples) {
    const Scenario& s = sample.scenario;
    const Scenario free = testing::WithoutLimits(s);
    const LyapunovFunction L(s);
    const LyapunovFunction L_free(free);
    const StateLayout& layout = L.layout();
    ControllerWorkspace ws(L.num_robots());
    ControllerWorkspace ws_free(L.num_robots());
    std::vector<Vec2> u;
    std::vector<Vec2> u_free;
    const double L_dot = AllInputs(L, sample.x, &ws, &u);
    const double L_dot_free = AllInputs(L_free, sample.x, &ws_free, &u_free);
    EXPECT_LE(L_dot, 0.0);
    EXPECT_GE(L_dot, L_dot_free * (1.0 + 1e-14));  // each term w·u = s (w·u_free), s ≤ 1
    double expected = 0.0;                         // −Σ s δ |v|²
    for (int i = 0; i < L.num_robots(); ++i) {
      const ControlInput& in = ws.input[Idx(i)];
      EXPECT_EQ(in.w, ws_free.input[Idx(i)].w);  // the limits do not change w
      const Vec2 v = -in.w.cwiseQuotient(GainsOf(s, i).delta);
      EXPECT_GT(in.scale, 0.0);
      EXPECT_LE(in.scale, 1.0);
      EXPECT_LE((in.u - in.scale * v).norm(), 1e-15 * v.norm());
      const Vec2& d = GainsOf(s, i).delta;
      expected -= in.scale * (d.x() * v.x() * v.x() + d.y() * v.y() * v.y());
    }
    EXPECT_NEAR(L_dot, expected, 1e-13 * std::abs(expected));

    StateVector dxdt;
    StateDerivative(s, sample.x, u, &dxdt);
    std::vector<Vec2> z_dot;
    RobotVelocities(s, sample.x, dxdt, &z_dot);
    std::vector<Vec2> z;
    RobotPositions(s, sample.x, &z);
    for (int i = 0; i < L.num_robots(); ++i) {
      const double g = TrueVelocityGauge(s, sample.x, i, z_dot[Idx(i)]);
      EXPECT_LE(g, 1.0 + 1e-12) << "robot " << i;
      const double scale = ws.input[Idx(i)].scale;
      if (scale < 1.0) ++limited;
      if (layout.is_shadower(i)) {
        const int j = i - layout.num_shadowees();
        // t = r θ̇ e⊥(θ), at infinity ṗ_σ: set by the shadowee, within the share of the
        // shadower's limits.
        const Vec2 t = ForcedVelocity(s, layout, sample.x, dxdt, z_dot, j);
        EXPECT_LE(TrueVelocityGauge(s, sample.x, i, t), kTangentialShare * (1.0 + 1e-12));
        if (scale < 1.0) {
          EXPECT_GE(g, 1.0 - 1e-12) << "shadower " << j << " not maximal";
        }
        continue;
      }
      if (scale == 1.0) continue;
      // The shadowee's scale is set by its own limits or by one chaser's share.
      double tightest = g;
      for (int j : L.Chasers(i)) {
        const Vec2 t = ForcedVelocity(s, layout, sample.x, dxdt, z_dot, j);
        const double share =
            TrueVelocityGauge(s, sample.x, layout.shadower_robot(j), t) / kTangentialShare;
        if (share > g) ++limited_by_chaser;
        tightest = std::max(tightest, share);
      }
      EXPECT_GE(tightest, 1.0 - 1e-12) << "shadowee " << i << " not maximal";
    }
  }
  EXPECT_GT(limited_by_chaser, 50);  // chasers slowed their shadowee often enough
  EXPECT_GT(limited, 100);           // the limit was active often enough to mean something
  double in_tol = 0.0;
  const double worst = WorstDirectionalError(samples, &in_tol);
  std::printf(
      "speed limits: %d limited inputs (%d by a chaser); L_dot vs directional derivative max err "
      "%.3g (%.3g of tol)\n",
      limited, limited_by_chaser, worst, in_tol);
}

}  // namespace
}  // namespace mocam::core
