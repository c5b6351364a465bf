#pragma once

/// @file
/// Speed limits on a robot's true velocity (docs/MATH.md E) and the limits of a differential
/// drive on its control point (docs/MATH.md F), applied by per-robot uniform scales s ∈ (0, 1]:
///
///   ṗ_k = s_k v_k,   ṙ_j = s_j v_j · e(θ_j),   θ̇_j = s_σ(j) v_σ(j) · e⊥(θ_j) / ρ_j
///
/// which keeps L̇ = −Σ s δ |v|² ≤ 0 and the camouflage constraint line exact. A robot's limits are
/// a convex set of control-point velocities, symmetric about 0, described by its gauge g (g(u) ≤ 1
/// inside): a disk |u| ≤ v_max for a holonomic robot; for a unicycle with heading ψ the rectangle
/// |u · e(ψ)| ≤ v_max, |u · e⊥(ψ)| ≤ ℓ ω_max (so that v = u · e(ψ), ω = u · e⊥(ψ) / ℓ are within
/// their limits).
///
/// The rule (the design choice of docs/MATH.md E): a shadowee is slowed so that the tangential
/// velocity it forces on each of its shadowers uses at most kTangentialShare of that shadower's
/// gauge; each shadower then takes the largest radial scale that keeps its whole velocity within
/// its limits, which is at least the (1 − kTangentialShare) left.

#include <optional>
#include <vector>

#include "common/core/scenario.h"

namespace mocam::core {

/// The part of a shadower's limits its shadowee's motion may use (docs/MATH.md E).
inline constexpr double kTangentialShare = 0.5;

/// The limits of one robot's control-point velocity at its current heading.
struct VelocityLimits {
  std::optional<double> max_speed;  ///< v_max, m/s (holonomic: |u|; unicycle: |u · e(ψ)|)
  /// Unicycle only: ℓ ω_max, m/s, the bound of |u · e⊥(ψ)|; absent: none.
  std::optional<double> max_lateral_speed;
  bool unicycle = false;
  double heading = 0.0;  ///< ψ, rad (unicycle)

  /// g(u): 0 without limits, ≤ 1 inside them; positively homogeneous and convex.
  double Gauge(const Vec2& u) const;
};

/// The limits of robot `robot` at heading `heading` (read for a unicycle only).
VelocityLimits LimitsOf(const Scenario& scenario, int robot, double heading);

/// The largest s ∈ [0, 1] with g(s u) ≤ bound (by homogeneity min(1, bound / g(u))); 1 when
/// g(u) = 0. The pieces ShadoweeScale takes the minimum of, for callers that must not allocate.
double ScaleWithin(const VelocityLimits& limits, const Vec2& u, double bound = 1.0);

/// The scale s ∈ (0, 1] of a shadowee whose unscaled input is v: the largest with g_k(s v) ≤ 1
/// and, for every chaser j with its tangential velocity per unit of the shadowee's scale
/// b_j = (r_j / ρ_j)(v · e⊥(θ_j)) e⊥(θ_j), g_j(s b_j) ≤ kTangentialShare.
/// `chasers` holds (limits of j, b_j) for each chaser.
struct ChaserLoad {
  VelocityLimits limits;
  Vec2 tangential_per_scale{0, 0};  ///< b_j, m/s
};
double ShadoweeScale(const VelocityLimits& own, const Vec2& v,
                     const std::vector<ChaserLoad>& chasers);

/// The scale s ∈ [0, 1] of a shadower: the largest s with g_j(s a + t) ≤ 1, where a is its
/// unscaled radial velocity (v_j · e(θ_j)) e(θ_j) and t = r_j θ̇_j e⊥(θ_j) the tangential velocity
/// its (scaled) shadowee gives it. When t alone exceeds the limits (possible only with stale
/// inputs in real time) the scale is 0.
double ShadowerScale(const VelocityLimits& own, const Vec2& radial, const Vec2& tangential);

/// Forward speed v = u · e(ψ) and turn rate ω = u · e⊥(ψ) / ℓ that move a unicycle's control
/// point at exactly u (docs/MATH.md F).
struct UnicycleCommand {
  double v = 0.0;      ///< m/s
  double omega = 0.0;  ///< rad/s
};
UnicycleCommand UnicycleCommandFor(const Vec2& u, double heading, double look_ahead);

}  // namespace mocam::core
