// Properties of the Lyapunov function L of (5), generalised (common/core/lyapunov.h):
// the analytic gradient against central differences, the chain rule to the state x, L ≥ 0 on D,
// L = 0 at the equilibrium, the reduction to the paper's (5) term by term, the pair rule and the
// exactness of each robot's share.

#include "common/core/lyapunov.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/core/index.h"
#include "common/core/state.h"
#include "tests/support/paper_scenarios.h"
#include "tests/support/random_scenarios.h"

namespace mocam::core {

namespace {

using testing::Random;
using testing::RandomScenario;
using testing::RandomScenarioOptions;
using testing::RandomState;
using testing::RandomStateOptions;

// Finite-difference steps. Central differences err by O(h² |∂³L|) (truncation) plus
// O(ε_mach |L| / h) (rounding); h = 1e-6·max(1, |z|) makes both about 1e-10 of the scale of L and
// its derivatives at the points drawn (every point is ≥ 0.5 m inside D, so the poles of 1/W, 1/S
// and 1/D are ≥ 0.5 m away and ∂³L is moderate), far below the tolerance below.
double Step(double value) { return 1e-6 * std::max(1.0, std::abs(value)); }

// Tolerance of a finite-difference derivative against the analytic one: 1e-6 of
// max(1, |∇_{z_A} L|), plus the rounding floor 1e-9·|L| / max(1, |z|) (ε_mach |L| / h with a
// safety factor of 5: what rounding alone allows when a large L has a small gradient).
double FdTolerance(double grad_scale, double L, double coordinate) {
  return 1e-6 * std::max(1.0, grad_scale) +
         1e-9 * std::abs(L) / std::max(1.0, std::abs(coordinate));
}

using Sample = testing::StateSample;
using testing::MultiRobotSamples;
using testing::PaperSamples;

double LOfState(const LyapunovFunction& L, const Scenario& s, const StateVector& x) {
  std::vector<Vec2> z;
  RobotPositions(s, x, &z);
  return L.Value(z);
}

// Largest error of ∇_z L against central differences over `samples`, in units of the tolerance
// (so ≤ 1 passes), and the largest error relative to max(1, |∇_{z_A} L|), for the report.
struct GradientErrors {
  double worst_in_tolerances = 0.0;
  double worst_relative = 0.0;
};

GradientErrors CheckPositionGradient(const std::vector<Sample>& samples) {
  GradientErrors errors;
  for (const Sample& sample : samples) {
    const LyapunovFunction L(sample.scenario);
    std::vector<Vec2> z;
    RobotPositions(sample.scenario, sample.x, &z);
    std::vector<Vec2> grad;
    const double value = L.ValueAndGradient(z, &grad);
    EXPECT_TRUE(std::isfinite(value));
    EXPECT_DOUBLE_EQ(value, L.Value(z));
    for (int A = 0; A < L.num_robots(); ++A) {
      for (int c = 0; c < 2; ++c) {
        std::vector<Vec2> zp = z;
        std::vector<Vec2> zm = z;
        const double h = Step(z[Idx(A)][c]);
        zp[Idx(A)][c] += h;
        zm[Idx(A)][c] -= h;
        const double fd = (L.Value(zp) - L.Value(zm)) / (zp[Idx(A)][c] - zm[Idx(A)][c]);
        const double err = std::abs(fd - grad[Idx(A)][c]);
        const double scale = grad[Idx(A)].norm();
        const double tol = FdTolerance(scale, value, z[Idx(A)][c]);
        EXPECT_LE(err, tol) << "robot " << A << " component " << c << " analytic "
                            << grad[Idx(A)][c] << " central difference " << fd;
        errors.worst_in_tolerances = std::max(errors.worst_in_tolerances, err / tol);
        errors.worst_relative = std::max(errors.worst_relative, err / std::max(1.0, scale));
      }
    }
  }
  return errors;
}

TEST(LyapunovGradientTest, PaperCaseMatchesCentralDifferences) {
  const GradientErrors e = CheckPositionGradient(PaperSamples(20240601, 200));
  std::printf("paper case, 200 points: max |fd - grad| / max(1, |grad|) = %.3g (%.3g of tol)\n",
              e.worst_relative, e.worst_in_tolerances);
}

TEST(LyapunovGradientTest, MultiRobotMatchesCentralDifferences) {
  const GradientErrors e = CheckPositionGradient(MultiRobotSamples(20240602, 40, 5));
  std::printf("multi-robot, 200 points: max |fd - grad| / max(1, |grad|) = %.3g (%.3g of tol)\n",
              e.worst_relative, e.worst_in_tolerances);
}

// ∂L/∂x of the state by the chain rule from ∇_z L (∂q_j/∂r_j = e(θ_j), ∂q_j/∂θ_j = r_j e⊥(θ_j);
// at infinity ∂q_j/∂s_j = −d_j and ∂q_j/∂p_σ(j) = I, docs/MATH.md G) against central
// differences of L(x) in every state coordinate.
GradientErrors CheckStateGradient(const std::vector<Sample>& samples) {
  GradientErrors errors;
  for (const Sample& sample : samples) {
    const Scenario& s = sample.scenario;
    const StateLayout layout(s);
    const LyapunovFunction L(s);
    std::vector<Vec2> z;
    RobotPositions(s, sample.x, &z);
    std::vector<Vec2> grad;
    const double value = L.ValueAndGradient(z, &grad);
    EXPECT_TRUE(std::isfinite(value));
    StateVector chain(layout.size());
    for (int k = 0; k < s.num_shadowees(); ++k) {
      chain[layout.p(k)] = grad[Idx(k)].x();
      chain[layout.p(k) + 1] = grad[Idx(k)].y();
    }
    for (int j = 0; j < s.num_shadowers(); ++j) {
      const Vec2& g = grad[Idx(layout.shadower_robot(j))];
      if (layout.at_infinity(j)) {
        const int k = s.shadowers[Idx(j)].chases;
        chain[layout.s(j)] = -g.dot(*s.shadowers[Idx(j)].focal_direction);  // L_s
        chain[layout.p(k)] += g.x();  // the total derivative in p_k
        chain[layout.p(k) + 1] += g.y();
        continue;
      }
      const double theta = sample.x[layout.theta(j)];
      chain[layout.r(j)] = g.dot(UnitVector(theta));                              // L_r
      chain[layout.theta(j)] = sample.x[layout.r(j)] * g.dot(UnitNormal(theta));  // L_θ
    }
    // A θ step moves q by r h: the rounding floor of a θ coordinate scales with r.
    std::vector<double> lever(layout.size(), 1.0);
    for (int j = 0; j < s.num_shadowers(); ++j) {
      if (!layout.at_infinity(j)) lever[layout.theta(j)] = std::max(1.0, sample.x[layout.r(j)]);
    }
    for (std::size_t i = 0; i < layout.size(); ++i) {
      StateVector xp = sample.x;
      StateVector xm = sample.x;
      const double h = Step(sample.x[i]);
      xp[i] += h;
      xm[i] -= h;
      const double fd = (LOfState(L, s, xp) - LOfState(L, s, xm)) / (xp[i] - xm[i]);
      const double err = std::abs(fd - chain[i]);
      const double tol = FdTolerance(std::abs(chain[i]), value * lever[i], sample.x[i]);
      EXPECT_LE(err, tol) << "state index " << i << " chain rule " << chain[i]
                          << " central difference " << fd;
      errors.worst_in_tolerances = std::max(errors.worst_in_tolerances, err / tol);
      errors.worst_relative =
          std::max(errors.worst_relative, err / std::max(1.0, std::abs(chain[i])));
    }
  }
  return errors;
}

TEST(LyapunovGradientTest, ChainRuleToStateMatchesCentralDifferences) {
  const GradientErrors paper = CheckStateGradient(PaperSamples(20240603, 200));
  const GradientErrors multi = CheckStateGradient(MultiRobotSamples(20240604, 40, 5));
  const GradientErrors infinity = CheckStateGradient(testing::InfinitySamples(20240605, 40, 5));
  std::printf(
      "dL/dx (x, y, r, theta, s), paper 200 points: max rel err %.3g (%.3g of tol); "
      "multi-robot 200 points: %.3g (%.3g of tol); at infinity 200 points: %.3g (%.3g of tol)\n",
      paper.worst_relative, paper.worst_in_tolerances, multi.worst_relative,
      multi.worst_in_tolerances, infinity.worst_relative, infinity.worst_in_tolerances);
}

TEST(LyapunovTest, NonNegativeInDomain) {
  for (const auto& samples : {PaperSamples(11, 500), MultiRobotSamples(12, 50, 10),
                              testing::InfinitySamples(14, 30, 10)}) {
    for (const Sample& sample : samples) {
      const LyapunovFunction L(sample.scenario);
      const double value = LOfState(L, sample.scenario, sample.x);
      EXPECT_TRUE(std::isfinite(value));
      EXPECT_GT(value, 0.0);  // > 0 off the equilibrium (paper Section VI, property 3)
    }
  }
}

TEST(LyapunovTest, ZeroAtEquilibrium) {
  const std::vector<Scenario> scenarios = testing::PaperAndRandomScenarios(13, 50);
  for (const Scenario& s : scenarios) {
    const LyapunovFunction L(s);
    const StateVector xe = testing::EquilibriumState(s);
    std::vector<Vec2> z;
    RobotPositions(s, xe, &z);
    std::vector<Vec2> grad;
    const double value = L.ValueAndGradient(z, &grad);
    // q_j = f_j + r* e(θ*) reproduces τ only to rounding, |q_j − τ| ≲ 1e-14 m, so every term is
    // O(1e-28) and ∇L = O(1e-14).
    EXPECT_LE(value, 1e-24);
    EXPECT_GE(value, 0.0);
    for (const Vec2& g : grad) EXPECT_LE(g.norm(), 1e-12);
  }
}

TEST(LyapunovTest, ZeroAtEquilibriumAtInfinity) {
  for (const Sample& sample : testing::InfinitySamples(15, 30, 1)) {
    const Scenario& s = sample.scenario;
    const LyapunovFunction L(s);
    std::vector<Vec2> z;
    RobotPositions(s, testing::EquilibriumState(s), &z);
    std::vector<Vec2> grad;
    // s_j = 0 puts q_j on τ exactly, the focal-point shadowers to rounding as above.
    EXPECT_LE(L.ValueAndGradient(z, &grad), 1e-24);
    for (const Vec2& g : grad) EXPECT_LE(g.norm(), 1e-12);
  }
}

// docs/MATH.md G by hand: a shadowee at p = (3, 4) with target τ = 0, its shadower at infinity
// with d = (1, 0) and s = 2 (q = (1, 4)), one obstacle at (0, 10) of radius 1, β = 1:
// L = ½|p|² + ½|p|² / W_p + α_j ½ s² + ½ s² / W_q, W = ½(|z − o|² − 1), no γ term.
TEST(LyapunovTest, ShadowerAtInfinityByHand) {
  Scenario s;
  Shadowee e;
  e.id = "prey";
  e.initial_position = {3.0, 4.0};
  e.target = {0.0, 0.0};
  s.shadowees.push_back(e);
  Shadower h;
  h.id = "bat";
  h.chases = 0;
  h.focal_direction = Vec2(1.0, 0.0);
  h.initial_distance = 2.0;
  h.gains.alpha = 1.5;
  h.gains.gamma = 7.0;  // unread at infinity
  s.shadowers.push_back(h);
  s.obstacles.push_back({"rock", {0.0, 10.0}, 1.0});
  const StateVector x = InitialState(s);
  ASSERT_EQ(x.size(), 3u);  // (x, y, s)
  EXPECT_EQ(x[2], 2.0);
  std::vector<Vec2> z;
  RobotPositions(s, x, &z);
  EXPECT_EQ(z[1], Vec2(1.0, 4.0));
  const LyapunovFunction L(s);
  std::vector<Vec2> grad;
  LyapunovFunction::Terms terms;
  const double value = L.ValueAndGradient(z, &grad, &terms);
  const double W_p = 0.5 * (9.0 + 36.0 - 1.0);
  const double W_q = 0.5 * (1.0 + 36.0 - 1.0);
  EXPECT_DOUBLE_EQ(terms.attraction[1], 1.5 * 0.5 * 4.0);
  EXPECT_DOUBLE_EQ(terms.obstacle[1], 0.5 * 4.0 / W_q);
  EXPECT_EQ(terms.singularity[0], 0.0);
  EXPECT_DOUBLE_EQ(value, 12.5 + 12.5 / W_p + 3.0 + 2.0 / W_q);
}

TEST(LyapunovTest, OutsideDomainIsInfinite) {
  const Scenario s = testing::PaperScenario2();
  const LyapunovFunction L(s);
  std::vector<Vec2> grad;
  // Shadowee on the obstacle edge (W2 = 0), inside it, shadower inside it, shadowee on f (S = 0).
  const std::vector<std::vector<Vec2>> outside{{{12.0, 17.0}, {5.0, 5.0}},
                                               {{10.5, 17.0}, {5.0, 5.0}},
                                               {{5.0, 5.0}, {10.0, 16.0}},
                                               {{0.0, 0.0}, {5.0, 5.0}}};
  for (const std::vector<Vec2>& z : outside) {
    EXPECT_EQ(L.Value(z), LyapunovFunction::kOutsideDomain);
    EXPECT_EQ(L.ValueAndGradient(z, &grad), LyapunovFunction::kOutsideDomain);
  }
  // A robot's safety radius widens the obstacle: the shadowee, d = 0.3 m, 2.2 m from the centre
  // of the 2 m obstacle is outside D; at 2.4 m it is inside.
  Scenario wide = s;
  wide.shadowees[0].safety_radius = 0.3;
  const LyapunovFunction L_wide(wide);
  EXPECT_EQ(L_wide.Value({{12.2, 17.0}, {5.0, 5.0}}), LyapunovFunction::kOutsideDomain);
  EXPECT_TRUE(std::isfinite(L_wide.Value({{12.4, 17.0}, {5.0, 5.0}})));
  // Two robots of an avoiding pair overlapping their safety disks.
  Scenario two = testing::PaperScenario1();
  Shadowee second = two.shadowees[0];
  second.initial_position = {-25.0, 0.0};
  second.target = {-20.0, 25.0};
  second.safety_radius = 0.3;
  two.shadowees.push_back(second);
  two.eta = 1.0;
  const LyapunovFunction L2(two);
  // d = 0 and d = 0.3 m: D_AB > 0 exactly when the two are more than 0.3 m apart.
  EXPECT_EQ(L2.Value({{0.0, 5.0}, {0.29, 5.0}, {20.0, 0.0}}), LyapunovFunction::kOutsideDomain);
  EXPECT_TRUE(std::isfinite(L2.Value({{0.0, 5.0}, {0.31, 5.0}, {20.0, 0.0}})));
}

// (2a), (2b), (3), (4a), (4b) and (5), written in the paper's variables, independently of the
// core: x, y shadowee; r, θ shadower; (a, b) focal point; (p1, p2) target; o_l = (o1l, o2l) and
// ro_l the obstacles.
struct PaperTerms {
  double V1, V2, S;
  std::vector<double> W1, W2;
  double L;
};

PaperTerms PaperFunction(double x, double y, double r, double theta, double a, double b, double p1,
                         double p2, const std::vector<Obstacle>& obstacles, double alpha1,
                         double alpha2, double beta1, double beta2, double gamma) {
  PaperTerms t;
  const double x0 = a + r * std::cos(theta);
  const double y0 = b + r * std::sin(theta);
  t.V1 = 0.5 * ((x0 - x) * (x0 - x) + (y0 - y) * (y0 - y));  // (2a)
  t.V2 = 0.5 * ((x - p1) * (x - p1) + (y - p2) * (y - p2));  // (2b)
  t.S = 0.5 * ((x - a) * (x - a) + (y - b) * (y - b));       // (3)
  t.L = alpha1 * t.V1 + alpha2 * t.V2 + gamma * t.V2 / t.S;  // (5)
  for (const Obstacle& o : obstacles) {
    const double o1 = o.center.x();
    const double o2 = o.center.y();
    const double ro = o.radius;
    t.W1.push_back(0.5 * ((x0 - o1) * (x0 - o1) + (y0 - o2) * (y0 - o2) - ro * ro));  // (4a)
    t.W2.push_back(0.5 * ((x - o1) * (x - o1) + (y - o2) * (y - o2) - ro * ro));      // (4b)
    t.L += beta1 * t.V1 / t.W1.back() + beta2 * t.V2 / t.W2.back();
  }
  return t;
}

TEST(LyapunovTest, ReducesToPaperFunctionTermByTerm) {
  Random rng(14);
  int checked = 0;
  while (checked < 300) {
    // A paper-shaped scenario with random focal point, target, 0–3 obstacles and gains.
    Scenario s = testing::PaperScenario1();
    s.shadowers[0].focal_point = rng.InBox(10.0);
    s.shadowees[0].target = rng.InBox(30.0);
    s.eta = rng.Uniform(0.0, 2.0);  // no avoiding pair exists with one of each: η is irrelevant
    const int q = rng.Int(0, 3);
    for (int l = 0; l < q; ++l)
      s.obstacles.push_back({"o", rng.InBox(30.0), rng.Uniform(0.5, 3.0)});
    for (Gains* g : {&s.shadowees[0].gains, &s.shadowers[0].gains}) {
      g->alpha = rng.Uniform(0.1, 3.0);
      g->beta = rng.Uniform(0.0, 3.0);
      g->gamma = rng.Uniform(0.01, 1.0);
    }
    RandomStateOptions so;
    so.half_width = 40.0;
    so.max_r_factor = 0.7;
    so.margin = 0.2;
    const StateVector xs = RandomState(s, rng, so);
    const LyapunovFunction L(s);
    ASSERT_TRUE(L.pairs().empty());
    std::vector<Vec2> z;
    RobotPositions(s, xs, &z);
    std::vector<Vec2> grad;
    LyapunovFunction::Terms terms;
    const double value = L.ValueAndGradient(z, &grad, &terms);
    if (!std::isfinite(value)) continue;  // the target or f inside an obstacle: not a valid case

    const Gains& g1 = s.shadowers[0].gains;  // α1, β1l: the shadower's (i = 1: V1, W1l)
    const Gains& g2 = s.shadowees[0].gains;  // α2, β2l: the shadowee's (i = 2: V2, W2l)
    const Vec2 f = s.shadowers[0].focal_point;
    const Vec2 tau = s.shadowees[0].target;
    const PaperTerms t =
        PaperFunction(xs[0], xs[1], xs[2], xs[3], f.x(), f.y(), tau.x(), tau.y(), s.obstacles,
                      g1.alpha, g2.alpha, g1.beta, g2.beta, s.shadowers[0].gains.gamma);
    // Tolerance 1e-12 of max(1, |term|): the same sums in a different order, a few ulps, plus
    // cancellation in a + r cos θ − x, ≤ ε_mach |z| ≈ 1e-14 m before squaring.
    const auto near = [](double expected) { return 1e-12 * std::max(1.0, std::abs(expected)); };
    EXPECT_NEAR(terms.attraction[0], g2.alpha * t.V2, near(g2.alpha * t.V2));  // α2 V2
    EXPECT_NEAR(terms.attraction[1], g1.alpha * t.V1, near(g1.alpha * t.V1));  // α1 V1
    EXPECT_NEAR(terms.singularity[0], g1.gamma * t.V2 / t.S, near(g1.gamma * t.V2 / t.S));
    for (int l = 0; l < q; ++l) {
      const double b2 = g2.beta * t.V2 / t.W2[Idx(l)];  // β2l V2 / W2l, robot 0 = the shadowee
      const double b1 = g1.beta * t.V1 / t.W1[Idx(l)];  // β1l V1 / W1l, robot 1 = the shadower
      EXPECT_NEAR(terms.obstacle[Idx(0 * q + l)], b2, near(b2));
      EXPECT_NEAR(terms.obstacle[Idx(1 * q + l)], b1, near(b1));
    }
    EXPECT_NEAR(value, t.L, near(t.L));
    ++checked;
  }
}

// The generalised L of docs/MATH.md B written out term by term, independently of the core, at
// random multi-robot states: G_k = ½|p_k − τ_k|², G_j = ½|q_j − p_σ(j)|², W_Al = ½(|z_A − o_l|² −
// (ro_l + d_A)²), S_j = ½|p_σ(j) − f_j|², D_AB = ½(|z_A − z_B|² − (d_A + d_B)²), and the pairs from
// the rule (testing::AvoidingPair).
TEST(LyapunovTest, GeneralisedTermsByHand) {
  for (const Sample& sample : MultiRobotSamples(18, 40, 5)) {
    const Scenario& s = sample.scenario;
    const int M = s.num_shadowees();
    const int n = s.num_robots();
    const std::size_t q = s.obstacles.size();
    const LyapunovFunction L(s);
    std::vector<Vec2> z;
    RobotPositions(s, sample.x, &z);
    std::vector<Vec2> grad;
    LyapunovFunction::Terms terms;
    const double value = L.ValueAndGradient(z, &grad, &terms);
    ASSERT_TRUE(std::isfinite(value));
    const auto near = [](double expected) { return 1e-12 * std::max(1.0, std::abs(expected)); };
    std::vector<double> G(Idx(n));
    double sum = 0.0;
    for (int A = 0; A < n; ++A) {
      const Gains& g = A < M ? s.shadowees[Idx(A)].gains : s.shadowers[Idx(A - M)].gains;
      const Vec2 t = A < M ? s.shadowees[Idx(A)].target : z[Idx(s.shadowers[Idx(A - M)].chases)];
      G[Idx(A)] = 0.5 * (z[Idx(A)] - t).squaredNorm();
      EXPECT_NEAR(terms.attraction[Idx(A)], g.alpha * G[Idx(A)], near(g.alpha * G[Idx(A)]));
      sum += g.alpha * G[Idx(A)];
      const double d = testing::SafetyRadius(s, A);
      for (std::size_t l = 0; l < q; ++l) {
        const Obstacle& o = s.obstacles[l];
        const double W =
            0.5 * ((z[Idx(A)] - o.center).squaredNorm() - (o.radius + d) * (o.radius + d));
        const double term = g.beta * G[Idx(A)] / W;
        EXPECT_NEAR(terms.obstacle[Idx(A) * q + l], term, near(term));
        sum += term;
      }
    }
    for (int j = 0; j < s.num_shadowers(); ++j) {
      const Shadower& r = s.shadowers[Idx(j)];
      const Vec2& p = z[Idx(r.chases)];
      const double V = 0.5 * (p - s.shadowees[Idx(r.chases)].target).squaredNorm();
      const double S = 0.5 * (p - r.focal_point).squaredNorm();
      EXPECT_NEAR(terms.singularity[Idx(j)], r.gains.gamma * V / S, near(r.gains.gamma * V / S));
      sum += r.gains.gamma * V / S;
    }
    std::vector<std::pair<int, int>> expected_pairs;
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        if (testing::AvoidingPair(s, a, b)) expected_pairs.emplace_back(a, b);
      }
    }
    ASSERT_EQ(L.pairs().size(), expected_pairs.size());
    for (std::size_t m = 0; m < expected_pairs.size(); ++m) {
      const auto [a, b] = expected_pairs[m];
      ASSERT_EQ(L.pairs()[m].a, a);
      ASSERT_EQ(L.pairs()[m].b, b);
      const double reach = testing::SafetyRadius(s, a) + testing::SafetyRadius(s, b);
      const double D = 0.5 * ((z[Idx(a)] - z[Idx(b)]).squaredNorm() - reach * reach);
      const double term = s.eta * (G[Idx(a)] + G[Idx(b)]) / D;
      EXPECT_NEAR(terms.pair[m], term, near(term));
      sum += term;
    }
    EXPECT_NEAR(value, sum, near(sum));
  }
}

TEST(LyapunovTest, PairsFollowTheRule) {
  // Two shadowees (robots 0, 1) and three shadowers assigned j mod M: robots 2 and 4 chase 0,
  // robot 3 chases 1. Excluded: (0, 2), (0, 4), (1, 3) (a shadower with its own shadowee) and
  // (2, 4) (two shadowers of one shadowee).
  Random rng(15);
  RandomScenarioOptions o;
  o.num_shadowees = 2;
  o.num_shadowers = 3;
  o.eta = 0.5;
  const Scenario s = RandomScenario(rng, o);
  ASSERT_EQ(s.shadowers[0].chases, 0);
  ASSERT_EQ(s.shadowers[1].chases, 1);
  ASSERT_EQ(s.shadowers[2].chases, 0);
  const LyapunovFunction L(s);
  std::vector<std::pair<int, int>> pairs;
  for (const LyapunovFunction::Pair& p : L.pairs()) pairs.emplace_back(p.a, p.b);
  const std::vector<std::pair<int, int>> expected{{0, 1}, {0, 3}, {1, 2}, {1, 4}, {2, 3}, {3, 4}};
  EXPECT_EQ(pairs, expected);

  Scenario no_eta = s;
  no_eta.eta = 0.0;
  EXPECT_TRUE(LyapunovFunction(no_eta).pairs().empty());
}

TEST(LyapunovTest, RequiredRobotsByHand) {
  // Robots 0, 1 shadowees; 2 and 4 chase 0, 3 chases 1 (j mod M). Avoiding pairs as above:
  // (0,1) (0,3) (1,2) (1,4) (2,3) (3,4).
  Random rng(16);
  RandomScenarioOptions o;
  o.num_shadowees = 2;
  o.num_shadowers = 3;
  o.eta = 0.5;
  const Scenario s = RandomScenario(rng, o);
  const LyapunovFunction L(s);
  // Shadower 2: U_2 reads 0; pairs (1,2), (2,3) read 1, 3 and 3's shadowee 1. Not 4, its
  // co-chaser: no term holds both.
  EXPECT_EQ(L.RequiredRobots(2), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(L.RequiredRobots(4), (std::vector<int>{0, 1, 3, 4}));
  // Shadower 3: U_3 reads 1; pairs (0,3), (2,3), (3,4) read 0, 2, 4 (and their shadowee 0).
  EXPECT_EQ(L.RequiredRobots(3), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(L.RequiredRobots(0), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(L.Chasers(0), (std::vector<int>{0, 2}));
  EXPECT_EQ(L.Chasers(1), (std::vector<int>{1}));

  // η = 0: no pairs; a shadower needs its shadowee, a shadowee its chasers.
  Scenario no_eta = s;
  no_eta.eta = 0.0;
  const LyapunovFunction L0(no_eta);
  EXPECT_EQ(L0.RequiredRobots(0), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(L0.RequiredRobots(1), (std::vector<int>{1, 3}));
  EXPECT_EQ(L0.RequiredRobots(2), (std::vector<int>{0, 2}));
  EXPECT_EQ(L0.RequiredRobots(3), (std::vector<int>{1, 3}));
  EXPECT_EQ(L0.RequiredRobots(4), (std::vector<int>{0, 4}));
}

TEST(LyapunovTest, ShareGradientIsExactWhereItClaims) {
  // The entries of `robot` and, for a shadowee, of its chasers equal the full gradient. Both
  // sum the same terms in the same order, so they agree to rounding; 1e-12 relative is generous.
  std::vector<Sample> samples = MultiRobotSamples(17, 40, 5);
  for (Sample& s : testing::InfinitySamples(171, 20, 5)) samples.push_back(s);
  for (const Sample& sample : samples) {
    const LyapunovFunction L(sample.scenario);
    std::vector<Vec2> z;
    RobotPositions(sample.scenario, sample.x, &z);
    std::vector<Vec2> full;
    ASSERT_TRUE(std::isfinite(L.ValueAndGradient(z, &full)));
    const int M = sample.scenario.num_shadowees();
    for (int i = 0; i < L.num_robots(); ++i) {
      std::vector<Vec2> share(z.size(), Vec2::Constant(std::nan("")));
      ASSERT_TRUE(L.ShareGradient(i, z, &share));
      std::vector<int> exact{i};
      if (i < M) {
        for (int j : L.Chasers(i)) exact.push_back(M + j);
      }
      for (int e : exact) {
        EXPECT_LE((share[Idx(e)] - full[Idx(e)]).norm(), 1e-12 * std::max(1.0, full[Idx(e)].norm()))
            << "robot " << i << " entry " << e;
      }
    }
  }
}

}  // namespace
}  // namespace mocam::core
