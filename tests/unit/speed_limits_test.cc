// Properties of the speed limits (common/core/speed_limits.h, docs/MATH.md E, F): the gauge of
// each kind of limit, and the scales of a shadowee and of a shadower are within the limits,
// maximal, and behave monotonically, at many seeded random cases; the unicycle command
// reproduces the control point's velocity.

#include "common/core/speed_limits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/support/random_scenarios.h"

namespace mocam::core {
namespace {

using testing::Random;

// Rounding of a few operations on numbers of order 1, relative.
constexpr double kWithin = 1e-12;
// How much larger than a maximal scale must leave the limits.
constexpr double kLarger = 1e-9;

// Random limits: a disk, or a rectangle at a random heading with either side possibly absent;
// now and then no limit at all.
VelocityLimits RandomLimits(Random& rng) {
  VelocityLimits l;
  if (rng.Bernoulli(0.1)) return l;
  l.unicycle = rng.Bernoulli(0.5);
  if (!l.unicycle || rng.Bernoulli(0.85)) l.max_speed = rng.Uniform(0.1, 3.0);
  if (l.unicycle) {
    l.heading = rng.Angle();
    if (rng.Bernoulli(0.85)) l.max_lateral_speed = rng.Uniform(0.05, 2.0);
  }
  return l;
}

Vec2 RandomVelocity(Random& rng) {
  // Magnitudes from 1e-3 to 1e2 m/s, so that limits bind sometimes and not other times.
  return std::pow(10.0, rng.Uniform(-3.0, 2.0)) * UnitVector(rng.Angle());
}

TEST(SpeedLimitsTest, GaugeOfADiskAndOfARectangle) {
  VelocityLimits disk;
  EXPECT_EQ(disk.Gauge({3.0, 4.0}), 0.0);  // no limit
  disk.max_speed = 2.0;
  EXPECT_DOUBLE_EQ(disk.Gauge({3.0, 4.0}), 2.5);

  VelocityLimits rect;
  rect.unicycle = true;
  rect.heading = M_PI / 2;  // e(ψ) = (0, 1), e⊥(ψ) = (−1, 0)
  rect.max_speed = 2.0;
  rect.max_lateral_speed = 0.5;
  EXPECT_NEAR(rect.Gauge({0.0, 1.0}), 0.5, 1e-15);   // forward: |v| / v_max
  EXPECT_NEAR(rect.Gauge({0.25, 0.0}), 0.5, 1e-15);  // lateral: |u · e⊥| / ℓ ω_max
  EXPECT_NEAR(rect.Gauge({-1.0, -1.0}), 2.0, 1e-15);
  rect.max_lateral_speed.reset();
  EXPECT_NEAR(rect.Gauge({5.0, 0.0}), 0.0, 1e-15);  // sideways is free without a turn limit
}

TEST(SpeedLimitsTest, GaugeIsHomogeneousSymmetricAndSubadditive) {
  Random rng(0x5111);
  for (int n = 0; n < 20000; ++n) {
    const VelocityLimits l = RandomLimits(rng);
    const Vec2 u = RandomVelocity(rng);
    const Vec2 w = RandomVelocity(rng);
    const double c = rng.Uniform(0.0, 10.0);
    const double g = l.Gauge(u);
    EXPECT_GE(g, 0.0);
    EXPECT_NEAR(l.Gauge(c * u), c * g, kWithin * c * g + 1e-300);
    EXPECT_NEAR(l.Gauge(-u), g, kWithin * g);
    EXPECT_LE(l.Gauge(u + w), (g + l.Gauge(w)) * (1 + kWithin));
  }
}

TEST(SpeedLimitsTest, LimitsOfAHolonomicAndAUnicycleRobot) {
  Scenario s = testing::PaperScenario1();
  s.shadowees[0].max_speed = 1.5;
  s.shadowers[0].kinematics = Kinematics::kUnicycle;
  s.shadowers[0].max_speed = 0.8;
  s.shadowers[0].unicycle.look_ahead = 0.2;
  s.shadowers[0].unicycle.max_turn_rate = 3.0;
  const VelocityLimits prey = LimitsOf(s, 0, 1.0);
  EXPECT_FALSE(prey.unicycle);
  EXPECT_EQ(prey.max_speed, 1.5);
  EXPECT_FALSE(prey.max_lateral_speed);
  const VelocityLimits hunter = LimitsOf(s, 1, 0.7);
  EXPECT_TRUE(hunter.unicycle);
  EXPECT_EQ(hunter.heading, 0.7);
  EXPECT_EQ(hunter.max_speed, 0.8);
  ASSERT_TRUE(hunter.max_lateral_speed);
  EXPECT_DOUBLE_EQ(*hunter.max_lateral_speed, 0.6);  // ℓ ω_max
  s.shadowers[0].unicycle.max_turn_rate.reset();
  EXPECT_FALSE(LimitsOf(s, 1, 0.7).max_lateral_speed);
}

// s_k of a shadowee: g_k(s v) ≤ 1, g_j(s b_j) ≤ kTangentialShare, and no larger s keeps both.
TEST(SpeedLimitsTest, ShadoweeScaleIsWithinTheLimitsAndMaximal) {
  Random rng(0x5112);
  int binding = 0;
  for (int n = 0; n < 20000; ++n) {
    const VelocityLimits own = RandomLimits(rng);
    const Vec2 v = RandomVelocity(rng);
    std::vector<ChaserLoad> chasers(Idx(rng.Int(0, 3)));
    for (ChaserLoad& c : chasers) {
      c.limits = RandomLimits(rng);
      c.tangential_per_scale = RandomVelocity(rng);
    }
    const double s = ShadoweeScale(own, v, chasers);
    ASSERT_GT(s, 0.0);
    ASSERT_LE(s, 1.0);
    const auto worst = [&](double scale) {
      double g = own.Gauge(scale * v);
      for (const ChaserLoad& c : chasers) {
        g = std::max(g, c.limits.Gauge(scale * c.tangential_per_scale) / kTangentialShare);
      }
      return g;
    };
    EXPECT_LE(worst(s), 1.0 + kWithin) << "case " << n;
    if (s < 1.0) {
      ++binding;
      EXPECT_GT(worst(s * (1 + kLarger)), 1.0) << "case " << n;
    }
    // Without chasers it is ScaleWithin of its own limits.
    EXPECT_EQ(ShadoweeScale(own, v, {}), ScaleWithin(own, v));
  }
  EXPECT_GT(binding, 5000);  // the limits bind often enough for the test to mean something
}

// Monotone: a tighter limit, a faster v or one more chaser never gives a larger scale; and
// homogeneous: while a limit binds, s(c v) = s(v) / c.
TEST(SpeedLimitsTest, ShadoweeScaleIsMonotoneAndHomogeneous) {
  Random rng(0x5113);
  for (int n = 0; n < 20000; ++n) {
    VelocityLimits own = RandomLimits(rng);
    const Vec2 v = RandomVelocity(rng);
    std::vector<ChaserLoad> chasers(Idx(rng.Int(0, 2)));
    for (ChaserLoad& c : chasers) {
      c.limits = RandomLimits(rng);
      c.tangential_per_scale = 0.1 * RandomVelocity(rng);
    }
    const double s = ShadoweeScale(own, v, chasers);
    const double c = rng.Uniform(1.0, 5.0);
    const double s_faster = ShadoweeScale(own, c * v, chasers);
    std::vector<ChaserLoad> faster_chasers = chasers;
    for (ChaserLoad& f : faster_chasers) f.tangential_per_scale *= c;
    const double s_all_faster = ShadoweeScale(own, c * v, faster_chasers);
    EXPECT_LE(s_faster, s * (1 + kWithin));
    if (s < 1.0) {
      EXPECT_NEAR(s_all_faster, s / c, kWithin * s);
    }
    std::vector<ChaserLoad> more = chasers;
    more.push_back({RandomLimits(rng), RandomVelocity(rng)});
    EXPECT_LE(ShadoweeScale(own, v, more), s);
    if (own.max_speed) {
      own.max_speed = *own.max_speed * rng.Uniform(0.1, 1.0);
      EXPECT_LE(ShadoweeScale(own, v, chasers), s);
    }
  }
}

// s_j of a shadower with radial a ⟂ tangential t: g_j(s a + t) ≤ 1 and maximal; 0 when t alone
// is outside the limits; at least (1 − kTangentialShare) / g_j(a) when t uses at most the share.
TEST(SpeedLimitsTest, ShadowerScaleIsWithinTheLimitsAndMaximal) {
  Random rng(0x5114);
  int binding = 0;
  int zero = 0;
  for (int n = 0; n < 40000; ++n) {
    const VelocityLimits own = RandomLimits(rng);
    const double theta = rng.Angle();
    const Vec2 a =
        std::pow(10.0, rng.Uniform(-3.0, 2.0)) * rng.Uniform(-1.0, 1.0) * UnitVector(theta);
    const Vec2 t =
        std::pow(10.0, rng.Uniform(-3.0, 1.0)) * rng.Uniform(-1.0, 1.0) * UnitNormal(theta);
    const double s = ShadowerScale(own, a, t);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    if (own.Gauge(t) > 1.0) {
      EXPECT_EQ(s, 0.0);
      ++zero;
      continue;
    }
    EXPECT_LE(own.Gauge(s * a + t), 1.0 + kWithin) << "case " << n;
    if (s < 1.0) {
      ++binding;
      EXPECT_GT(own.Gauge(s * (1 + kLarger) * a + t), 1.0) << "case " << n;
    }
    if (own.Gauge(t) <= kTangentialShare) {
      EXPECT_GE(s, std::min(1.0, (1 - kTangentialShare) / own.Gauge(a)) * (1 - kWithin));
    }
    // The disk in closed form: |s a|² + |t|² = v_max².
    if (!own.unicycle && own.max_speed && s < 1.0) {
      const double m = *own.max_speed;
      EXPECT_NEAR(s, std::sqrt(m * m - t.squaredNorm()) / a.norm(), 1e-10 * s);
    }
    // Without a tangential part the shadower scales like a free robot.
    EXPECT_NEAR(ShadowerScale(own, a, Vec2::Zero()), ScaleWithin(own, a), kWithin);
    // In the disk a larger tangential part leaves less room (in a rectangle it need not: t may
    // point back into it along a side the radial part leaves by).
    if (!own.unicycle) {
      EXPECT_LE(ShadowerScale(own, a, 1.5 * t), s * (1 + kWithin));
    }
    // Tighter limits never give a larger scale.
    VelocityLimits tighter = own;
    const double f = rng.Uniform(0.5, 1.0);
    if (tighter.max_speed) tighter.max_speed = *tighter.max_speed * f;
    if (tighter.max_lateral_speed) tighter.max_lateral_speed = *tighter.max_lateral_speed * f;
    EXPECT_LE(ShadowerScale(tighter, a, t), s * (1 + kWithin));
  }
  EXPECT_GT(binding, 8000);
  EXPECT_GT(zero, 100);
  EXPECT_EQ(ShadowerScale(VelocityLimits{}, {1e3, 0.0}, {0.0, 1e3}), 1.0);
}

// A unicycle's control point moves at v e(ψ) + ℓ ω e⊥(ψ) (docs/MATH.md F): the command for u
// reproduces u.
TEST(SpeedLimitsTest, UnicycleCommandReproducesTheControlPointVelocity) {
  Random rng(0x5115);
  for (int n = 0; n < 10000; ++n) {
    const Vec2 u = RandomVelocity(rng);
    const double psi = rng.Uniform(-10.0, 10.0);
    const double ell = rng.Uniform(0.01, 1.0);
    const UnicycleCommand c = UnicycleCommandFor(u, psi, ell);
    const Vec2 z_dot = c.v * UnitVector(psi) + ell * c.omega * UnitNormal(psi);
    EXPECT_LE((z_dot - u).norm(), 1e-14 * u.norm());
  }
  const UnicycleCommand ahead = UnicycleCommandFor({0.0, 2.0}, M_PI / 2, 0.1);
  EXPECT_NEAR(ahead.v, 2.0, 1e-15);
  EXPECT_NEAR(ahead.omega, 0.0, 1e-14);
  const UnicycleCommand left = UnicycleCommandFor({-0.3, 0.0}, M_PI / 2, 0.1);
  EXPECT_NEAR(left.v, 0.0, 1e-15);
  EXPECT_NEAR(left.omega, 3.0, 1e-14);  // turning left moves the point to the robot's left
}

}  // namespace
}  // namespace mocam::core
