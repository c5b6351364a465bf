#pragma once

/// @file
/// The kinematics (1), generalised (docs/MATH.md B):
///
///   ṗ_k = u_k,   ṙ_j = u_j · e(θ_j),   θ̇_j = u_σ(j) · e⊥(θ_j) / |p_σ(j) − f_j|
///
/// and for a shadower at infinity (docs/MATH.md G) ṡ_j = −u_j · d_j, so that
/// q̇_j = ṗ_σ(j) − ṡ_j d_j: its direction from q_j to p_σ(j) stays d_j whatever the shadowee does.
///
/// A unicycle robot (docs/MATH.md F) is moved by its control point z, the point of the law;
/// its heading turns at ψ̇ = ż · e⊥(ψ) / ℓ, the ω that, with v = ż · e(ψ), moves z at ż.
///
/// With one of each: ẋ = u11, ẏ = u12, ṙ = u01 cos θ + u02 sin θ,
/// θ̇ = (u12 cos θ − u11 sin θ) / √((x − a)² + (y − b)²). θ̇_j is exactly the rate of the
/// shadowee's bearing seen from f_j, which keeps a shadower that starts on its camouflage
/// constraint line on it.

#include <vector>

#include "common/core/state.h"

namespace mocam::core {

/// dx/dt of (1) for the inputs `u` (one per robot, shadowees first), with ψ̇ of every unicycle
/// (HeadingRate of its control point's true velocity). `dxdt` is resized.
void StateDerivative(const Scenario& scenario, const StateVector& x, const std::vector<Vec2>& u,
                     StateVector* dxdt);

/// Shadower j's share of (1): (ṙ_j, θ̇_j) from its own input, θ_j, and its shadowee's
/// position p and input u_σ. What a shadower's agent integrates.
Vec2 ShadowerRates(const Shadower& s, double theta, const Vec2& u_own, const Vec2& p_chased,
                   const Vec2& u_chased);

/// ṡ_j = −u_j · d_j of shadower j at infinity from its own input (docs/MATH.md G).
double DistanceRate(const Shadower& s, const Vec2& u_own);

/// ψ̇ = ω = ż · e⊥(ψ) / ℓ of a unicycle with heading ψ and look-ahead ℓ whose control point
/// moves at ż (docs/MATH.md F): what each robot integrates with its position.
double HeadingRate(const Vec2& z_dot, double heading, double look_ahead);

/// World velocity of every robot from x and dx/dt: ṗ_k for a shadowee, and for a shadower
/// q̇_j = ṙ_j e(θ_j) + r_j θ̇_j e⊥(θ_j) (at infinity ṗ_σ(j) − ṡ_j d_j), its actual motion (not its
/// input u_j, of which (1) uses only the radial part). `v` is resized.
void RobotVelocities(const Scenario& scenario, const StateVector& x, const StateVector& dxdt,
                     std::vector<Vec2>* v);

}  // namespace mocam::core
