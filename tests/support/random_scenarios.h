#pragma once

/// @file
/// Seeded random multi-robot scenarios and random states inside the domain D of L, for the
/// property tests and the benchmarks. Header-only: include it, nothing to link.
///
/// Everything is drawn from a std::mt19937_64 with a fixed seed and turned into doubles here
/// (the standard fixes the engine's output sequence, but not what std::uniform_real_distribution
/// makes of it), so a seed gives the same scenarios with every standard library.
///
/// "Inside D with margin m" is measured in metres, independently of the core: every robot's
/// distance to every obstacle edge minus its safety radius, every shadowee's distance to the focal
/// point of each of its chasers that has one, and every avoiding pair's distance minus the two
/// safety radii (docs/MATH.md B: every pair but a shadower with its own shadowee and two shadowers
/// of one shadowee, none when η = 0) is at least m. This keeps the 1/W, 1/S and 1/D terms of L away
/// from their poles, so that finite differences of L are well conditioned.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/core/state.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::testing {

/// Uniform variates from a seeded 64-bit Mersenne Twister.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one engine output.
  double Unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  /// Uniform integer in [lo, hi] (hi − lo small; the modulo bias is irrelevant here).
  int Int(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo + 1);
    return lo + static_cast<int>(engine_() % span);
  }
  /// True with probability p.
  bool Bernoulli(double p) { return Unit() < p; }
  /// Uniform in the square [−h, h]².
  core::Vec2 InBox(double half_width) {
    const double x = Uniform(-half_width, half_width);
    const double y = Uniform(-half_width, half_width);
    return {x, y};
  }
  /// Uniform in [−π, π).
  double Angle() { return Uniform(-M_PI, M_PI); }

 private:
  std::mt19937_64 engine_;
};

/// What RandomScenario draws.
struct RandomScenarioOptions {
  int num_shadowees = 2;
  int num_shadowers = 3;  ///< shadower j chases shadowee j mod M: several share one if N > M
  int num_obstacles = 2;
  double half_width = 0.0;    ///< m, workspace [−h, h]²; 0: 12 √(robots + obstacles) + 20
  bool safety_radii = true;   ///< d ∈ [0.1, 0.4] m for about half of the robots, else 0
  bool speed_limits = false;  ///< max speed ∈ [0.5, 3] m/s for about 70 % of the robots
  /// Probability of β = 0 for a robot (else β ∈ [0.1, 2]). β = 0 is a valid value whose robot
  /// has no obstacle barrier in L while D still excludes the obstacles, so closed-loop runs
  /// can leave D: keep it for pointwise properties, set 0 for simulations.
  double zero_beta_probability = 0.2;
  std::optional<double> eta;  ///< η; absent: uniform in [0.05, 1]
  double margin = 0.5;        ///< m, of the initial state and of the equilibrium inside D
  /// Probability of a shadower at infinity (docs/MATH.md G), drawn only when > 0 so that the
  /// scenarios of a seed without it are unchanged.
  double at_infinity_probability = 0.0;
};

/// The largest safety radius RandomScenario draws, m.
inline constexpr double kMaxRandomSafetyRadius = 0.4;

inline double DefaultHalfWidth(const RandomScenarioOptions& o) {
  return o.half_width > 0.0 ? o.half_width
                            : 12.0 * std::sqrt(static_cast<double>(
                                         o.num_shadowees + o.num_shadowers + o.num_obstacles)) +
                                  20.0;
}

/// The workspace half width a scenario's states are drawn in: the smallest square about the
/// origin holding every initial position, target, focal point and obstacle, plus 5 m.
inline double WorkspaceHalfWidth(const core::Scenario& s) {
  double h = 0.0;
  const auto grow = [&h](const core::Vec2& z) { h = std::max(h, z.cwiseAbs().maxCoeff()); };
  for (const core::Shadowee& e : s.shadowees) {
    grow(e.initial_position);
    grow(e.target);
  }
  for (const core::Shadower& r : s.shadowers) {
    if (!r.at_infinity()) grow(r.focal_point);
  }
  for (const core::Obstacle& o : s.obstacles) grow(o.center);
  return h + 5.0;
}

/// True when robots a and b (indices, shadowees first) share an avoidance term: docs/MATH.md B,
/// re-stated here rather than taken from the core.
inline bool AvoidingPair(const core::Scenario& s, int a, int b) {
  if (a == b || !(s.eta > 0.0)) return false;
  const int M = s.num_shadowees();
  const auto chased = [&](int i) {
    return i < M ? -1 : s.shadowers[static_cast<std::size_t>(i - M)].chases;
  };
  const int ca = chased(a);
  const int cb = chased(b);
  if (ca == b || cb == a) return false;   // a shadower and its own shadowee
  if (ca >= 0 && ca == cb) return false;  // two shadowers of one shadowee
  return true;
}

inline double SafetyRadius(const core::Scenario& s, int i) {
  const int M = s.num_shadowees();
  return i < M ? s.shadowees[static_cast<std::size_t>(i)].safety_radius
               : s.shadowers[static_cast<std::size_t>(i - M)].safety_radius;
}

/// Clearance of robot i at z_i from every obstacle, and from the already placed robots
/// `placed` (positions z) it shares a pair term with; for a shadowee also from the focal points
/// of its chasers, for a shadower its shadowee's distance from its focal point. m.
inline double RobotMargin(const core::Scenario& s, const std::vector<core::Vec2>& z, int i,
                          const std::vector<int>& placed) {
  const int M = s.num_shadowees();
  const core::Vec2& zi = z[static_cast<std::size_t>(i)];
  const double di = SafetyRadius(s, i);
  double m = std::numeric_limits<double>::infinity();
  for (const core::Obstacle& o : s.obstacles)
    m = std::min(m, (zi - o.center).norm() - o.radius - di);
  for (int b : placed) {
    if (!AvoidingPair(s, i, b)) continue;
    m = std::min(m, (zi - z[static_cast<std::size_t>(b)]).norm() - di - SafetyRadius(s, b));
  }
  if (i < M) {
    for (const core::Shadower& r : s.shadowers) {
      if (r.chases == i && !r.at_infinity()) m = std::min(m, (zi - r.focal_point).norm());
    }
  }
  return m;
}

/// The smallest clearance of every robot of the positions z (all robots), m: the state is in D
/// exactly when this is > 0, and "in D with margin m" when it is ≥ m.
inline double DomainMargin(const core::Scenario& s, const std::vector<core::Vec2>& z) {
  std::vector<int> placed;
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.num_robots(); ++i) {
    m = std::min(m, RobotMargin(s, z, i, placed));
    placed.push_back(i);
  }
  return m;
}

inline double DomainMargin(const core::Scenario& s, const core::StateVector& x) {
  std::vector<core::Vec2> z;
  core::RobotPositions(s, x, &z);
  return DomainMargin(s, z);
}

/// Bearing of p from f, rad: the θ that puts a shadower with focal point f on its CCL.
inline double Bearing(const core::Vec2& f, const core::Vec2& p) {
  return std::atan2(p.y() - f.y(), p.x() - f.x());
}

/// The equilibrium x_e: every shadowee on its target centre, every shadower on its shadowee's
/// target, r_j = |τ_σ(j) − f_j| and θ_j its bearing (paper Section VI, generalised), s_j = 0.
inline core::StateVector EquilibriumState(const core::Scenario& s) {
  const core::StateLayout layout(s);
  core::StateVector x(layout.size());
  for (int k = 0; k < s.num_shadowees(); ++k) {
    const core::Vec2& tau = s.shadowees[static_cast<std::size_t>(k)].target;
    x[layout.p(k)] = tau.x();
    x[layout.p(k) + 1] = tau.y();
  }
  for (int j = 0; j < s.num_shadowers(); ++j) {
    const core::Shadower& r = s.shadowers[static_cast<std::size_t>(j)];
    const core::Vec2& tau = s.shadowees[static_cast<std::size_t>(r.chases)].target;
    if (layout.at_infinity(j)) {
      x[layout.s(j)] = 0.0;  // q_j = τ − 0·d_j
      continue;
    }
    x[layout.r(j)] = (tau - r.focal_point).norm();
    x[layout.theta(j)] = Bearing(r.focal_point, tau);
  }
  return x;
}

namespace internal {

inline constexpr int kMaxTries = 100000;

inline core::Gains RandomGains(Random& rng, double zero_beta_probability) {
  core::Gains g;
  g.alpha = rng.Uniform(0.5, 2.0);
  g.beta = rng.Bernoulli(zero_beta_probability) ? 0.0 : rng.Uniform(0.1, 2.0);
  g.gamma = rng.Uniform(0.05, 0.5);
  const double d1 = rng.Uniform(1.0, 20.0);
  const double d2 = rng.Uniform(1.0, 20.0);
  g.delta = {d1, d2};
  return g;
}

[[noreturn]] inline void GiveUp(const std::string& what) {
  throw std::runtime_error("random_scenarios: could not place " + what +
                           " inside D; make the workspace larger");
}

}  // namespace internal

/// A random valid scenario: targets, initial positions and focal points placed by rejection so
/// that both the initial state and the equilibrium lie in D with `options.margin`; every shadower
/// starts on its CCL (θ_j(0) the bearing of its shadowee from f_j) at r_j(0) ∈ [0.2, 1.5]·|p − f|.
inline core::Scenario RandomScenario(Random& rng, const RandomScenarioOptions& o = {}) {
  if (o.num_shadowees < 1 || o.num_shadowers < 0 || o.num_obstacles < 0) {
    throw std::invalid_argument("random_scenarios: need at least one shadowee");
  }
  const double h = DefaultHalfWidth(o);
  const double margin = o.margin;
  core::Scenario s;
  s.name = "random";
  s.eta = o.eta ? *o.eta : rng.Uniform(0.05, 1.0);
  s.capture_radius = 0.5;

  for (int l = 0; l < o.num_obstacles; ++l) {
    core::Obstacle ob;
    ob.id = "obstacle_" + std::to_string(l);
    ob.center = rng.InBox(h);
    ob.radius = rng.Uniform(0.5, 3.0);
    s.obstacles.push_back(ob);
  }
  const auto obstacle_clearance = [&s](const core::Vec2& z) {
    double c = std::numeric_limits<double>::infinity();
    for (const core::Obstacle& ob : s.obstacles)
      c = std::min(c, (z - ob.center).norm() - ob.radius);
    return c;
  };
  const auto draw_radius = [&rng, &o]() {
    return o.safety_radii && rng.Bernoulli(0.5) ? rng.Uniform(0.1, kMaxRandomSafetyRadius) : 0.0;
  };
  const auto draw_speed = [&rng, &o]() -> std::optional<double> {
    if (o.speed_limits && rng.Bernoulli(0.7)) return rng.Uniform(0.5, 3.0);
    return std::nullopt;
  };

  // Targets: at the equilibrium every robot of shadowee k sits on τ_k, so targets must clear the
  // obstacles and each other by the margin plus the largest safety radii.
  const double reach = 2.0 * kMaxRandomSafetyRadius + margin;
  for (int k = 0; k < o.num_shadowees; ++k) {
    core::Shadowee e;
    e.id = "shadowee_" + std::to_string(k);
    e.target_radius = rng.Uniform(0.3, 1.0);
    e.gains = internal::RandomGains(rng, o.zero_beta_probability);
    e.safety_radius = draw_radius();
    e.max_speed = draw_speed();
    int tries = 0;
    for (;; ++tries) {
      if (tries == internal::kMaxTries) internal::GiveUp(e.id + "'s target");
      e.target = rng.InBox(h);
      bool ok = obstacle_clearance(e.target) >= kMaxRandomSafetyRadius + margin;
      for (const core::Shadowee& other : s.shadowees) {
        ok = ok && (e.target - other.target).norm() >= reach;
      }
      if (ok) break;
    }
    s.shadowees.push_back(e);
  }
  for (int j = 0; j < o.num_shadowers; ++j) {
    core::Shadower r;
    r.id = "shadower_" + std::to_string(j);
    r.chases = j % o.num_shadowees;
    r.gains = internal::RandomGains(rng, o.zero_beta_probability);
    r.safety_radius = draw_radius();
    r.max_speed = draw_speed();
    s.shadowers.push_back(r);
  }

  // Initial shadowee positions, then focal points (off both p_k(0) and τ_k), then r_j(0) on the
  // CCL.
  const int M = o.num_shadowees;
  const int n = M + o.num_shadowers;
  std::vector<core::Vec2> z(static_cast<std::size_t>(n), core::Vec2::Zero());
  std::vector<int> placed;
  for (int k = 0; k < M; ++k) {
    int tries = 0;
    for (;; ++tries) {
      if (tries == internal::kMaxTries)
        internal::GiveUp(s.shadowees[static_cast<std::size_t>(k)].id);
      z[static_cast<std::size_t>(k)] = rng.InBox(h);
      // Focal points are not drawn yet: RobotMargin's focal point check is done with them below.
      double m = std::numeric_limits<double>::infinity();
      const double dk = SafetyRadius(s, k);
      for (const core::Obstacle& ob : s.obstacles) {
        m = std::min(m, (z[static_cast<std::size_t>(k)] - ob.center).norm() - ob.radius - dk);
      }
      for (int b : placed) {
        if (!AvoidingPair(s, k, b)) continue;
        m = std::min(m, (z[static_cast<std::size_t>(k)] - z[static_cast<std::size_t>(b)]).norm() -
                            dk - SafetyRadius(s, b));
      }
      if (m >= margin) break;
    }
    placed.push_back(k);
    s.shadowees[static_cast<std::size_t>(k)].initial_position = z[static_cast<std::size_t>(k)];
  }
  for (int j = 0; j < o.num_shadowers; ++j) {
    core::Shadower& r = s.shadowers[static_cast<std::size_t>(j)];
    const core::Vec2 p = z[static_cast<std::size_t>(r.chases)];
    const core::Vec2 tau = s.shadowees[static_cast<std::size_t>(r.chases)].target;
    const int i = M + j;
    if (o.at_infinity_probability > 0.0 && rng.Bernoulli(o.at_infinity_probability)) {
      // docs/MATH.md G: q_j(0) = p − s_j(0) d_j, d_j from the shadower towards its shadowee.
      int tries = 0;
      for (;; ++tries) {
        if (tries == internal::kMaxTries) internal::GiveUp(r.id);
        r.focal_direction = core::UnitVector(rng.Angle());
        r.initial_distance = rng.Uniform(1.0, 0.5 * h);
        z[static_cast<std::size_t>(i)] = p - r.initial_distance * *r.focal_direction;
        if (RobotMargin(s, z, i, placed) >= margin) break;
      }
      placed.push_back(i);
      continue;
    }
    int tries = 0;
    for (;; ++tries) {
      if (tries == internal::kMaxTries) internal::GiveUp(r.id);
      r.focal_point = rng.InBox(h);
      const double rho = (p - r.focal_point).norm();
      if (rho < std::max(margin, 2.0) || (tau - r.focal_point).norm() < std::max(margin, 2.0)) {
        continue;
      }
      r.initial_theta = Bearing(r.focal_point, p);
      r.initial_r = rng.Uniform(0.2, 1.5) * rho;
      z[static_cast<std::size_t>(i)] =
          r.focal_point + r.initial_r * core::UnitVector(r.initial_theta);
      if (RobotMargin(s, z, i, placed) >= margin) break;
    }
    placed.push_back(i);
  }
  return s;
}

/// How RandomState draws.
struct RandomStateOptions {
  double margin = 0.5;        ///< m inside D (DomainMargin)
  double half_width = 0.0;    ///< m; 0: WorkspaceHalfWidth(scenario)
  bool on_ccl = false;        ///< θ_j the bearing of σ(j) (else uniform in [−π, π))
  double max_r_factor = 1.2;  ///< r_j ∈ [0.3, max_r_factor · 2h] m
};

/// A random state x in D with margin: shadowees uniform in the workspace, shadowers at uniform
/// (r, θ) (at infinity: s ∈ [0.3, max_r_factor · h] m); robots are placed one at a time and each is
/// redrawn until it clears everything placed before it.
inline core::StateVector RandomState(const core::Scenario& s, Random& rng,
                                     const RandomStateOptions& o = {}) {
  const core::StateLayout layout(s);
  const double h = o.half_width > 0.0 ? o.half_width : WorkspaceHalfWidth(s);
  const int M = s.num_shadowees();
  core::StateVector x(layout.size());
  std::vector<core::Vec2> z(static_cast<std::size_t>(s.num_robots()), core::Vec2::Zero());
  std::vector<int> placed;
  for (int i = 0; i < s.num_robots(); ++i) {
    int tries = 0;
    for (;; ++tries) {
      if (tries == internal::kMaxTries) internal::GiveUp("robot " + std::to_string(i));
      if (i < M) {
        z[static_cast<std::size_t>(i)] = rng.InBox(h);
        x[layout.p(i)] = z[static_cast<std::size_t>(i)].x();
        x[layout.p(i) + 1] = z[static_cast<std::size_t>(i)].y();
      } else {
        const int j = i - M;
        const core::Shadower& r = s.shadowers[static_cast<std::size_t>(j)];
        const core::Vec2& p = z[static_cast<std::size_t>(r.chases)];
        if (r.at_infinity()) {
          const double distance = rng.Uniform(0.3, o.max_r_factor * h);
          x[layout.s(j)] = distance;
          z[static_cast<std::size_t>(i)] = p - distance * *r.focal_direction;
          if (RobotMargin(s, z, i, placed) >= o.margin) break;
          continue;
        }
        const double theta = o.on_ccl ? Bearing(r.focal_point, p) : rng.Angle();
        const double radius = rng.Uniform(0.3, o.max_r_factor * 2.0 * h);
        x[layout.r(j)] = radius;
        x[layout.theta(j)] = theta;
        z[static_cast<std::size_t>(i)] = r.focal_point + radius * core::UnitVector(theta);
      }
      if (RobotMargin(s, z, i, placed) >= o.margin) break;
    }
    placed.push_back(i);
  }
  return x;
}

/// A point at which to test a property: a scenario and a state x inside its domain D.
struct StateSample {
  core::Scenario scenario;
  core::StateVector x;
};

/// The paper's case (scenarios 1 and 2 alternately) at `count` random states in D, θ off the
/// CCL too (L is defined on all of D).
inline std::vector<StateSample> PaperSamples(std::uint64_t seed, int count) {
  Random rng(seed);
  std::vector<StateSample> out;
  for (int n = 0; n < count; ++n) {
    core::Scenario s = n % 2 == 0 ? PaperScenario1() : PaperScenario2();
    RandomStateOptions o;
    o.half_width = 40.0;
    o.max_r_factor = 0.7;
    out.push_back({s, RandomState(s, rng, o)});
  }
  return out;
}

/// The options of the n-th random multi-robot scenario: 1–3 shadowees, 1–5 shadowers, 0–3
/// obstacles, every fifth with η = 0.
inline RandomScenarioOptions MultiRobotOptions(Random& rng, int n, bool speed_limits) {
  RandomScenarioOptions o;
  o.num_shadowees = rng.Int(1, 3);
  o.num_shadowers = rng.Int(1, 5);
  o.num_obstacles = rng.Int(0, 3);
  o.speed_limits = speed_limits;
  if (n % 5 == 0) o.eta = 0.0;
  return o;
}

/// Random multi-robot scenarios (MultiRobotOptions), `per_scenario` random states in D each.
inline std::vector<StateSample> MultiRobotSamples(std::uint64_t seed, int scenarios,
                                                  int per_scenario, bool speed_limits = false) {
  Random rng(seed);
  std::vector<StateSample> out;
  for (int n = 0; n < scenarios; ++n) {
    const core::Scenario s = RandomScenario(rng, MultiRobotOptions(rng, n, speed_limits));
    for (int m = 0; m < per_scenario; ++m) out.push_back({s, RandomState(s, rng)});
  }
  return out;
}

/// Random multi-robot scenarios as MultiRobotSamples, each shadower at infinity (docs/MATH.md G)
/// with probability ½: teams mixing both kinds of shadower, also on one shadowee.
inline std::vector<StateSample> InfinitySamples(std::uint64_t seed, int scenarios, int per_scenario,
                                                bool speed_limits = false) {
  Random rng(seed);
  std::vector<StateSample> out;
  for (int n = 0; n < scenarios; ++n) {
    RandomScenarioOptions o = MultiRobotOptions(rng, n, speed_limits);
    o.at_infinity_probability = 0.5;
    const core::Scenario s = RandomScenario(rng, o);
    for (int m = 0; m < per_scenario; ++m) out.push_back({s, RandomState(s, rng)});
  }
  return out;
}

/// The paper's two scenarios followed by `count` random multi-robot scenarios (1–3 shadowees,
/// 1–5 shadowers, 0–3 obstacles), for properties checked at the equilibrium.
inline std::vector<core::Scenario> PaperAndRandomScenarios(std::uint64_t seed, int count) {
  Random rng(seed);
  std::vector<core::Scenario> scenarios{PaperScenario1(), PaperScenario2()};
  for (int n = 0; n < count; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    o.num_obstacles = rng.Int(0, 3);
    scenarios.push_back(RandomScenario(rng, o));
  }
  return scenarios;
}

}  // namespace mocam::testing
