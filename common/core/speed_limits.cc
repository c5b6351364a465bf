#include "common/core/speed_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/core/state.h"

namespace mocam::core {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// The largest s with |s α + β| ≤ m, given |β| ≤ m: +∞ when α = 0.
double LinearBound(double alpha, double beta, double m) {
  if (alpha == 0.0) return kUnbounded;
  // s α + β = ±m at the end of the interval that s = 0 lies in; the larger s is on the side of
  // α's sign.
  return alpha > 0.0 ? (m - beta) / alpha : (m + beta) / -alpha;
}

/// The larger root of |s a + t|² = m², given |t| ≤ m: +∞ when a = 0.
double DiskBound(const Vec2& a, const Vec2& t, double m) {
  const double A = a.squaredNorm();
  if (A == 0.0) return kUnbounded;
  // A s² + 2 B s + C = 0 with C ≤ 0: the roots have opposite signs (or one is 0). Of the two
  // forms of the positive root the one without cancellation is taken.
  const double B = a.dot(t);
  const double C = (m - t.norm()) * -(m + t.norm());
  const double root = std::sqrt(std::max(0.0, B * B - A * C));
  return B > 0.0 ? -C / (B + root) : (root - B) / A;
}

}  // namespace

double VelocityLimits::Gauge(const Vec2& u) const {
  if (!unicycle) return max_speed ? u.norm() / *max_speed : 0.0;
  double g = 0.0;
  if (max_speed) g = std::abs(u.dot(UnitVector(heading))) / *max_speed;
  if (max_lateral_speed) {
    g = std::max(g, std::abs(u.dot(UnitNormal(heading))) / *max_lateral_speed);
  }
  return g;
}

VelocityLimits LimitsOf(const Scenario& scenario, int robot, double heading) {
  const RobotBody body = BodyOf(scenario, robot);
  VelocityLimits limits;
  limits.max_speed = body.max_speed;
  if (body.kinematics == Kinematics::kUnicycle) {
    limits.unicycle = true;
    limits.heading = heading;
    // |ω| = |u · e⊥(ψ)| / ℓ ≤ ω_max  ⇔  |u · e⊥(ψ)| ≤ ℓ ω_max.
    if (body.unicycle->max_turn_rate) {
      limits.max_lateral_speed = body.unicycle->look_ahead * *body.unicycle->max_turn_rate;
    }
  }
  return limits;
}

double ScaleWithin(const VelocityLimits& limits, const Vec2& u, double bound) {
  double s = 1.0;
  if (!limits.unicycle) {
    if (limits.max_speed) {
      const double speed = u.norm();
      const double m = bound * *limits.max_speed;
      if (speed > m) s = m / speed;
    }
    return s;
  }
  // The rectangle: each of |u · e(ψ)|, |u · e⊥(ψ)| within its bound.
  if (limits.max_speed) {
    const double along = std::abs(u.dot(UnitVector(limits.heading)));
    const double m = bound * *limits.max_speed;
    if (along > m) s = m / along;
  }
  if (limits.max_lateral_speed) {
    const double across = std::abs(u.dot(UnitNormal(limits.heading)));
    const double m = bound * *limits.max_lateral_speed;
    if (across > m) s = std::min(s, m / across);
  }
  return s;
}

double ShadoweeScale(const VelocityLimits& own, const Vec2& v,
                     const std::vector<ChaserLoad>& chasers) {
  double s = ScaleWithin(own, v);
  for (const ChaserLoad& c : chasers) {
    s = std::min(s, ScaleWithin(c.limits, c.tangential_per_scale, kTangentialShare));
  }
  return s;
}

double ShadowerScale(const VelocityLimits& own, const Vec2& radial, const Vec2& tangential) {
  if (own.Gauge(tangential) > 1.0) return 0.0;
  double s = 1.0;
  if (!own.unicycle) {
    if (own.max_speed) s = std::min(s, DiskBound(radial, tangential, *own.max_speed));
    return std::max(0.0, s);
  }
  // Two linear constraints |s α + β| ≤ m, one along e(ψ), one along e⊥(ψ).
  if (own.max_speed) {
    const Vec2 e = UnitVector(own.heading);
    s = std::min(s, LinearBound(radial.dot(e), tangential.dot(e), *own.max_speed));
  }
  if (own.max_lateral_speed) {
    const Vec2 e_perp = UnitNormal(own.heading);
    s = std::min(s,
                 LinearBound(radial.dot(e_perp), tangential.dot(e_perp), *own.max_lateral_speed));
  }
  return std::max(0.0, s);
}

UnicycleCommand UnicycleCommandFor(const Vec2& u, double heading, double look_ahead) {
  // F: ż = v e(ψ) + ℓ ω e⊥(ψ), inverted.
  return {u.dot(UnitVector(heading)), u.dot(UnitNormal(heading)) / look_ahead};
}

}  // namespace mocam::core
