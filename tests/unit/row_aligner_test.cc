// Real-time recording: rows at common instants from samples the robots take at instants of their
// own, interpolated, never extrapolated; late samples still make their row; a robot gone (or
// whose samples are too far apart) is missing from the row instead of guessed.

#include "common/runtime/row_aligner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/core/speed_limits.h"
#include "common/runtime/plant.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Paper scenario 1: robot 0 is the shadowee (x at state 0, 1), robot 1 the shadower (r, θ at 2, 3).
const core::Scenario& Paper1() {
  static const core::Scenario s = testing::PaperScenario1();
  return s;
}

// A shadowee moving with constant velocity v from p0, sampled at t.
RobotSample Shadowee(double t, Vec2 p0 = {1.0, 2.0}, Vec2 v = {0.5, -0.25}) {
  RobotSample s;
  s.robot = 0;
  s.t_s = t;
  s.position = p0 + v * t;
  s.velocity = v;
  s.input = v;
  return s;
}

// A shadower whose r and θ change linearly in time.
RobotSample Shadower(double t, double r0 = 10.0, double rdot = -0.1, double theta0 = 0.3,
                     double thetadot = 0.05) {
  RobotSample s;
  s.robot = 1;
  s.t_s = t;
  s.r = r0 + rdot * t;
  s.theta = theta0 + thetadot * t;
  s.position = {s.r * std::cos(s.theta), s.r * std::sin(s.theta)};
  return s;
}

TEST(RowAligner, RejectsBadParameters) {
  EXPECT_THROW(RowAligner(Paper1(), 0.0, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(RowAligner(Paper1(), 0.1, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(RowAligner(Paper1(), 0.1, 0.5, 0.2), std::invalid_argument);
  EXPECT_THROW(RowAligner(Paper1(), NAN, 0.5, 1.0), std::invalid_argument);
}

TEST(RowAligner, InterpolatesLinearMotionExactlyAtTheGridFromSamplesOutOfPhase) {
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  // Robot 0 samples every 0.03 s from 0.01, robot 1 every 0.07 s from 0.02 (seeded jitter).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  double t0 = 0.01;
  double t1 = 0.02;
  int rows = 0;
  while (t0 < 2.0 || t1 < 2.0) {
    if (t0 <= t1) {
      EXPECT_TRUE(a.Add(Shadowee(t0)));
      t0 += 0.03 + jitter(rng);
    } else {
      EXPECT_TRUE(a.Add(Shadower(t1)));
      t1 += 0.07 + jitter(rng);
    }
    while (const auto row = a.Next()) {
      ASSERT_TRUE(row->complete()) << row->t_s;
      // The first grid instant at which both have a sample at or before it is 0.1.
      EXPECT_NEAR(row->t_s, 0.1 * (rows + 1), 1e-12);
      const RobotSample p = Shadowee(row->t_s);
      const RobotSample q = Shadower(row->t_s);
      EXPECT_NEAR(row->x[0], p.position.x(), 1e-12);
      EXPECT_NEAR(row->x[1], p.position.y(), 1e-12);
      EXPECT_NEAR(row->x[2], q.r, 1e-12);
      EXPECT_NEAR(row->x[3], q.theta, 1e-12);
      EXPECT_NEAR(row->velocity[0].x(), 0.5, 0.0);
      ++rows;
    }
  }
  EXPECT_GE(rows, 18);
  // Every grid instant before the frontier was handed out; none after it.
  ASSERT_TRUE(a.frontier());
  EXPECT_LE(*a.last_row_t(), *a.frontier());
  EXPECT_GT(*a.last_row_t() + 0.1, *a.frontier());
}

TEST(RowAligner, ARowWaitsForEveryRobotThenTakesLateSamples) {
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  for (int i = 0; i <= 27; ++i) a.Add(Shadowee(0.02 * i));
  a.Add(Shadower(0.0));
  a.Add(Shadower(0.05));
  // The shadower has reached 0.05 only: row 0 exists, row 0.1 waits.
  auto row = a.Next();
  ASSERT_TRUE(row);
  EXPECT_EQ(row->t_s, 0.0);
  EXPECT_FALSE(a.Next());
  // Its later samples arrive late (a reliable repair): the rows come, exact, not skipped.
  for (int i = 2; i <= 9; ++i) a.Add(Shadower(0.05 * i));
  int rows = 0;
  while ((row = a.Next())) {
    ASSERT_TRUE(row->complete());
    EXPECT_NEAR(row->x[2], Shadower(row->t_s).r, 1e-12);
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // 0.1 .. 0.4
}

TEST(RowAligner, ARobotWithSamplesTooFarApartIsMissingFromThoseRows) {
  RowAligner a(Paper1(), 0.1, 0.15, 1.0);
  for (int i = 0; i <= 41; ++i) a.Add(Shadowee(0.05 * i));
  // The shadower is silent from 0.5 to 1.25 (killed and restarted, a cut link).
  for (int i = 0; i <= 10; ++i) a.Add(Shadower(0.05 * i));
  for (int i = 25; i <= 41; ++i) a.Add(Shadower(0.05 * i));
  std::vector<double> gaps;
  int complete = 0;
  while (const auto row = a.Next()) {
    if (row->complete()) {
      ++complete;
    } else {
      EXPECT_EQ(row->missing, std::vector<int>{1});
      gaps.push_back(row->t_s);
    }
  }
  ASSERT_EQ(gaps.size(), 7u);  // 0.6 .. 1.2
  EXPECT_NEAR(gaps.front(), 0.6, 1e-12);
  EXPECT_NEAR(gaps.back(), 1.2, 1e-12);
  EXPECT_EQ(complete, 21 - 7);  // rows 0 .. 2.0
}

TEST(RowAligner, ARobotGoneForGoodHoldsRowsUpOnlyForTheWait) {
  RowAligner a(Paper1(), 0.1, 0.15, 0.5);
  for (int i = 0; i <= 7; ++i) a.Add(Shadower(0.05 * i));  // to 0.35
  for (int i = 0; i <= 19; ++i) a.Add(Shadowee(0.05 * i));
  std::vector<double> times;
  std::vector<bool> complete;
  while (const auto row = a.Next()) {
    times.push_back(row->t_s);
    complete.push_back(row->complete());
  }
  // The shadowee reached 0.95: rows up to 0.95 − 0.5 are handed out, those after 0.35 without
  // the shadower.
  ASSERT_EQ(times.size(), 5u);
  EXPECT_TRUE(complete[3]);
  EXPECT_FALSE(complete[4]);
  EXPECT_EQ(a.Lagging(), std::vector<int>{1});
  // The end: no last row, the frontier (0.35) has gone by.
  EXPECT_FALSE(a.Last());
}

TEST(RowAligner, LastRowIsAtTheFrontier) {
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  for (int i = 0; i <= 15; ++i) a.Add(Shadowee(0.03 * i));
  for (int i = 0; i <= 5; ++i) a.Add(Shadower(0.07 * i));  // newest 0.35
  while (a.Next()) {
  }
  EXPECT_NEAR(*a.last_row_t(), 0.3, 1e-12);
  const auto last = a.Last();
  ASSERT_TRUE(last);
  ASSERT_TRUE(last->complete());
  EXPECT_NEAR(last->t_s, 0.35, 1e-12);
  EXPECT_NEAR(last->x[2], Shadower(0.35).r, 1e-12);
  EXPECT_NEAR(last->x[0], Shadowee(0.35).position.x(), 1e-12);
  EXPECT_FALSE(a.Last());  // once
  EXPECT_TRUE(a.Lagging().empty());
}

TEST(RowAligner, EndsAtTheGivenTimeWhenTheSamplesReachIt) {
  // The coordinator ended the run on its row at 0.3 (as the grid computes it) and said so;
  // samples go on past it.
  const double t_end = 3 * 0.1;
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  for (int i = 0; i <= 15; ++i) a.Add(Shadowee(0.03 * i));  // to 0.45
  for (int i = 0; i <= 6; ++i) a.Add(Shadower(0.07 * i));   // to 0.42
  std::vector<double> times;
  while (const auto row = a.Next(t_end)) times.push_back(row->t_s);
  ASSERT_EQ(times.size(), 4u);  // 0 .. 0.3, not 0.4
  EXPECT_FALSE(a.Last(t_end));  // 0.3 was a grid row already
  RowAligner b(Paper1(), 0.1, 0.2, 1.0);
  for (int i = 0; i <= 15; ++i) b.Add(Shadowee(0.03 * i));
  for (int i = 0; i <= 6; ++i) b.Add(Shadower(0.07 * i));
  while (b.Next(0.37)) {
  }
  const auto last = b.Last(0.37);
  ASSERT_TRUE(last);
  EXPECT_EQ(last->t_s, 0.37);
  EXPECT_NEAR(last->x[2], Shadower(0.37).r, 1e-12);
  EXPECT_NEAR(last->x[1], Shadowee(0.37).position.y(), 1e-12);
}

TEST(RowAligner, IgnoresReplaysAndUnknownRobots) {
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  EXPECT_TRUE(a.Add(Shadowee(0.2)));
  EXPECT_FALSE(a.Add(Shadowee(0.2)));
  EXPECT_FALSE(a.Add(Shadowee(0.1)));
  RobotSample unknown = Shadowee(0.3);
  unknown.robot = 2;
  EXPECT_FALSE(a.Add(unknown));
  unknown.robot = -1;
  EXPECT_FALSE(a.Add(unknown));
  EXPECT_FALSE(a.frontier());  // the shadower has none yet
  EXPECT_FALSE(a.Next());
}

TEST(RowAligner, ShadowerAngleIsInterpolatedTheShortWayAcrossPi) {
  RowAligner a(Paper1(), 0.1, 0.2, 1.0);
  a.Add(Shadowee(0.0));
  a.Add(Shadowee(0.2));
  RobotSample q0 = Shadower(0.0);
  q0.theta = kPi - 0.1;
  RobotSample q1 = Shadower(0.2);
  q1.theta = -kPi + 0.1;  // 0.2 rad further on, past π
  a.Add(q0);
  a.Add(q1);
  auto row = a.Next();
  ASSERT_TRUE(row);
  row = a.Next();
  ASSERT_TRUE(row);
  EXPECT_NEAR(row->t_s, 0.1, 1e-12);
  EXPECT_NEAR(std::remainder(row->x[3] - kPi, 2 * kPi), 0.0, 1e-12);
}

// A differential-drive shadowee (docs/MATH.md F) sampled at its period starts, as a real-time
// agent publishes it: its heading is interpolated exactly (its turn rate is held over a
// period), the short way across ±π, and its velocity at a row turns with it, so that the row's
// forward speed and turn rate are the commanded ones.
TEST(RowAligner, UnicycleHeadingAndVelocityFollowTheHeldCommand) {
  core::Scenario s = testing::PaperScenario1();
  s.shadowees[0].kinematics = core::Kinematics::kUnicycle;
  s.shadowees[0].unicycle.look_ahead = 0.2;
  const core::StateLayout layout(s);
  ASSERT_TRUE(layout.is_unicycle(0));
  RowAligner a(s, 0.1, 0.5, 1.0);
  SimulatedUnicycle plant({1.0, 2.0}, kPi - 0.05, 0.2);
  const double dt = 0.3;  // rows at 0.1, 0.2 fall inside the first period
  const Vec2 u(-0.4, -0.3);
  const core::UnicycleCommand c = core::UnicycleCommandFor(u, plant.Heading(), 0.2);
  ASSERT_GT(c.omega * dt, 0.05);  // the heading crosses π within the period
  for (int n = 0; n <= 1; ++n) {
    RobotSample sample;
    sample.robot = 0;
    sample.t_s = n * dt;
    sample.position = plant.Position();
    sample.heading = plant.Heading();
    sample.velocity = u;
    a.Add(sample);
    plant.Command(u, dt);
  }
  a.Add(Shadower(0.0));
  a.Add(Shadower(0.3));
  for (double t : {0.0, 0.1, 0.2}) {
    const auto row = a.Next();
    ASSERT_TRUE(row);
    ASSERT_NEAR(row->t_s, t, 1e-12);
    const double psi = row->x[layout.heading(0)];
    EXPECT_NEAR(std::remainder(psi - (kPi - 0.05 + c.omega * t), 2 * kPi), 0.0, 1e-12) << t;
    const core::UnicycleCommand at_row = core::UnicycleCommandFor(row->velocity[0], psi, 0.2);
    EXPECT_NEAR(at_row.v, c.v, 1e-12) << t;
    EXPECT_NEAR(at_row.omega, c.omega, 1e-12) << t;
  }
}

}  // namespace
}  // namespace mocam::runtime
