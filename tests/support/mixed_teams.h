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

/// `s` with every speed and turn-rate limit removed: the unscaled law, to compare with.
inline core::Scenario WithoutLimits(core::Scenario s) {
  for (core::Shadowee& e : s.shadowees) {
    e.max_speed.reset();
    e.unicycle.max_turn_rate.reset();
  }
  for (core::Shadower& r : s.shadowers) {
    r.max_speed.reset();
    r.unicycle.max_turn_rate.reset();
  }
  return s;
}

/// The paper's scenario 2 with both robots unicycles whose forward-speed and turn-rate limits
/// bind (the hunter's speed limit below what the prey's motion alone would ask of it, so the
/// prey's scale is held down by its chaser's limits).
inline core::Scenario UnicyclePaperScenario2() {
  core::Scenario s = PaperScenario2();
  for (auto* body : {&s.shadowees[0].unicycle, &s.shadowers[0].unicycle}) {
    body->look_ahead = 0.2;
    body->max_turn_rate = 1.5;
  }
  s.shadowees[0].kinematics = core::Kinematics::kUnicycle;
  s.shadowees[0].safety_radius = 0.2;
  s.shadowees[0].max_speed = 0.6;
  s.shadowers[0].kinematics = core::Kinematics::kUnicycle;
  s.shadowers[0].safety_radius = 0.2;
  s.shadowers[0].max_speed = 0.5;
  return s;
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
    core::Scenario s = RandomScenario(rng, MultiRobotOptions(rng, n, /*speed_limits=*/true));
    MakeMixed(rng, &s);
    for (int m = 0; m < per_scenario; ++m) out.push_back({s, RandomMixedState(s, rng)});
  }
  return out;
}

}  // namespace mocam::testing
