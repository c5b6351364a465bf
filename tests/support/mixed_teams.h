#pragma once

/// @file
/// Seeded random teams mixing holonomic and differential-drive (unicycle) robots with speed
/// limits (docs/MATH.md E, F), built on random_scenarios.h, for the property tests of the limits
/// and the unicycle kinematics. Header-only.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "common/core/scenario.h"
#include "common/core/state.h"
#include "tests/support/random_scenarios.h"

namespace mocam::testing {

/// The largest look-ahead MakeMixed draws, m. Raising two robots' safety radii to it keeps a
/// random scenario's states in D: their margin (0.5 m) exceeds twice this.
inline constexpr double kMaxRandomLookAhead = 0.2;

/// Makes each robot of `s` a unicycle with probability `unicycle_probability`: ℓ ∈ [0.05, 0.2] m
/// (its safety radius raised to at least ℓ), ω_max ∈ [0.5, 3] rad/s for 80 % of them, and a
/// given heading for half of them (else the default of InitialHeading).
inline void MakeMixed(Random& rng, core::Scenario* s, double unicycle_probability = 0.5) {
  const auto convert = [&](auto& robot) {
    if (!rng.Bernoulli(unicycle_probability)) return;
    robot.kinematics = core::Kinematics::kUnicycle;
    robot.unicycle.look_ahead = rng.Uniform(0.05, kMaxRandomLookAhead);
    robot.safety_radius = std::max(robot.safety_radius, robot.unicycle.look_ahead);
    if (rng.Bernoulli(0.8)) robot.unicycle.max_turn_rate = rng.Uniform(0.5, 3.0);
    if (rng.Bernoulli(0.5)) robot.unicycle.heading = rng.Angle();
  };
  for (core::Shadowee& e : s->shadowees) convert(e);
  for (core::Shadower& r : s->shadowers) convert(r);
}

/// A random state of RandomState with uniform headings for the unicycles.
inline core::StateVector RandomMixedState(const core::Scenario& s, Random& rng,
                                          const RandomStateOptions& o = {}) {
  core::StateVector x = RandomState(s, rng, o);
  const core::StateLayout layout(s);
  for (int i = 0; i < s.num_robots(); ++i) {
    if (layout.is_unicycle(i)) x[layout.heading(i)] = rng.Angle();
  }
  return x;
}

/// Random mixed teams (1–3 shadowees, 1–5 shadowers, 0–3 obstacles, every fifth with η = 0,
/// speed limits on about 70 % of the robots), `per_scenario` random states in D each.
inline std::vector<StateSample> MixedSamples(std::uint64_t seed, int scenarios, int per_scenario) {
  Random rng(seed);
  std::vector<StateSample> out;
  for (int n = 0; n < scenarios; ++n) {
    RandomScenarioOptions o;
    o.num_shadowees = rng.Int(1, 3);
    o.num_shadowers = rng.Int(1, 5);
    o.num_obstacles = rng.Int(0, 3);
    o.speed_limits = true;
    if (n % 5 == 0) o.eta = 0.0;
    core::Scenario s = RandomScenario(rng, o);
    MakeMixed(rng, &s);
    for (int m = 0; m < per_scenario; ++m) out.push_back({s, RandomMixedState(s, rng)});
  }
  return out;
}

}  // namespace mocam::testing
