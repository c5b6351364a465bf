// The measures of a run (common/core/measures.h, docs/MATH.md D) on hand-computed cases.

#include "common/core/measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/paper_scenarios.h"

namespace mocam::core {
namespace {

// Tolerance of hand-computed distances: a few ulps of the 10–30 m involved.
constexpr double kTol = 1e-13;

TEST(CclDeviationTest, HandComputedCases) {
  // Line through (0, 0) and (1, 0) is the x axis: the distance of (3, 4) is 4.
  EXPECT_NEAR(CclDeviation({0, 0}, {1, 0}, {3, 4}), 4.0, kTol);
  // Line y = x through (1, 1) and (2, 2): (1, 2) is 1/√2 away.
  EXPECT_NEAR(CclDeviation({1, 1}, {2, 2}, {1, 2}), 1.0 / std::sqrt(2.0), kTol);
  // On the line: beyond p, between f and p, and behind f (a line, not a ray).
  EXPECT_NEAR(CclDeviation({0, 0}, {2, 1}, {4, 2}), 0.0, kTol);
  EXPECT_NEAR(CclDeviation({0, 0}, {2, 1}, {1, 0.5}), 0.0, kTol);
  EXPECT_NEAR(CclDeviation({0, 0}, {2, 1}, {-2, -1}), 0.0, kTol);
  // Either side of the line gives the same (unsigned) distance.
  EXPECT_NEAR(CclDeviation({0, 0}, {1, 0}, {3, -4}), 4.0, kTol);
  // p = f: no line; the distance from f is returned, |(4, 5) − (1, 1)| = 5.
  EXPECT_NEAR(CclDeviation({1, 1}, {1, 1}, {4, 5}), 5.0, kTol);
  // A rotated, shifted frame: q = f + 4 e(0.3) + 2.5 e⊥(0.3) is 2.5 from the line along e(0.3).
  const Vec2 f(10.0, -3.0);
  const Vec2 p = f + 7.0 * UnitVector(0.3);
  const Vec2 q = f + 4.0 * UnitVector(0.3) + 2.5 * UnitNormal(0.3);
  EXPECT_NEAR(CclDeviation(f, p, q), 2.5, kTol);
  // The paper's scenario 1 start: q = (10, 0) on the line from (0, 0) to (25, 0).
  EXPECT_EQ(CclDeviation({0, 0}, {25, 0}, {10, 0}), 0.0);
}

// docs/MATH.md G: the distance of q from the line through p with direction d.
TEST(DirectionDeviationTest, HandComputedCases) {
  // The line through p = (1, 2) along the x axis: (5, −1) is 3 away.
  EXPECT_NEAR(DirectionDeviation({1, 0}, {1, 2}, {5, -1}), 3.0, kTol);
  // On the line, behind or beyond p: 0.
  const Vec2 d = UnitVector(0.7);
  const Vec2 p(-4.0, 9.0);
  EXPECT_EQ(DirectionDeviation(d, p, p - 3.0 * d), 0.0);
  EXPECT_NEAR(DirectionDeviation(d, p, p + 2.0 * d), 0.0, kTol);
  // 1.5 to the side, either side.
  EXPECT_NEAR(DirectionDeviation(d, p, p - 3.0 * d + 1.5 * UnitNormal(0.7)), 1.5, kTol);
  EXPECT_NEAR(DirectionDeviation(d, p, p - 3.0 * d - 1.5 * UnitNormal(0.7)), 1.5, kTol);
  // Measure uses it for a shadower at infinity, whatever its (unread) focal point.
  Scenario s;
  s.shadowees.resize(1);
  s.shadowees[0].initial_position = {0, 0};
  Shadower h;
  h.chases = 0;
  h.focal_direction = Vec2(0, 1);
  h.focal_point = {5, 5};
  s.shadowers.push_back(h);
  const LyapunovFunction L(s);
  const InstantMeasures m = Measure(L, {{0, 0}, {0.25, -2.0}});
  EXPECT_NEAR(m.ccl_deviation[0], 0.25, kTol);
  EXPECT_NEAR(m.capture_distance[0], std::hypot(0.25, 2.0), kTol);
}

// Two shadowees and two shadowers, one obstacle, safety radii; every expected value by hand.
Scenario HandScenario() {
  Scenario s;
  Shadowee a;  // robot 0
  a.target = {0, 0};
  a.target_radius = 0.5;
  a.safety_radius = 0.2;
  Shadowee b;  // robot 1
  b.target = {20, 0};
  b.target_radius = 1.0;
  Shadower c;  // robot 2, chases a
  c.focal_point = {0, -10};
  c.chases = 0;
  c.safety_radius = 0.1;
  Shadower d;  // robot 3, chases b
  d.focal_point = {20, -10};
  d.chases = 1;
  s.shadowees = {a, b};
  s.shadowers = {c, d};
  s.obstacles = {{"rock", {10, 0}, 2.0}};
  s.eta = 1.0;
  s.capture_radius = 0.5;
  return s;
}

TEST(MeasureTest, InstantMeasuresByHand) {
  const Scenario s = HandScenario();
  const LyapunovFunction L(s);
  // a at (0.3, 0.3), b at (23, 4), c at (0, −2), d at (20, −6).
  const std::vector<Vec2> z{{0.3, 0.3}, {23, 4}, {0, -2}, {20, -6}};
  const InstantMeasures m = Measure(L, z);
  ASSERT_EQ(m.target_distance.size(), 2u);
  EXPECT_NEAR(m.target_distance[0], std::sqrt(0.18), kTol);  // |(0.3, 0.3)| ≤ 0.5: arrived
  EXPECT_NEAR(m.target_distance[1], 5.0, kTol);              // |(3, 4)| > 1: not arrived
  EXPECT_FALSE(m.all_arrived);
  ASSERT_EQ(m.capture_distance.size(), 2u);
  EXPECT_NEAR(m.capture_distance[0], std::sqrt(0.09 + 5.29), kTol);  // |(−0.3, −2.3)|
  EXPECT_NEAR(m.capture_distance[1], std::sqrt(9.0 + 100.0), kTol);  // |(−3, −10)|
  EXPECT_FALSE(m.all_captured);
  EXPECT_FALSE(m.converged());
  // c: line from (0, −10) along (0.3, 10.3), q − f = (0, 8): |0.3·8 − 10.3·0| / √(0.09 + 106.09).
  EXPECT_NEAR(m.ccl_deviation[0], 2.4 / std::sqrt(106.18), kTol);
  // d: line from (20, −10) along (3, 14), q − f = (0, 4): 12 / √205.
  EXPECT_NEAR(m.ccl_deviation[1], 12.0 / std::sqrt(205.0), kTol);
  // Obstacle (10, 0), radius 2, minus each robot's safety radius.
  EXPECT_NEAR(m.obstacle_clearance[0], std::sqrt(9.7 * 9.7 + 0.09) - 2.0 - 0.2, kTol);
  EXPECT_NEAR(m.obstacle_clearance[1], std::sqrt(185.0) - 2.0, kTol);
  EXPECT_NEAR(m.obstacle_clearance[2], std::sqrt(104.0) - 2.0 - 0.1, kTol);
  EXPECT_NEAR(m.obstacle_clearance[3], std::sqrt(136.0) - 2.0, kTol);
  // Avoiding pairs (0,1) (0,3) (1,2) (2,3); (0,2), (1,3) are shadower-and-own-shadowee.
  // |c − d| − 0.1 = √416 − 0.1 ≈ 20.30 is the smallest ((0,3): √427.78 − 0.2 ≈ 20.48).
  EXPECT_NEAR(m.robot_clearance, std::sqrt(416.0) - 0.1, kTol);

  // Converged: both shadowees inside their disks, both shadowers within 0.5 m of theirs.
  const InstantMeasures done = Measure(L, {{0.1, 0.0}, {20.5, 0.5}, {0.1, -0.3}, {20.5, 0.1}});
  EXPECT_TRUE(done.all_arrived);
  EXPECT_TRUE(done.all_captured);
  EXPECT_TRUE(done.converged());
}

TEST(MeasureTest, NoObstaclesNoPairsGiveInfiniteClearance) {
  const Scenario s = testing::PaperScenario1();
  const LyapunovFunction L(s);
  const InstantMeasures m = Measure(L, {{25, 0}, {10, 0}});
  EXPECT_TRUE(std::isinf(m.obstacle_clearance[0]));
  EXPECT_TRUE(std::isinf(m.robot_clearance));
}

// RunMonitor over a hand-made sequence of the paper's scenario 1 geometry (target (20, 25),
// radius 0.5, f = (0, 0), capture radius 0.5) plus an obstacle at (10, 10), radius 1.
TEST(RunMonitorTest, HandMadeSequence) {
  Scenario s = testing::PaperScenario1();
  s.obstacles = {{"rock", {10, 10}, 1.0}};
  const LyapunovFunction L(s);
  RunMonitor monitor(L, 1e-12);
  struct Instant {
    double t;
    Vec2 p, q;
    double L;
  };
  const std::vector<Instant> run{
      {0.0, {25, 0}, {10, 0}, 100.0},
      {1.0, {21, 20}, {15, 14}, 50.0},
      {2.0, {20.3, 25}, {20, 24.2}, 10.0},  // arrives: |p − τ| = 0.3; |q − p| = √0.73
      {3.0, {20, 25.1}, {20, 24.8}, 10.0 + 5e-12},  // captured: 0.3; L rises within 1e-12·L
      {4.0, {20, 25.8}, {20, 25.6}, 12.0},          // leaves the disk (0.8); L rises by 2
      {5.0, {20, 25}, {20, 25.1}, 1.0},             // back in, captured: converged
  };
  std::vector<bool> converged;
  for (const Instant& i : run) converged.push_back(monitor.Add(i.t, {i.p, i.q}, i.L).converged());
  EXPECT_EQ(converged, (std::vector<bool>{false, false, false, true, false, true}));

  const RunSummary& sum = monitor.summary();
  EXPECT_EQ(sum.instants, 6u);
  EXPECT_EQ(sum.t_end, 5.0);
  EXPECT_EQ(sum.final_L, 1.0);
  EXPECT_TRUE(sum.converged);
  ASSERT_EQ(sum.arrival_time.size(), 1u);
  ASSERT_EQ(sum.capture_time.size(), 1u);
  ASSERT_TRUE(sum.arrival_time[0].has_value());
  ASSERT_TRUE(sum.capture_time[0].has_value());
  EXPECT_EQ(*sum.arrival_time[0], 2.0);  // the first instant inside, kept after leaving at t = 4
  EXPECT_EQ(*sum.capture_time[0], 3.0);
  EXPECT_FALSE(sum.L_monotone);  // the rise of 2 at t = 4 (the 5e-12 at t = 3 is allowed)
  EXPECT_EQ(sum.L_monotone_tolerance, 1e-12);
  EXPECT_EQ(sum.max_L_increase, 12.0 - (10.0 + 5e-12));
  // CCL deviation |p × q| / |p| (f = 0): 0, 6/29, 8.74/√1037.09, 6/√1030.01, 4/√1065.64, 2/√1025;
  // the largest at t = 2: |20.3·24.2 − 25·20| / |(20.3, 25)|.
  EXPECT_NEAR(sum.max_ccl_deviation, 8.74 / std::sqrt(1037.09), kTol);
  // Closest approach to the obstacle: q = (15, 14) at t = 1, √41 − 1.
  ASSERT_TRUE(sum.min_obstacle_clearance.has_value());
  EXPECT_NEAR(*sum.min_obstacle_clearance, std::sqrt(41.0) - 1.0, kTol);
  EXPECT_FALSE(sum.min_robot_clearance.has_value());  // one of each: no avoiding pair
}

TEST(RunMonitorTest, NeverArrivedNeverCaptured) {
  const Scenario s = testing::PaperScenario1();
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  monitor.Add(0.0, {{25, 0}, {10, 0}}, 3.0);
  monitor.Add(0.5, {{24, 1}, {11, 0.5}}, 2.0);
  const RunSummary& sum = monitor.summary();
  EXPECT_FALSE(sum.arrival_time[0].has_value());
  EXPECT_FALSE(sum.capture_time[0].has_value());
  EXPECT_FALSE(sum.converged);
  EXPECT_TRUE(sum.L_monotone);
  EXPECT_FALSE(sum.min_obstacle_clearance.has_value());
}

// An observed shadowee moves on its own: capture alone is convergence, its arrival is still
// measured, and L_monotone is no verdict.
TEST(RunMonitorTest, ObservedShadoweeConvergesOnCaptureAlone) {
  Scenario s = testing::PaperScenario1();
  s.shadowees[0].observed = true;
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  EXPECT_FALSE(monitor.Add(0.0, {{25, 0}, {10, 0}}, 3.0).converged());
  EXPECT_TRUE(monitor.Add(1.0, {{5, 5}, {5, 5.2}}, 9.0).converged());  // far from τ, captured
  const RunSummary& sum = monitor.summary();
  EXPECT_TRUE(sum.converged);
  EXPECT_FALSE(sum.arrival_time[0].has_value());
  EXPECT_EQ(sum.capture_time[0], 1.0);
  EXPECT_FALSE(sum.L_expected_monotone);
  EXPECT_FALSE(sum.L_monotone);  // measured all the same
  // q = (5, 5.2) off the line through f = 0 and p = (5, 5): |5·5.2 − 5·5| / √50.
  ASSERT_EQ(sum.shadower_max_ccl_deviation.size(), 1u);
  EXPECT_NEAR(sum.shadower_max_ccl_deviation[0], 1.0 / std::sqrt(50.0), kTol);
  EXPECT_EQ(sum.shadower_max_ccl_deviation[0], sum.max_ccl_deviation);

  s.shadowees[0].observed = false;
  const LyapunovFunction commanded(s);
  RunMonitor other(commanded);
  other.Add(0.0, {{5, 5}, {5, 5.2}}, 9.0);
  EXPECT_FALSE(other.summary().converged);  // a commanded shadowee must arrive
  EXPECT_TRUE(other.summary().L_expected_monotone);
}

TEST(RunMonitorTest, RobotClearanceOverTheRun) {
  const Scenario s = HandScenario();
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  monitor.Add(0.0, {{0.3, 0.3}, {23, 4}, {0, -2}, {20, -6}}, 5.0);
  // c at (19, −6): |c − d| − 0.1 = 0.9 is now the closest pair.
  monitor.Add(1.0, {{0.3, 0.3}, {23, 4}, {19, -6}, {20, -6}}, 4.0);
  monitor.Add(2.0, {{0.3, 0.3}, {23, 4}, {0, -2}, {20, -6}}, 3.0);
  ASSERT_TRUE(monitor.summary().min_robot_clearance.has_value());
  EXPECT_NEAR(*monitor.summary().min_robot_clearance, 0.9, kTol);
  ASSERT_TRUE(monitor.summary().min_obstacle_clearance.has_value());
  // The obstacle (10, 0) r 2: c at (19, −6) is √117 − 2.1 away; a at (0.3, 0.3) √94.18 − 2.2.
  EXPECT_NEAR(*monitor.summary().min_obstacle_clearance, std::sqrt(94.18) - 2.2, kTol);
}

// The paper's prey holonomic, its hunter a unicycle with ℓ = 0.5 m (docs/MATH.md F): the prey's
// peak is its largest |ż|, the hunter's its largest |v| = |ż · e(ψ)| and |ω| = |ż · e⊥(ψ)| / ℓ,
// each over the instants fed; Add of a whole row and AddClosedLoop agree with Add per robot.
TEST(CommandedPeakMonitorTest, HandComputedPeaks) {
  Scenario s = testing::PaperScenario1();
  s.shadowers[0].kinematics = Kinematics::kUnicycle;
  s.shadowers[0].unicycle.look_ahead = 0.5;
  CommandedPeakMonitor monitor(s);
  monitor.Add(0, {3.0, 4.0}, 0.0);
  monitor.Add(0, {1.0, 0.0}, 0.0);
  monitor.Add(1, {0.0, 2.0}, M_PI / 2);   // straight ahead at 2 m/s
  monitor.Add(1, {-1.5, 0.5}, M_PI / 2);  // v = 0.5, ω = 1.5 / 0.5 = 3
  std::vector<CommandedPeak> peaks = monitor.peaks();
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].speed, 5.0, kTol);
  EXPECT_FALSE(peaks[0].turn_rate.has_value());
  EXPECT_NEAR(peaks[1].speed, 2.0, kTol);
  ASSERT_TRUE(peaks[1].turn_rate.has_value());
  EXPECT_NEAR(*peaks[1].turn_rate, 3.0, kTol);

  CommandedPeakMonitor rows(s);
  rows.Add({{3.0, 4.0}, {0.0, 2.0}}, {0.0, M_PI / 2});
  rows.Add({{1.0, 0.0}, {-1.5, 0.5}}, {123.0, M_PI / 2});  // a holonomic robot's heading unread
  peaks = rows.peaks();
  EXPECT_NEAR(peaks[0].speed, 5.0, kTol);
  EXPECT_NEAR(peaks[1].speed, 2.0, kTol);
  EXPECT_NEAR(*peaks[1].turn_rate, 3.0, kTol);

  // x = (x, y, r, θ, ψ): the hunter at θ = π/2, ψ = 0, moving ṙ = 1 (along e(θ) = (0, 1)) and
  // r θ̇ = 10 · 0.2 = 2 (along e⊥(θ) = (−1, 0)): ż = (−2, 1), v = −2, ω = 1 / 0.5 = 2. The prey's
  // speed is |(0.6, 0.8)| = 1.
  CommandedPeakMonitor loop(s);
  loop.AddClosedLoop({25.0, 0.0, 10.0, M_PI / 2, 0.0}, {0.6, 0.8, 1.0, 0.2, 2.0});
  peaks = loop.peaks();
  EXPECT_NEAR(peaks[0].speed, 1.0, kTol);
  EXPECT_NEAR(peaks[1].speed, 2.0, kTol);
  EXPECT_NEAR(*peaks[1].turn_rate, 2.0, kTol);

  // A holonomic hunter: |q̇|² = ṙ² + (r θ̇)².
  CommandedPeakMonitor holonomic(testing::PaperScenario1());
  holonomic.AddClosedLoop({25.0, 0.0, 10.0, 0.3}, {0.0, 0.0, 3.0, 0.4});
  EXPECT_NEAR(holonomic.peaks()[1].speed, 5.0, kTol);
  EXPECT_EQ(holonomic.peaks()[0].speed, 0.0);
}

}  // namespace
}  // namespace mocam::core
