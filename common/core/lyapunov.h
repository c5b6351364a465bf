#pragma once

/// @file
/// The Lyapunov function L of the paper's (5), generalised to M shadowees and N shadowers
/// (docs/MATH.md B), and its analytic gradient with respect to every robot's position.
///
/// Every robot A has a position z_A and an attraction point t_A: the fixed target centre τ_k for
/// a shadowee, the moving shadowee p_σ(j) for a shadower. Its own attraction is
/// G_A = ½|z_A − t_A|² ((2b) for a shadowee, (2a) for a shadower), and
///
///   L = Σ_A [ α_A G_A + Σ_l β_A G_A / W_Al ]              (5): α_i V_i and β_il V_i / W_il
///     + Σ_j γ_j V_σ(j) / S_j                              (5): γ V2 / S, with S of (3)
///     + Σ_{pairs} η (G_A + G_B) / D_AB                    docs/MATH.md B, inter-robot avoidance
///
/// with W_Al = ½(|z_A − o_l|² − (ro_l + d_A)²)  ((4a), (4b); d_A = 0 reproduces the paper) and
/// D_AB = ½(|z_A − z_B|² − (d_A + d_B)²). The pairs are all pairs of robots except a shadower
/// with its own shadowee and two shadowers of the same shadowee; none exist when η = 0.
/// L is defined on D = {S_j > 0, W_Al > 0, D_AB > 0}; outside D this class returns +∞.
///
/// A shadower j at infinity (docs/MATH.md G) has no γ term, and its attraction U_j = ½ s_j² is
/// G_j = ½|q_j − p_σ(j)|² since q_j − p_σ(j) = −s_j d_j with |d_j| = 1: the same function of the
/// positions, so this class treats both kinds of shadower alike otherwise.
///
/// L depends on the state x = (p, r, θ, s) only through the positions z, so ∂L/∂r_j, ∂L/∂θ_j and
/// ∂L/∂s_j follow from ∇_{q_j} L by the chain rule (controller.h).

#include <limits>
#include <vector>

#include "common/core/scenario.h"
#include "common/core/state.h"

namespace mocam::core {

class LyapunovFunction {
 public:
  /// A pair term η (G_A + G_B) / D_AB between robots a < b (robot indices, shadowees first).
  struct Pair {
    int a = 0;
    int b = 0;
  };

  /// The value of every term of L, for inspection and for the term-by-term tests against (5).
  struct Terms {
    std::vector<double> attraction;   ///< α_A G_A, per robot
    std::vector<double> obstacle;     ///< β_A G_A / W_Al at [A * num_obstacles + l]
    std::vector<double> singularity;  ///< γ_j V_σ(j) / S_j, per shadower (0 at infinity)
    std::vector<double> pair;         ///< η (G_A + G_B) / D_AB, per entry of pairs()
  };

  /// `scenario` must be valid (ValidateScenario); it is copied.
  explicit LyapunovFunction(const Scenario& scenario);

  /// L(z); +∞ when z lies outside D. `z` holds every robot's position (RobotPositions()).
  double Value(const std::vector<Vec2>& z) const;

  /// L(z) and ∇_{z_A} L for every robot A (`grad` is resized). Returns +∞ outside D, and then
  /// `grad` is unspecified. If `terms` is not null it receives every term's value.
  double ValueAndGradient(const std::vector<Vec2>& z, std::vector<Vec2>* grad,
                          Terms* terms = nullptr) const;

  /// Robot `robot`'s share of the gradient: evaluates only the terms that its control input
  /// (controller.h) needs, and leaves exact values in the entries of `robot` and, for a
  /// shadowee, of every shadower chasing it. Other entries are partial sums and must not be used.
  /// Returns false when a term it evaluates is outside D. `grad` must have num_robots() entries.
  bool ShareGradient(int robot, const std::vector<Vec2>& z, std::vector<Vec2>* grad) const;

  /// The robots (sorted, `robot` included) whose positions the share of `robot` reads: what an
  /// agent must subscribe to (docs/MATH.md C). A shadowee additionally reads r_j, θ_j of its
  /// chasers, which are in this list.
  const std::vector<int>& RequiredRobots(int robot) const;

  /// Shadowers chasing shadowee k, in index order.
  const std::vector<int>& Chasers(int k) const { return chasers_[static_cast<std::size_t>(k)]; }

  const std::vector<Pair>& pairs() const { return pairs_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const Scenario& scenario() const { return scenario_; }
  /// StateLayout(scenario()), built once.
  const StateLayout& layout() const { return layout_; }

  static constexpr double kOutsideDomain = std::numeric_limits<double>::infinity();

 private:
  /// What L needs to know of one robot A.
  struct RobotTerms {
    int owner = -1;     ///< robot index of t_A's owner (σ(j)) for a shadower, −1 for a shadowee
    Vec2 target{0, 0};  ///< τ_k for a shadowee (unused for a shadower)
    double alpha = 0.0;
    double beta = 0.0;
    double safety_radius = 0.0;
  };
  /// A subset of the terms of L, by index.
  struct TermSet {
    std::vector<int> own;       ///< robots A whose α and β terms are included
    std::vector<int> singular;  ///< shadowers j whose γ term is included
    std::vector<int> pairs;     ///< indices into pairs_
    std::vector<int> touched;   ///< robots whose gradient entries these terms write
  };

  /// Sums the terms of `set` into the return value and, if `grad` is not null, their gradients
  /// into `grad` (which must be zeroed by the caller). Returns +∞ as soon as a term is outside D.
  double Accumulate(const TermSet& set, const std::vector<Vec2>& z, std::vector<Vec2>* grad,
                    Terms* terms) const;

  Scenario scenario_;
  StateLayout layout_;
  std::vector<RobotTerms> robots_;
  std::vector<Pair> pairs_;
  std::vector<std::vector<int>> chasers_;
  TermSet all_terms_;
  std::vector<TermSet> shares_;             ///< per robot
  std::vector<std::vector<int>> required_;  ///< per robot
};

}  // namespace mocam::core
