// The kinematics (1), generalised (common/core/kinematics.h), and the state layout it works on
// (common/core/state.h): (1) in the paper's variables, θ̇ as the bearing rate, the world
// velocities as time derivatives of the positions, the headings of unicycle robots
// (docs/MATH.md F) and their initial values.

#include "common/core/kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/core/controller.h"
#include "common/core/index.h"
#include "common/core/speed_limits.h"
#include "common/core/state.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"
#include "tests/support/random_scenarios.h"

namespace mocam::core {

namespace {

using testing::Random;
using testing::RandomScenario;
using testing::RandomScenarioOptions;
using testing::RandomState;

std::vector<Vec2> RandomInputs(Random& rng, int n) {
  std::vector<Vec2> u;
  for (int i = 0; i < n; ++i) u.push_back(rng.InBox(3.0));
  return u;
}

TEST(StateTest, LayoutIndices) {
  const StateLayout layout(2, 3);
  EXPECT_EQ(layout.size(), 10u);
  EXPECT_EQ(layout.num_robots(), 5);
  EXPECT_EQ(layout.p(0), 0u);
  EXPECT_EQ(layout.p(1), 2u);
  EXPECT_EQ(layout.r(0), 4u);
  EXPECT_EQ(layout.theta(0), 5u);
  EXPECT_EQ(layout.r(2), 8u);
  EXPECT_EQ(layout.theta(2), 9u);
  EXPECT_EQ(layout.shadower_robot(1), 3);
  EXPECT_FALSE(layout.is_shadower(1));
  EXPECT_TRUE(layout.is_shadower(2));
}

// docs/MATH.md G: a shadower at infinity has the one entry s_j; the others keep (r_j, θ_j) in
// shadower order, the headings follow.
TEST(StateTest, LayoutWithShadowersAtInfinity) {
  Scenario s;
  s.shadowees.resize(2);
  s.shadowers.resize(3);
  s.shadowers[1].focal_direction = Vec2(0.0, 1.0);
  s.shadowers[2].kinematics = Kinematics::kUnicycle;
  const StateLayout layout(s);
  EXPECT_TRUE(layout.any_at_infinity());
  EXPECT_FALSE(layout.at_infinity(0));
  EXPECT_TRUE(layout.at_infinity(1));
  EXPECT_EQ(layout.r(0), 4u);
  EXPECT_EQ(layout.theta(0), 5u);
  EXPECT_EQ(layout.s(1), 6u);
  EXPECT_EQ(layout.r(2), 7u);
  EXPECT_EQ(layout.theta(2), 8u);
  EXPECT_EQ(layout.heading(layout.shadower_robot(2)), 9u);
  EXPECT_EQ(layout.size(), 10u);
  EXPECT_EQ(StateLayout::WithoutHeadings(s).size(), 9u);
  EXPECT_FALSE(StateLayout(2, 3).any_at_infinity());
}

TEST(StateTest, InitialStateAndPositionsOfPaperScenario2) {
  const Scenario s = testing::PaperScenario2();
  const StateVector x = InitialState(s);
  ASSERT_EQ(x.size(), 4u);
  EXPECT_EQ(x, (StateVector{0.0, 25.0, 10.0, M_PI / 2.0}));  // x(0) = (0, 25, 10, π/2)
  std::vector<Vec2> z;
  RobotPositions(s, x, &z);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[0], Vec2(0.0, 25.0));
  // q = (a + r cos θ, b + r sin θ) = (10 cos π/2, 10 sin π/2): cos(π/2) is 6e-17 in doubles.
  EXPECT_NEAR(z[1].x(), 0.0, 1e-15);
  EXPECT_NEAR(z[1].y(), 10.0, 1e-15);
}

// (1) written in the paper's variables, against StateDerivative, at random states and inputs.
TEST(KinematicsTest, MatchesPaperEquation1) {
  Random rng(201);
  for (int n = 0; n < 300; ++n) {
    Scenario s = testing::PaperScenario1();
    s.shadowers[0].focal_point = rng.InBox(10.0);
    testing::RandomStateOptions o;
    o.half_width = 40.0;
    const StateVector xs = RandomState(s, rng, o);
    const double x = xs[0], y = xs[1], theta = xs[3];
    const double a = s.shadowers[0].focal_point.x(), b = s.shadowers[0].focal_point.y();
    const double u01 = rng.Uniform(-3, 3), u02 = rng.Uniform(-3, 3);
    const double u11 = rng.Uniform(-3, 3), u12 = rng.Uniform(-3, 3);
    // Robot 0 is the shadowee (v1 = (u11, u12)), robot 1 the shadower (v0 = (u01, u02)).
    StateVector dxdt;
    StateDerivative(s, xs, {{u11, u12}, {u01, u02}}, &dxdt);
    ASSERT_EQ(dxdt.size(), 4u);
    const double x_dot = u11;
    const double y_dot = u12;
    const double r_dot = u01 * std::cos(theta) + u02 * std::sin(theta);
    const double theta_dot = (u12 * std::cos(theta) - u11 * std::sin(theta)) /
                             std::sqrt((x - a) * (x - a) + (y - b) * (y - b));
    // Same formulas, rounding only: 1e-14 of max(1, |value|).
    EXPECT_EQ(dxdt[0], x_dot);
    EXPECT_EQ(dxdt[1], y_dot);
    EXPECT_NEAR(dxdt[2], r_dot, 1e-14 * std::max(1.0, std::abs(r_dot)));
    EXPECT_NEAR(dxdt[3], theta_dot, 1e-14 * std::max(1.0, std::abs(theta_dot)));
  }
}

// Generalised (1): each shadower's θ̇_j is driven by its own shadowee's input, ṙ_j by its own;
// ShadowerRates is that share.
TEST(KinematicsTest, GeneralisedRatesPerShadower) {
  Random rng(202);
  for (int n = 0; n < 50; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    const Scenario s = RandomScenario(rng, o);
    const StateLayout layout(s);
    const StateVector x = RandomState(s, rng);
    const std::vector<Vec2> u = RandomInputs(rng, s.num_robots());
    StateVector dxdt;
    StateDerivative(s, x, u, &dxdt);
    for (int k = 0; k < s.num_shadowees(); ++k) {
      EXPECT_EQ(dxdt[layout.p(k)], u[Idx(k)].x());
      EXPECT_EQ(dxdt[layout.p(k) + 1], u[Idx(k)].y());
    }
    for (int j = 0; j < s.num_shadowers(); ++j) {
      const Shadower& r = s.shadowers[Idx(j)];
      const double theta = x[layout.theta(j)];
      const Vec2 p(x[layout.p(r.chases)], x[layout.p(r.chases) + 1]);
      const Vec2& u_own = u[Idx(layout.shadower_robot(j))];
      const Vec2& u_chased = u[Idx(r.chases)];
      const double r_dot = u_own.x() * std::cos(theta) + u_own.y() * std::sin(theta);
      const double theta_dot = (u_chased.y() * std::cos(theta) - u_chased.x() * std::sin(theta)) /
                               (p - r.focal_point).norm();
      EXPECT_NEAR(dxdt[layout.r(j)], r_dot, 1e-14 * std::max(1.0, std::abs(r_dot)));
      EXPECT_NEAR(dxdt[layout.theta(j)], theta_dot, 1e-14 * std::max(1.0, std::abs(theta_dot)));
      const Vec2 rates = ShadowerRates(r, theta, u_own, p, u_chased);
      EXPECT_EQ(rates.x(), dxdt[layout.r(j)]);
      EXPECT_EQ(rates.y(), dxdt[layout.theta(j)]);
    }
  }
}

// On the CCL (θ_j the bearing of p_σ(j) from f_j), θ̇_j is exactly the bearing rate
// d/dt atan2(p − f): checked against central differences of the bearing along ṗ. This is what
// keeps a shadower that starts on its CCL on it. Step ε = 1e-6 / |ṗ| (1e-6 m of motion); the
// bearing is smooth at ≥ 0.5 m from f, so the error is O(ε²) ≈ 1e-12 relative; tolerance 1e-8.
TEST(KinematicsTest, ThetaRateIsBearingRateOnTheCcl) {
  Random rng(203);
  for (int n = 0; n < 100; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    const Scenario s = RandomScenario(rng, o);
    const StateLayout layout(s);
    testing::RandomStateOptions so;
    so.on_ccl = true;
    const StateVector x = RandomState(s, rng, so);
    const std::vector<Vec2> u = RandomInputs(rng, s.num_robots());
    StateVector dxdt;
    StateDerivative(s, x, u, &dxdt);
    for (int j = 0; j < s.num_shadowers(); ++j) {
      const Shadower& r = s.shadowers[Idx(j)];
      const Vec2 p(x[layout.p(r.chases)], x[layout.p(r.chases) + 1]);
      const Vec2& p_dot = u[Idx(r.chases)];
      ASSERT_NEAR(x[layout.theta(j)], testing::Bearing(r.focal_point, p), 1e-15);
      const double eps = 1e-6 / std::max(1e-12, p_dot.norm());
      double delta = testing::Bearing(r.focal_point, p + eps * p_dot) -
                     testing::Bearing(r.focal_point, p - eps * p_dot);
      if (delta > M_PI) delta -= 2.0 * M_PI;  // across the branch cut of atan2
      if (delta < -M_PI) delta += 2.0 * M_PI;
      const double bearing_rate = delta / (2.0 * eps);
      EXPECT_NEAR(dxdt[layout.theta(j)], bearing_rate,
                  1e-8 * std::max(1.0, std::abs(bearing_rate)));
    }
  }
}

// RobotVelocities: ṗ_k and q̇_j = ṙ_j e(θ_j) + r_j θ̇_j e⊥(θ_j), against central differences of
// the positions z(x) along dx/dt (step 1e-6·max(1, |x|∞)/|dx/dt|∞; z is smooth in x, so the
// error is O(ε²) plus rounding ε_mach |z| / ε ≈ 1e-9 relative; tolerance 1e-7·max(1, |v|)).
TEST(KinematicsTest, RobotVelocitiesAreTimeDerivativesOfPositions) {
  Random rng(204);
  for (int n = 0; n < 100; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    const Scenario s = RandomScenario(rng, o);
    const StateVector x = RandomState(s, rng);
    const std::vector<Vec2> u = RandomInputs(rng, s.num_robots());
    StateVector dxdt;
    StateDerivative(s, x, u, &dxdt);
    std::vector<Vec2> v;
    RobotVelocities(s, x, dxdt, &v);
    ASSERT_EQ(v.size(), static_cast<std::size_t>(s.num_robots()));
    double x_scale = 1.0;
    double f_scale = 1e-12;
    for (std::size_t i = 0; i < x.size(); ++i) {
      x_scale = std::max(x_scale, std::abs(x[i]));
      f_scale = std::max(f_scale, std::abs(dxdt[i]));
    }
    const double eps = 1e-6 * x_scale / f_scale;
    StateVector xp = x;
    StateVector xm = x;
    for (std::size_t i = 0; i < x.size(); ++i) {
      xp[i] += eps * dxdt[i];
      xm[i] -= eps * dxdt[i];
    }
    std::vector<Vec2> zp;
    std::vector<Vec2> zm;
    RobotPositions(s, xp, &zp);
    RobotPositions(s, xm, &zm);
    for (int i = 0; i < s.num_robots(); ++i) {
      const Vec2 fd = (zp[Idx(i)] - zm[Idx(i)]) / (2.0 * eps);
      EXPECT_LE((fd - v[Idx(i)]).norm(), 1e-7 * std::max(1.0, v[Idx(i)].norm())) << "robot " << i;
    }
    // A shadowee's velocity is its input; a shadower's is not (only u_j · e(θ_j) acts).
    for (int k = 0; k < s.num_shadowees(); ++k) EXPECT_EQ(v[Idx(k)], u[Idx(k)]);
  }
}

// ψ̇ = ż · e⊥(ψ) / ℓ: the wheel axle b = z − ℓ e(ψ) then moves along e(ψ) only (no sideways
// slip), at the forward speed v = ż · e(ψ).
TEST(KinematicsTest, HeadingRateMovesTheAxleForwardOnly) {
  Random rng(205);
  for (int n = 0; n < 10000; ++n) {
    const Vec2 z_dot = rng.InBox(5.0);
    const double psi = rng.Uniform(-10.0, 10.0);
    const double ell = rng.Uniform(0.01, 1.0);
    const double psi_dot = HeadingRate(z_dot, psi, ell);
    const Vec2 axle_dot = z_dot - ell * psi_dot * UnitNormal(psi);  // d/dt (z − ℓ e(ψ))
    EXPECT_LE(std::abs(axle_dot.dot(UnitNormal(psi))), 1e-14 * std::max(1.0, z_dot.norm()));
    EXPECT_NEAR(axle_dot.dot(UnitVector(psi)), z_dot.dot(UnitVector(psi)), 1e-14 * z_dot.norm());
    EXPECT_EQ(psi_dot, UnicycleCommandFor(z_dot, psi, ell).omega);
  }
}

// In a mixed team, StateDerivative gives (p, r, θ) rates as for holonomic robots and, for each
// unicycle, ψ̇ = HeadingRate of its control point's true velocity (RobotVelocities).
TEST(KinematicsTest, StateDerivativeTurnsEachUnicycleWithItsControlPoint) {
  int unicycles = 0;
  for (const testing::StateSample& sample : testing::MixedSamples(206, 60, 3)) {
    const Scenario& s = sample.scenario;
    const StateLayout layout(s);
    Random rng(static_cast<std::uint64_t>(unicycles) + 1);
    const std::vector<Vec2> u = RandomInputs(rng, s.num_robots());
    StateVector dxdt;
    StateDerivative(s, sample.x, u, &dxdt);
    ASSERT_EQ(dxdt.size(), layout.size());
    Scenario holonomic = s;
    for (Shadowee& e : holonomic.shadowees) e.kinematics = Kinematics::kHolonomic;
    for (Shadower& r : holonomic.shadowers) r.kinematics = Kinematics::kHolonomic;
    const std::size_t n = 2 * Idx(s.num_robots());
    StateVector x_holonomic = sample.x;
    x_holonomic.resize(n);
    StateVector dxdt_holonomic;
    StateDerivative(holonomic, x_holonomic, u, &dxdt_holonomic);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(dxdt[i], dxdt_holonomic[i]);
    std::vector<Vec2> z_dot;
    RobotVelocities(s, sample.x, dxdt, &z_dot);
    for (int i = 0; i < s.num_robots(); ++i) {
      if (!layout.is_unicycle(i)) continue;
      ++unicycles;
      const double ell = BodyOf(s, i).unicycle->look_ahead;
      EXPECT_NEAR(dxdt[layout.heading(i)],
                  z_dot[Idx(i)].dot(UnitNormal(sample.x[layout.heading(i)])) / ell,
                  1e-12 * std::max(1.0, std::abs(dxdt[layout.heading(i)])));
    }
  }
  EXPECT_GT(unicycles, 100);
}

// ψ(0): the given heading, else the direction of the control point's velocity of the closed loop
// (1) + (6) at x(0) with every limit removed (0 where that velocity is zero).
TEST(StateTest, InitialHeadingIsGivenOrThatOfTheFreeVelocity) {
  Random rng(207);
  int defaulted = 0;
  for (int n = 0; n < 60; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 4);
    o.num_obstacles = rng.Int(0, 2);
    o.speed_limits = true;
    Scenario s = RandomScenario(rng, o);
    testing::MakeMixed(rng, &s, 0.7);
    const StateLayout layout(s);
    const StateVector x0 = InitialState(s);
    ASSERT_EQ(x0.size(), layout.size());
    const Scenario free = testing::WithoutLimits(s);
    const LyapunovFunction L_free(free);
    ControllerWorkspace ws;
    std::vector<Vec2> u;
    ASSERT_FALSE(std::isnan(AllInputs(L_free, x0, &ws, &u)));
    StateVector dxdt;
    StateDerivative(free, x0, u, &dxdt);
    std::vector<Vec2> z_dot;
    RobotVelocities(free, x0, dxdt, &z_dot);
    for (int i = 0; i < s.num_robots(); ++i) {
      if (!layout.is_unicycle(i)) {
        EXPECT_EQ(InitialHeading(s, i), 0.0);
        continue;
      }
      const double psi = x0[layout.heading(i)];
      EXPECT_EQ(InitialHeading(s, i), psi);
      const std::optional<double>& given = BodyOf(s, i).unicycle->heading;
      if (given) {
        EXPECT_EQ(psi, *given);
        continue;
      }
      ++defaulted;
      const Vec2& v = z_dot[Idx(i)];
      EXPECT_NEAR(std::remainder(psi - std::atan2(v.y(), v.x()), 2 * M_PI), 0.0, 1e-12);
    }
  }
  EXPECT_GT(defaulted, 20);

  // A lone shadowee on its target: no velocity, heading 0.
  Scenario still = testing::PaperScenario1();
  still.shadowers.clear();
  still.shadowees[0].initial_position = still.shadowees[0].target;
  still.shadowees[0].kinematics = Kinematics::kUnicycle;
  EXPECT_EQ(InitialHeading(still, 0), 0.0);
  EXPECT_EQ(InitialState(still).size(), 3u);
  // The paper's hunter as a unicycle faces the direction it is first driven in.
  Scenario paper = testing::PaperScenario1();
  paper.shadowers[0].kinematics = Kinematics::kUnicycle;
  paper.shadowers[0].safety_radius = 0.1;
  const StateVector x0 = InitialState(paper);
  ASSERT_EQ(x0.size(), 5u);
  EXPECT_TRUE(std::isfinite(x0[4]));
  paper.shadowers[0].unicycle.heading = 1.25;
  EXPECT_EQ(InitialState(paper)[4], 1.25);
}

}  // namespace
}  // namespace mocam::core
