#pragma once

/// @file
/// The state x of the generalised kinematics (1) and its flat layout.
///
/// x = (p_1, …, p_M, then per shadower (r_j, θ_j) or s_j): the shadowee positions p_k = (x_k, y_k)
/// in m, then each shadower's distance r_j from its focal point (m) and its angle θ_j (rad,
/// counter-clockwise from the world x axis), or, for a shadower at infinity (docs/MATH.md G), its
/// one entry s_j, the distance (m) from its shadowee along its fixed direction. With M = N = 1 this
/// is the paper's x = (x, y, r, θ).

#include <optional>
#include <vector>

#include "common/core/index.h"
#include "common/core/scenario.h"

namespace mocam::core {

/// Flat state vector, the type the integrators work on.
using StateVector = std::vector<double>;

/// Index arithmetic of StateVector for M shadowees and N shadowers, U of them unicycles.
///
/// x = (p_1, …, p_M, shadower entries, ψ_u1, …, ψ_uU): a shadower with a focal point has the two
/// entries (r_j, θ_j), one at infinity the one entry s_j (docs/MATH.md G), in shadower order; the
/// headings ψ of the unicycle robots (docs/MATH.md F) follow, in robot order, so that a team of
/// holonomic robots with focal points has the layout, and the arithmetic, of the paper's x.
class StateLayout {
 public:
  StateLayout() = default;
  /// A team of holonomic robots with focal points only.
  StateLayout(int num_shadowees, int num_shadowers)
      : num_shadowees_(num_shadowees),
        num_shadowers_(num_shadowers),
        base_size_(2 * Idx(num_shadowees + num_shadowers)) {}
  explicit StateLayout(const Scenario& scenario);
  /// The layout of `scenario` without its headings: the indices of p, r, θ and s, which do not
  /// depend on the headings (they follow). Allocates only if a shadower is at infinity, so that
  /// it can be built at every evaluation of the closed loop.
  static StateLayout WithoutHeadings(const Scenario& scenario);

  int num_shadowees() const { return num_shadowees_; }
  int num_shadowers() const { return num_shadowers_; }
  int num_robots() const { return num_shadowees_ + num_shadowers_; }
  int num_unicycles() const { return num_unicycles_; }
  std::size_t size() const { return base_size_ + Idx(num_unicycles_); }

  /// Index of x_k; y_k follows it.
  std::size_t p(int k) const { return 2 * Idx(k); }
  /// Index of shadower j's first entry: r_j (θ_j follows it), or s_j at infinity.
  std::size_t r(int j) const {
    return shadower_at_.empty() ? 2 * Idx(num_shadowees_ + j) : shadower_at_[Idx(j)];
  }
  /// Index of θ_j; at_infinity(j) must not hold.
  std::size_t theta(int j) const { return r(j) + 1; }
  /// Index of s_j; at_infinity(j) must hold.
  std::size_t s(int j) const { return r(j); }
  /// Whether shadower j is at infinity (its state is s_j alone, docs/MATH.md G).
  bool at_infinity(int j) const { return !at_infinity_.empty() && at_infinity_[Idx(j)] != 0; }
  /// Whether any shadower is.
  bool any_at_infinity() const { return !at_infinity_.empty(); }
  /// Whether robot `robot` is a unicycle (has a heading in x).
  bool is_unicycle(int robot) const {
    return !heading_slot_.empty() && heading_slot_[Idx(robot)] >= 0;
  }
  /// Index of the heading ψ of unicycle robot `robot` (is_unicycle(robot) must hold).
  std::size_t heading(int robot) const { return base_size_ + Idx(heading_slot_[Idx(robot)]); }

  /// Robot index of shadower j (robots are numbered shadowees first).
  int shadower_robot(int j) const { return num_shadowees_ + j; }
  bool is_shadower(int robot) const { return robot >= num_shadowees_; }

 private:
  int num_shadowees_ = 0;
  int num_shadowers_ = 0;
  int num_unicycles_ = 0;
  std::size_t base_size_ = 0;  ///< entries of p, r, θ and s: where the headings begin
  /// Per shadower: the index of its first entry, and whether it is at infinity; both empty when
  /// no shadower is, so that the paper's layout does not allocate.
  std::vector<std::size_t> shadower_at_;
  std::vector<char> at_infinity_;
  /// Per robot: its rank among the unicycles, or −1; empty when there is none, so that the
  /// layout of a holonomic team, built in the control loop, does not allocate.
  std::vector<int> heading_slot_;
};

/// The kinematics and limits of robot `robot` (shadowees first), whichever its role.
struct RobotBody {
  Kinematics kinematics = Kinematics::kHolonomic;
  std::optional<double> max_speed;
  const UnicycleBody* unicycle = nullptr;  ///< set for a unicycle
};
RobotBody BodyOf(const Scenario& scenario, int robot);

/// ψ(0) of unicycle robot `robot`: its `heading` if given, else the direction of its control
/// point's velocity at x(0) under (6) with every speed limit ignored (0 when that is zero).
/// A pure function of the scenario, so every process of a run computes the same value.
double InitialHeading(const Scenario& scenario, int robot);

/// The scenario's initial state x(0).
StateVector InitialState(const Scenario& scenario);

/// World positions z_i of every robot: z_k = p_k, z_{M+j} = q_j = f_j + r_j e(θ_j), or
/// q_j = p_σ(j) − s_j d_j at infinity (docs/MATH.md G).
/// `z` is resized to the robot count.
void RobotPositions(const Scenario& scenario, const StateVector& x, std::vector<Vec2>* z);

/// The position q_j of shadower j (`s`, with index j in `layout`) from x and its shadowee's
/// position p_σ(j) (read at infinity only).
Vec2 ShadowerPosition(const Shadower& s, const StateLayout& layout, int j, const StateVector& x,
                      const Vec2& p_chased);

}  // namespace mocam::core
