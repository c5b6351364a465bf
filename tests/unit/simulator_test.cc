// The central simulator (common/core/simulator.h) on the paper's two scenarios and a
// multi-robot scenario: L non-increasing along the run, convergence, obstacle clearance, the
// CCL kept, and RK4's order-4 convergence to an adaptive DOPRI5 reference; teams mixing holonomic
// and unicycle robots with speed limits that bind (docs/MATH.md E, F), checked at every stage;
// teams mixing shadowers with focal points and at infinity (docs/MATH.md G).

#include "common/core/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/core/index.h"
#include "common/core/kinematics.h"
#include "common/core/speed_limits.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"
#include "tests/support/random_scenarios.h"

namespace mocam::core {

namespace {

// Our multi-robot scenario (deploy/scenarios/two-prey-three-hunters.yaml, built in code): prey_a
// (20, 0) → (10, 30) chased by hunter_a1 (f = (0, −10)) and hunter_a2 (f = (40, −10)); prey_b
// (−20, 5) → (−15, 30) chased by hunter_b (f = (−30, −10)); a rock at (0, 20), radius 1.5; paper
// gains, β = 1, η = 1, safety radius 0.3 m; every shadower starts on its CCL.
Scenario TwoPreyThreeHunters() {
  Scenario s;
  s.name = "two-prey-three-hunters";
  s.eta = 1.0;
  s.capture_radius = 0.5;
  const Gains gains{1.0, 1.0, 0.1, {10.0, 10.0}};
  const auto prey = [&](const char* id, Vec2 p0, Vec2 target) {
    Shadowee e;
    e.id = id;
    e.initial_position = p0;
    e.target = target;
    e.target_radius = 0.5;
    e.gains = gains;
    e.safety_radius = 0.3;
    return e;
  };
  s.shadowees = {prey("prey_a", {20, 0}, {10, 30}), prey("prey_b", {-20, 5}, {-15, 30})};
  const auto hunter = [&](const char* id, Vec2 f, int chases, double r) {
    Shadower h;
    h.id = id;
    h.focal_point = f;
    h.chases = chases;
    h.initial_r = r;
    h.initial_theta = testing::Bearing(f, s.shadowees[Idx(chases)].initial_position);
    h.gains = gains;
    h.safety_radius = 0.3;
    return h;
  };
  s.shadowers = {hunter("hunter_a1", {0, -10}, 0, 10), hunter("hunter_a2", {40, -10}, 0, 10),
                 hunter("hunter_b", {-30, -10}, 1, 8)};
  s.obstacles = {{"rock", {0, 20}, 1.5}};
  s.integration.step_s = 0.01;
  s.integration.t_max_s = 300.0;
  return s;
}

class SimulatorTest : public ::testing::Test {
 protected:
  // Runs `s` with RK4 at step h until convergence (or t_max) and checks what every converging
  // run must satisfy. Returns the result for scenario-specific checks.
  SimulationResult RunAndCheckConverging(Scenario s, double h,
                                         IntegratorKind method = IntegratorKind::kRk4) {
    s.integration.method = method;
    s.integration.step_s = h;
    const SimulationResult r = Simulate(s);
    EXPECT_FALSE(r.left_domain) << r.stop_reason;
    EXPECT_EQ(r.stop_reason, "converged");
    const RunSummary& sum = r.summary;
    EXPECT_TRUE(sum.converged);
    // L non-increasing at every integration step, to 1e-12 of max(1, L) (rounding of L).
    EXPECT_TRUE(sum.L_monotone) << "max rise " << sum.max_L_increase;
    EXPECT_LE(sum.max_L_increase, 0.0);
    EXPECT_EQ(sum.instants, r.steps + 1);
    // ...and along the recorded rows, where L̇ = Σ w·u ≤ 0 as well.
    for (std::size_t n = 1; n < r.rows.size(); ++n) {
      EXPECT_LE(r.rows[n].L, r.rows[n - 1].L) << "t = " << r.rows[n].t;
      EXPECT_LE(r.rows[n].L_dot, 0.0);
    }
    // Every shadowee arrived, every shadower captured, at the end.
    for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
      EXPECT_TRUE(sum.arrival_time[k].has_value());
      const Vec2& p = r.rows.back().position[k];
      EXPECT_LE((p - s.shadowees[k].target).norm(), s.shadowees[k].target_radius);
    }
    for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
      EXPECT_TRUE(sum.capture_time[j].has_value());
      const Vec2& q = r.rows.back().position[s.shadowees.size() + j];
      const Vec2& p = r.rows.back().position[Idx(s.shadowers[j].chases)];
      EXPECT_LE((q - p).norm(), s.capture_radius);
    }
    // Started on the CCL, kept on it: (1) moves θ with the bearing exactly; the integrator
    // integrates θ̇, so the deviation is integration error (RK4 at h = 0.01, DOPRI5 at 1e-10,
    // both of order 1e-10 m): < 1e-8 m.
    EXPECT_LT(sum.max_ccl_deviation, 1e-8);
    if (!s.obstacles.empty()) {
      EXPECT_TRUE(sum.min_obstacle_clearance.has_value());
      EXPECT_GT(sum.min_obstacle_clearance.value_or(-1.0), 0.0);
    }
    if (sum.min_robot_clearance) {
      EXPECT_GT(*sum.min_robot_clearance, 0.0);
    }
    std::printf(
        "%s, %s h = %g: converged at t = %.2f s (%zu steps), L %.6g -> %.3g, max CCL "
        "deviation %.3g m, min obstacle clearance %s, min robot clearance %s\n",
        s.name.c_str(), method == IntegratorKind::kRk4 ? "RK4" : "DOPRI5(1e-10)", h, sum.t_end,
        r.steps, r.rows.front().L, sum.final_L, sum.max_ccl_deviation,
        sum.min_obstacle_clearance ? std::to_string(*sum.min_obstacle_clearance).c_str() : "-",
        sum.min_robot_clearance ? std::to_string(*sum.min_robot_clearance).c_str() : "-");
    return r;
  }

  // The state at T of `s` integrated with `options` (stop_when_converged off).
  static StateVector FinalState(Scenario s, IntegratorKind method, double h, double T,
                                double tol = 1e-10) {
    s.integration.method = method;
    s.integration.step_s = h;
    s.integration.t_max_s = T;
    s.integration.record_interval_s = T;
    s.integration.abs_tol = tol;
    s.integration.rel_tol = tol;
    s.integration.stop_when_converged = false;
    const SimulationResult r = Simulate(s);
    EXPECT_FALSE(r.left_domain) << r.stop_reason;
    EXPECT_EQ(r.stop_reason, "t_max");
    EXPECT_DOUBLE_EQ(r.rows.back().t, T);
    return r.rows.back().x;
  }

  static double MaxDifference(const StateVector& a, const StateVector& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
  }

  // RK4 at h = 0.2, 0.1, 0.05, 0.025 against a DOPRI5 reference at T = 20 s: the error (max
  // over the state) must fall by 2⁴ = 16 per halving. The reference runs at tolerance 1e-14: at
  // 1e-12 its own global error is ~3e-12, as large as RK4's at h = 0.025 in
  // scenario 1, and pulls the last ratio down to ~13.6; at 1e-14 it is ~1e-13. Accepted band for
  // every ratio [15, 20]: the h⁵ term still adds up to ~17 % at h = 0.2 → 0.1 in scenario 2
  // (the pass by the obstacle is the fastest part of the motion); the last ratio, the closest
  // to the asymptote, must lie in [15.5, 17].
  static void CheckOrderFour(const Scenario& s) {
    const double T = 20.0;
    const StateVector reference = FinalState(s, IntegratorKind::kDopri5, 0.01, T, 1e-14);
    double previous = 0.0;
    std::printf("%s, RK4 vs DOPRI5(1e-14) at T = %g s:\n", s.name.c_str(), T);
    for (double h : {0.2, 0.1, 0.05, 0.025}) {
      const double error = MaxDifference(FinalState(s, IntegratorKind::kRk4, h, T), reference);
      if (previous > 0.0) {
        const double ratio = previous / error;
        std::printf("  h = %-6g error %.4e  ratio %.3f\n", h, error, ratio);
        EXPECT_GE(ratio, 15.0) << "h = " << h;
        EXPECT_LE(ratio, 20.0) << "h = " << h;
        if (h == 0.025) {
          EXPECT_GE(ratio, 15.5);
          EXPECT_LE(ratio, 17.0);
        }
      } else {
        std::printf("  h = %-6g error %.4e\n", h, error);
      }
      previous = error;
    }
  }
};

TEST_F(SimulatorTest, PaperScenario1) {
  const SimulationResult r = RunAndCheckConverging(testing::PaperScenario1(), 0.01);
  EXPECT_FALSE(r.summary.min_obstacle_clearance.has_value());
}

TEST_F(SimulatorTest, PaperScenario2AvoidsTheObstacle) {
  RunAndCheckConverging(testing::PaperScenario2(), 0.01);
}

TEST_F(SimulatorTest, MultiRobotScenarioConverges) {
  RunAndCheckConverging(TwoPreyThreeHunters(), 0.01);
}

// Random teams (1–3 shadowees, 1–5 shadowers, 0–3 obstacles, safety radii, speed limits on
// every other one; β > 0, as the paper requires: a robot with β = 0 has no obstacle barrier and
// does run into obstacles): none gets stuck, L falls at every step, nothing is ever hit.
TEST_F(SimulatorTest, RandomTeamsConverge) {
  testing::Random rng(301);
  int converged = 0;
  double latest = 0.0;
  double worst_ccl = 0.0;
  for (int n = 0; n < 20; ++n) {
    testing::RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    o.num_obstacles = rng.Int(0, 3);
    o.speed_limits = n % 2 == 0;
    o.zero_beta_probability = 0.0;
    Scenario s = testing::RandomScenario(rng, o);
    s.integration.step_s = 0.01;
    s.integration.t_max_s = 1500.0;
    SimulationHooks hooks;
    hooks.record = false;
    const SimulationResult r = Simulate(s, hooks);
    EXPECT_FALSE(r.left_domain) << "scenario " << n << ": " << r.stop_reason;
    EXPECT_TRUE(r.summary.converged) << "scenario " << n << " stuck at L = " << r.summary.final_L;
    EXPECT_TRUE(r.summary.L_monotone) << "scenario " << n;
    // δ down to 1 and α up to 2 make these loops up to ~20× faster than the paper's, and
    // RK4's error grows as (h·rate)⁴: the CCL is kept to < 1e-6 m here (an order above RK4's
    // error at these rates).
    EXPECT_LT(r.summary.max_ccl_deviation, 1e-6) << "scenario " << n;
    worst_ccl = std::max(worst_ccl, r.summary.max_ccl_deviation);
    if (r.summary.min_obstacle_clearance) {
      EXPECT_GT(*r.summary.min_obstacle_clearance, 0.0);
    }
    if (r.summary.min_robot_clearance) {
      EXPECT_GT(*r.summary.min_robot_clearance, 0.0);
    }
    converged += r.summary.converged ? 1 : 0;
    latest = std::max(latest, r.summary.t_end);
  }
  std::printf(
      "random teams: %d/20 converged, the slowest at t = %.1f s, max CCL deviation %.3g m\n",
      converged, latest, worst_ccl);
}

// Random teams in which each shadower is at infinity with probability ½ (docs/MATH.md G; both
// kinds on one shadowee too), speed limits on every other: converged, L non-increasing, and
// the direction from each shadower at infinity to its shadowee d exactly at every step — it
// holds by construction, q = p − s d, so only rounding of q (≲ 1e-14 of the workspace) is left.
TEST_F(SimulatorTest, TeamsWithShadowersAtInfinityConvergeOnTheirDirections) {
  testing::Random rng(303);
  int at_infinity = 0;
  int mixed_on_one = 0;
  double worst_direction = 0.0;
  for (int n = 0; n < 8; ++n) {
    testing::RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 2);
    o.num_shadowers = rng.Int(2, 4);
    o.num_obstacles = rng.Int(0, 2);
    o.speed_limits = n % 2 == 0;
    o.zero_beta_probability = 0.0;
    o.at_infinity_probability = 0.5;
    Scenario s = testing::RandomScenario(rng, o);
    s.integration.t_max_s = 1500.0;
    SimulationHooks hooks;
    hooks.record = false;
    const SimulationResult r = Simulate(s, hooks);
    EXPECT_FALSE(r.left_domain) << "scenario " << n << ": " << r.stop_reason;
    EXPECT_TRUE(r.summary.converged) << "scenario " << n << " stuck at L = " << r.summary.final_L;
    EXPECT_TRUE(r.summary.L_monotone) << "scenario " << n;
    std::vector<int> kinds(s.shadowees.size(), 0);  // bit 0: focal point, bit 1: at infinity
    for (int j = 0; j < s.num_shadowers(); ++j) {
      const Shadower& h = s.shadowers[Idx(j)];
      kinds[Idx(h.chases)] |= h.at_infinity() ? 2 : 1;
      if (!h.at_infinity()) continue;
      ++at_infinity;
      const double d = r.summary.shadower_max_ccl_deviation[Idx(j)];
      EXPECT_LE(d, 1e-12) << "scenario " << n << " shadower " << j;
      worst_direction = std::max(worst_direction, d);
    }
    for (int k : kinds) mixed_on_one += k == 3 ? 1 : 0;
  }
  EXPECT_GT(at_infinity, 4);
  EXPECT_GT(mixed_on_one, 0);
  std::printf(
      "at infinity: %d shadowers, %d shadowees chased by both kinds, max distance from "
      "the line through p with direction d %.3g m\n",
      at_infinity, mixed_on_one, worst_direction);
}

TEST_F(SimulatorTest, Rk4ConvergesAtOrderFourPaperScenario1) {
  CheckOrderFour(testing::PaperScenario1());
}

TEST_F(SimulatorTest, Rk4ConvergesAtOrderFourPaperScenario2) {
  CheckOrderFour(testing::PaperScenario2());
}

TEST_F(SimulatorTest, Rk4ConvergesAtOrderFourMultiRobot) { CheckOrderFour(TwoPreyThreeHunters()); }

TEST_F(SimulatorTest, Dopri5RunsOfThePaperScenariosConverge) {
  RunAndCheckConverging(testing::PaperScenario1(), 0.01, IntegratorKind::kDopri5);
  const SimulationResult r =
      RunAndCheckConverging(testing::PaperScenario2(), 0.01, IntegratorKind::kDopri5);
  // Convergence is detected at step ends only: DOPRI5's steps are ~0.4 s here, so its
  // convergence time may lie a step after RK4's (81.63 s).
  EXPECT_NEAR(r.summary.t_end, 81.63, 2.0);
}

// Every row: t on the record grid (n · 0.1 s, to rounding), then the final instant; its
// positions, L, L̇ and inputs those of its state; L̇ = −Σ δ|u|² against the centred difference
// quotient of L along the recorded rows (docs/MATH.md D): O(Δ²) with Δ = 0.1 s, so the tolerance
// is 2e-3 of max |L̇|.
TEST_F(SimulatorTest, RowsAreConsistentAndOnTheRecordGrid) {
  for (IntegratorKind method : {IntegratorKind::kRk4, IntegratorKind::kDopri5}) {
    const Scenario s = testing::PaperScenario2();
    Scenario run = s;
    run.integration.method = method;
    const SimulationResult r = Simulate(run);
    ASSERT_GT(r.rows.size(), 100u);
    const LyapunovFunction L(s);
    ControllerWorkspace ws(2);
    double max_L_dot = 0.0;
    for (std::size_t n = 0; n < r.rows.size(); ++n) {
      const TraceRow& row = r.rows[n];
      if (n + 1 < r.rows.size()) {
        EXPECT_NEAR(row.t, 0.1 * static_cast<double>(n), 1e-9) << "row " << n;
      } else {
        EXPECT_EQ(row.t, r.summary.t_end);
        EXPECT_GT(row.t, r.rows[n - 1].t);
      }
      std::vector<Vec2> z;
      RobotPositions(s, row.x, &z);
      EXPECT_EQ(row.position, z);
      std::vector<Vec2> u;
      double value = 0.0;
      const double L_dot = AllInputs(L, row.x, &ws, &u, &value);
      EXPECT_EQ(row.L, value);
      EXPECT_EQ(row.L_dot, L_dot);
      EXPECT_EQ(row.input, u);
      max_L_dot = std::max(max_L_dot, std::abs(L_dot));
    }
    double worst = 0.0;
    for (std::size_t n = 1; n + 2 < r.rows.size(); ++n) {
      const double quotient =
          (r.rows[n + 1].L - r.rows[n - 1].L) / (r.rows[n + 1].t - r.rows[n - 1].t);
      worst = std::max(worst, std::abs(quotient - r.rows[n].L_dot));
    }
    EXPECT_LE(worst, 2e-3 * max_L_dot);
    std::printf("%s rows: |difference quotient of L - L_dot| <= %.3g (max |L_dot| %.3g)\n",
                method == IntegratorKind::kRk4 ? "RK4" : "DOPRI5", worst, max_L_dot);
  }
}

TEST_F(SimulatorTest, RunsToTmaxAndShortensTheLastStep) {
  Scenario s = testing::PaperScenario1();
  s.integration.step_s = 0.03;
  s.integration.t_max_s = 1.0;  // 33 steps of 0.03 and one of 0.01
  s.integration.stop_when_converged = false;
  const SimulationResult r = Simulate(s);
  EXPECT_EQ(r.stop_reason, "t_max");
  EXPECT_EQ(r.steps, 34u);
  EXPECT_EQ(r.rows.back().t, 1.0);
  EXPECT_EQ(r.summary.t_end, 1.0);
  EXPECT_EQ(r.evaluations, 4u * 34u + r.rows.size());  // 4 stages per step, 1 per row
  s.integration.method = IntegratorKind::kDopri5;
  const SimulationResult d = Simulate(s);
  EXPECT_EQ(d.stop_reason, "t_max");
  EXPECT_EQ(d.rows.back().t, 1.0);

  // Without stopping, a converging scenario runs on to t_max and stays converged.
  Scenario on = testing::PaperScenario1();
  on.integration.t_max_s = 120.0;
  on.integration.stop_when_converged = false;
  const SimulationResult full = Simulate(on);
  EXPECT_EQ(full.stop_reason, "t_max");
  EXPECT_EQ(full.steps, 12000u);
  EXPECT_TRUE(full.summary.converged);
  EXPECT_TRUE(full.summary.L_monotone);
}

// A DOPRI5 step ending exactly on a record instant (here the first step, whose initial size is
// the record interval) must not stall the recording for the rest of the run.
TEST_F(SimulatorTest, Dopri5StepEndingOnARecordInstantKeepsRecording) {
  Scenario s = testing::PaperScenario1();
  s.integration.method = IntegratorKind::kDopri5;
  s.integration.step_s = 0.1;
  s.integration.record_interval_s = 0.1;
  const SimulationResult r = Simulate(s);
  EXPECT_EQ(r.stop_reason, "converged");
  ASSERT_GT(r.rows.size(), 800u);  // ~86.5 s at 0.1 s
  for (std::size_t n = 0; n + 1 < r.rows.size(); ++n) {
    EXPECT_NEAR(r.rows[n].t, 0.1 * static_cast<double>(n), 1e-9) << "row " << n;
  }
}

// A shadowee at (0, 0) headed for (20, 0) through a rock at (10, 0), radius 2, with steps far
// too large. RK4 at a fixed 5 s step lands in the rock: the run stops, reports it, and records
// no row outside D. DOPRI5 from a 5 s first step must instead shrink the steps whose stages
// leave D (regression: odeint accepted them, its error test does not see NaN) and converge.
TEST_F(SimulatorTest, LeavingTheDomain) {
  Scenario s = testing::PaperScenario1();
  s.shadowees[0].initial_position = {0, 0};
  s.shadowees[0].target = {20, 0};
  s.shadowers[0].focal_point = {0, -10};
  s.shadowers[0].initial_r = 5.0;
  s.shadowers[0].initial_theta = M_PI / 2.0;
  s.obstacles = {{"rock", {10, 0}, 2.0}};
  s.integration.step_s = 5.0;
  const SimulationResult rk4 = Simulate(s);
  EXPECT_TRUE(rk4.left_domain);
  EXPECT_EQ(rk4.stop_reason.rfind("left the domain D", 0), 0u) << rk4.stop_reason;
  for (const TraceRow& row : rk4.rows) EXPECT_TRUE(std::isfinite(row.L));

  s.integration.method = IntegratorKind::kDopri5;
  s.integration.abs_tol = 1e-3;
  s.integration.rel_tol = 1e-3;
  const SimulationResult dopri = Simulate(s);
  EXPECT_FALSE(dopri.left_domain) << dopri.stop_reason;
  EXPECT_EQ(dopri.stop_reason, "converged");
  for (const TraceRow& row : dopri.rows) {
    EXPECT_TRUE(std::isfinite(row.L)) << "t = " << row.t;
  }
  ASSERT_TRUE(dopri.summary.min_obstacle_clearance.has_value());
  EXPECT_GT(*dopri.summary.min_obstacle_clearance, 0.0);
}

// A mixed team with binding limits: seeded random scenario (speed limits on about 70 % of the
// robots, every unicycle with a forward limit as a real one has), β > 0 so that runs stay in D.
Scenario MixedTeam(testing::Random& rng) {
  testing::RandomScenarioOptions o;
  o.num_shadowees = rng.Int(1, 3);
  o.num_shadowers = rng.Int(1, 4);
  o.num_obstacles = rng.Int(0, 2);
  o.speed_limits = true;
  o.zero_beta_probability = 0.0;
  Scenario s = testing::RandomScenario(rng, o);
  testing::MakeMixed(rng, &s);
  const auto forward_limit = [&rng](auto& robot) {
    if (robot.kinematics == Kinematics::kUnicycle && !robot.max_speed) {
      robot.max_speed = rng.Uniform(0.5, 3.0);
    }
  };
  for (Shadowee& e : s.shadowees) forward_limit(e);
  for (Shadower& r : s.shadowers) forward_limit(r);
  s.integration.step_s = 0.01;
  s.integration.t_max_s = 40.0;
  s.integration.stop_when_converged = false;
  return s;
}

// MakeTraceRow: a unicycle's heading, and the (v, ω) that move its control point at the row's
// velocity; zeros for a holonomic robot.
TEST_F(SimulatorTest, RowsOfUnicyclesCarryHeadingForwardSpeedAndTurnRate) {
  testing::Random rng(401);
  int unicycles = 0;
  for (int n = 0; n < 5; ++n) {
    Scenario s = MixedTeam(rng);
    s.integration.t_max_s = 5.0;
    const SimulationResult r = Simulate(s);
    const StateLayout layout(s);
    ASSERT_FALSE(r.left_domain) << r.stop_reason;
    for (const TraceRow& row : r.rows) {
      ASSERT_EQ(row.heading.size(), Idx(s.num_robots()));
      ASSERT_EQ(row.forward_speed.size(), Idx(s.num_robots()));
      ASSERT_EQ(row.turn_rate.size(), Idx(s.num_robots()));
      for (int i = 0; i < s.num_robots(); ++i) {
        if (!layout.is_unicycle(i)) {
          EXPECT_EQ(row.heading[Idx(i)], 0.0);
          EXPECT_EQ(row.forward_speed[Idx(i)], 0.0);
          EXPECT_EQ(row.turn_rate[Idx(i)], 0.0);
          continue;
        }
        ++unicycles;
        const double psi = row.x[layout.heading(i)];
        const double ell = BodyOf(s, i).unicycle->look_ahead;
        EXPECT_EQ(row.heading[Idx(i)], psi);
        const Vec2 z_dot = row.forward_speed[Idx(i)] * UnitVector(psi) +
                           ell * row.turn_rate[Idx(i)] * UnitNormal(psi);
        EXPECT_LE((z_dot - row.velocity[Idx(i)]).norm(),
                  1e-13 * std::max(1.0, row.velocity[Idx(i)].norm()));
      }
    }
  }
  EXPECT_GT(unicycles, 100);
}

// What every closed-loop evaluation of a limited mixed team must satisfy, checked from dx/dt
// (kinematics.h) rather than from the controller's scales: every robot's commanded velocity
// within its limits, a unicycle's (v, ω) within v_max, ω_max and reproducing its control point's
// velocity (and ψ̇ = ω), L̇ = Σ w·u ≤ 0, and each shadower's θ̇ the bearing rate of its
// (scaled) shadowee. 1e-9 relative: far above rounding, far below any violation that matters.
class CheckedLoop {
 public:
  CheckedLoop(const LyapunovFunction& L, ClosedLoopSystem* system)
      : L_(L),
        s_(L.scenario()),
        layout_(L.scenario()),
        system_(system),
        speed_(Idx(s_.num_robots()), 0.0),
        turn_(Idx(s_.num_robots()), 0.0),
        reached_(Idx(s_.num_robots()), false) {}

  void operator()(const StateVector& x, StateVector& dxdt, double /*t*/) {
    double value = 0.0;
    double L_dot = 0.0;
    system_->Evaluate(x, &dxdt, &value, &L_dot);
    ++evaluations_;
    ASSERT_TRUE(std::isfinite(L_dot));
    EXPECT_LE(L_dot, 0.0);
    std::vector<Vec2> z_dot;
    RobotVelocities(s_, x, dxdt, &z_dot);
    std::vector<Vec2> z;
    RobotPositions(s_, x, &z);
    for (int i = 0; i < s_.num_robots(); ++i) {
      const RobotBody body = BodyOf(s_, i);
      const Vec2& zd = z_dot[Idx(i)];
      if (i < s_.num_shadowees()) {
        EXPECT_EQ(zd, system_->input()[Idx(i)]);
      }
      if (!layout_.is_unicycle(i)) {
        speed_[Idx(i)] = std::max(speed_[Idx(i)], zd.norm());
        if (body.max_speed) {
          EXPECT_LE(zd.norm(), *body.max_speed * (1 + 1e-9)) << "robot " << i;
          if (zd.norm() >= *body.max_speed * (1 - 1e-9)) reached_[Idx(i)] = true;
        }
        continue;
      }
      const double psi = x[layout_.heading(i)];
      const double ell = body.unicycle->look_ahead;
      const UnicycleCommand c = UnicycleCommandFor(zd, psi, ell);
      // F: v e(ψ) + ℓ ω e⊥(ψ) = u, and the heading turns at ω.
      EXPECT_LE((c.v * UnitVector(psi) + ell * c.omega * UnitNormal(psi) - zd).norm(),
                1e-13 * std::max(1.0, zd.norm()));
      EXPECT_NEAR(dxdt[layout_.heading(i)], c.omega, 1e-13 * std::max(1.0, std::abs(c.omega)));
      speed_[Idx(i)] = std::max(speed_[Idx(i)], std::abs(c.v));
      turn_[Idx(i)] = std::max(turn_[Idx(i)], std::abs(c.omega));
      EXPECT_LE(std::abs(c.v), *body.max_speed * (1 + 1e-9)) << "robot " << i;
      if (std::abs(c.v) >= *body.max_speed * (1 - 1e-9)) reached_[Idx(i)] = true;
      if (body.unicycle->max_turn_rate) {
        const double w_max = *body.unicycle->max_turn_rate;
        EXPECT_LE(std::abs(c.omega), w_max * (1 + 1e-9)) << "robot " << i;
        if (std::abs(c.omega) >= w_max * (1 - 1e-9)) reached_[Idx(i)] = true;
      }
    }
    for (int j = 0; j < s_.num_shadowers(); ++j) {
      // θ̇_j against the bearing rate of σ(j) from f_j: (ṗ · e⊥(β)) / ρ, β the bearing; they
      // differ only by how far θ_j is off the bearing (|Δθ| |ṗ| / ρ).
      const Shadower& sh = s_.shadowers[Idx(j)];
      const Vec2 d = z[Idx(sh.chases)] - sh.focal_point;
      const double beta = std::atan2(d.y(), d.x());
      const Vec2& p_dot = z_dot[Idx(sh.chases)];
      const double bearing_rate = p_dot.dot(UnitNormal(beta)) / d.norm();
      const double off = std::abs(std::remainder(x[layout_.theta(j)] - beta, 2 * M_PI));
      EXPECT_LE(std::abs(dxdt[layout_.theta(j)] - bearing_rate),
                1e-12 * std::max(1.0, std::abs(bearing_rate)) + 2 * off * p_dot.norm() / d.norm());
    }
  }

  const std::vector<double>& speed() const { return speed_; }
  const std::vector<double>& turn() const { return turn_; }
  const std::vector<bool>& reached() const { return reached_; }
  std::size_t evaluations() const { return evaluations_; }

 private:
  const LyapunovFunction& L_;
  const Scenario& s_;
  StateLayout layout_;
  ClosedLoopSystem* system_;
  std::vector<double> speed_;
  std::vector<double> turn_;
  std::vector<bool> reached_;
  std::size_t evaluations_ = 0;
};

// Seeded random mixed teams integrated by RK4 (h = 0.01, 40 s) with every stage checked
// (CheckedLoop), and at every step: L non-increasing (to the RunMonitor's 1e-12 of max(1, L)),
// its difference quotient against L̇ (2e-3 of max |L̇|, as for the recorded rows), the
// CCL kept (RK4 integrates θ: its error, < 1e-6 m as for the random teams above). The run of
// Simulate reports the same commanded peaks as the checked loop saw, within the limits.
TEST_F(SimulatorTest, MixedTeamsWithBindingLimitsKeepLimitsLyapunovAndCcl) {
  namespace odeint = boost::numeric::odeint;
  testing::Random rng(402);
  int binding_robots = 0;
  int unicycles = 0;
  double worst_quotient = 0.0;
  double worst_ccl = 0.0;
  for (int n = 0; n < 12; ++n) {
    const Scenario s = MixedTeam(rng);
    const LyapunovFunction L(s);
    const StateLayout layout(s);
    ClosedLoopSystem system(L);
    CheckedLoop loop(L, &system);
    odeint::runge_kutta4<StateVector> stepper;
    StateVector x = InitialState(s);
    std::vector<double> L_of_step;
    std::vector<double> L_dot_of_step;
    double max_L_dot = 0.0;
    std::vector<Vec2> z;
    const double h = s.integration.step_s;
    const std::size_t steps = FixedStepCount(s.integration);
    for (std::size_t k = 0; k <= steps; ++k) {
      StateVector dxdt;
      double value = 0.0;
      double L_dot = 0.0;
      system.Evaluate(x, &dxdt, &value, &L_dot);
      L_of_step.push_back(value);
      L_dot_of_step.push_back(L_dot);
      max_L_dot = std::max(max_L_dot, std::abs(L_dot));
      RobotPositions(s, x, &z);
      const InstantMeasures m = Measure(L, z);
      for (double d : m.ccl_deviation) worst_ccl = std::max(worst_ccl, d);
      if (k == steps) break;
      stepper.do_step(std::ref(loop), x, FixedStepTime(s.integration, k), h);
      if (::testing::Test::HasFatalFailure()) return;
    }
    for (std::size_t k = 1; k < L_of_step.size(); ++k) {
      EXPECT_LE(L_of_step[k] - L_of_step[k - 1], 1e-12 * std::max(1.0, L_of_step[k - 1]))
          << "scenario " << n << " step " << k;
    }
    // The difference quotient over [t_k, t_{k+1}] is the mean of L̇ there (mean value theorem,
    // up to RK4's error): within the range of L̇ at the two ends, to 2e-3 of max |L̇| for the
    // variation between grid points. Where the limits of a quickly turning unicycle change on the
    // scale of h, L̇(t_k) alone is not a good estimate of that mean, but the range is.
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < L_of_step.size(); ++k) {
      const double quotient = (L_of_step[k + 1] - L_of_step[k]) / h;
      const double lo = std::min(L_dot_of_step[k], L_dot_of_step[k + 1]);
      const double hi = std::max(L_dot_of_step[k], L_dot_of_step[k + 1]);
      const double outside = std::max({0.0, lo - quotient, quotient - hi});
      worst = std::max(worst, outside);
    }
    EXPECT_LE(worst, 2e-3 * max_L_dot) << "scenario " << n;
    worst_quotient = std::max(worst_quotient, worst / max_L_dot);

    SimulationHooks hooks;
    hooks.record = false;
    const SimulationResult r = Simulate(s, hooks);
    ASSERT_EQ(r.summary.commanded_peak.size(), Idx(s.num_robots()));
    for (int i = 0; i < s.num_robots(); ++i) {
      const CommandedPeak& peak = r.summary.commanded_peak[Idx(i)];
      EXPECT_NEAR(peak.speed, loop.speed()[Idx(i)], 1e-12 * std::max(1.0, peak.speed));
      if (layout.is_unicycle(i)) {
        ++unicycles;
        ASSERT_TRUE(peak.turn_rate.has_value());
        EXPECT_NEAR(*peak.turn_rate, loop.turn()[Idx(i)], 1e-12 * std::max(1.0, *peak.turn_rate));
      } else {
        EXPECT_FALSE(peak.turn_rate.has_value());
      }
      const RobotBody body = BodyOf(s, i);
      if (body.max_speed) {
        EXPECT_LE(peak.speed, *body.max_speed * (1 + 1e-9));
      }
      if (loop.reached()[Idx(i)]) ++binding_robots;
    }
    EXPECT_LT(r.summary.max_ccl_deviation, 1e-6) << "scenario " << n;
    EXPECT_FALSE(r.left_domain) << r.stop_reason;
  }
  EXPECT_GT(binding_robots, 12);  // limits bind for a good share of the robots
  EXPECT_GT(unicycles, 8);
  std::printf(
      "mixed teams: %d robot limits reached, %d unicycles; |difference quotient - L_dot| <= "
      "%.3g of max |L_dot| outside the range of L_dot; max CCL deviation %.3g m\n",
      binding_robots, unicycles, worst_quotient, worst_ccl);
}

}  // namespace
}  // namespace mocam::core
