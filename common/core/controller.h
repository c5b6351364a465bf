#pragma once

/// @file
/// The velocity controller (6), generalised to many robots (docs/MATH.md B):
///
///   shadower j:  u_j = −(1/δ_j) L_r e(θ_j),      L_r = ∂L/∂r_j = ∇_{q_j} L · e(θ_j)
///   shadowee k:  u_k = −(1/δ_k) [ ∇_{p_k} L + Σ_{j: σ(j)=k} L_θj e⊥(θ_j) / |p_k − f_j| ],
///                L_θj = ∂L/∂θ_j = r_j ∇_{q_j} L · e⊥(θ_j)
///
/// and for a shadower j at infinity (docs/MATH.md G), q_j = p_σ(j) − s_j d_j:
///
///   shadower j:  u_j = −(1/δ_j) w_j,  w_j = −L_s d_j,   L_s = ∂L/∂s_j = −∇_{q_j} L · d_j
///   its shadowee's bracket adds ∇_{q_j} L (q_j moves with p_σ(j))
///
/// where 1/δ acts per component (δ1, δ2 of the shadower; δ3, δ4 of the shadowee). With one
/// shadower and one shadowee these are exactly u01, u02 and u11, u12 of (6). Along the
/// kinematics (1) they give L̇ = −Σ δ |u|² ≤ 0.
///
/// Speed limits bound every robot's true commanded velocity (docs/MATH.md E, F) through per-robot
/// uniform scales s ∈ (0, 1] (speed_limits.h), never by clipping components: a shadowee's input
/// is s_k v_k, with s_k from its own limits and from those of its chasers, whose tangential
/// velocity it sets; a shadower's is s_j v_j, with s_j the largest that keeps its radial part plus
/// the tangential part its scaled shadowee forces on it within its limits. Then
/// L̇ = −Σ s δ |v|² ≤ 0 and the camouflage constraint line stays exact.

#include <vector>

#include "common/core/lyapunov.h"
#include "common/core/state.h"

namespace mocam::core {

/// One robot's input of (6), already scaled by its speed limits, and the generalised gradient w
/// that produced it: u = s v with v = −w ./ δ and the scale s ∈ [0, 1] (docs/MATH.md E), so
/// that L̇ = Σ w · u = −Σ s δ |v|².
struct ControlInput {
  Vec2 u{0, 0};  ///< m/s, world frame, after the speed limits
  /// The bracket of (6): L_r e(θ) for a shadower (−L_s d at infinity), ∇_p L + Σ L_θ e⊥/ρ
  /// (+ Σ ∇_{q_j} L of the chasers at infinity) for a shadowee.
  Vec2 w{0, 0};
  double scale = 1.0;  ///< s: 1 where no limit binds
};

/// Scales `u` uniformly so that |u| ≤ max_speed (no change when absent or already within). For a
/// point driven at a given velocity; the law's limits are the scales of RobotInput.
Vec2 ApplySpeedLimit(const Vec2& u, const std::optional<double>& max_speed);

/// Control input of `robot` from ∇_z L (`grad` as from LyapunovFunction: exact entries for the
/// robot and, for a shadowee, its chasers), the state x (headings of unicycles included) and the
/// positions z. A shadowee's scale reads its chasers' r_j, θ_j, headings and limits.
/// `u_chased` is read for a shadower only: the scaled input u_σ(j) of its shadowee (lock-step:
/// as the shadower evaluates it itself; real time: the shadowee's published velocity), which
/// sets its tangential velocity (r_j / ρ_j)(u_σ · e⊥(θ_j)) e⊥(θ_j), or at infinity the whole
/// u_σ; zero leaves the radial part alone to its limits.
ControlInput RobotInput(const LyapunovFunction& L, int robot, const StateVector& x,
                        const std::vector<Vec2>& z, const std::vector<Vec2>& grad,
                        const Vec2& u_chased = Vec2::Zero());

/// Scratch buffers of the controller, so that evaluations in the loop do not allocate.
struct ControllerWorkspace {
  std::vector<Vec2> z;              ///< robot positions
  std::vector<Vec2> grad;           ///< ∇_z L
  std::vector<ControlInput> input;  ///< per robot, as AllInputs left them (w and s with u)
  explicit ControllerWorkspace(int num_robots = 0)
      : z(static_cast<std::size_t>(num_robots)),
        grad(static_cast<std::size_t>(num_robots)),
        input(static_cast<std::size_t>(num_robots)) {}
};

/// Inputs of every robot (`u` resized; the whole ControlInput of each in ws->input), shadowees
/// first so that each shadower's scale sees its shadowee's scaled input. Returns
/// L̇ = Σ_i w_i · u_i (= −Σ s δ |v|²), or NaN when x lies outside the domain D. `L_value`
/// (optional) receives L(x).
double AllInputs(const LyapunovFunction& L, const StateVector& x, ControllerWorkspace* ws,
                 std::vector<Vec2>* u, double* L_value = nullptr);

/// The input of one robot only, evaluating only its share of L (what an agent computes).
/// Reads the states of L.RequiredRobots(robot) from x (headings of the unicycles among them
/// included); the rest of x is ignored. `u_chased` as for RobotInput (a shadower only).
/// Returns false when a term it needs is outside D.
bool ShareInput(const LyapunovFunction& L, int robot, const StateVector& x, ControllerWorkspace* ws,
                ControlInput* input, const Vec2& u_chased = Vec2::Zero());

}  // namespace mocam::core
