#pragma once

/// @file
/// The paper's Section VII scenarios built in code, for tests that must not depend on the YAML
/// loader. The values match deploy/scenarios/paper-scenario-{1,2}.yaml (a test checks that).

#include <cmath>

#include "common/core/scenario.h"

namespace mocam::testing {

/// Scenario 1: x(0) = (25, 0, 10, 0), target (20, 25), f = (0, 0), δ = 10, α = 1, γ = 0.1.
inline core::Scenario PaperScenario1() {
  core::Scenario s;
  s.name = "paper-scenario-1";
  core::Shadowee prey;
  prey.id = "shadowee";
  prey.initial_position = {25.0, 0.0};
  prey.target = {20.0, 25.0};
  prey.target_radius = 0.5;
  prey.gains = {1.0, 1.0, 0.1, {10.0, 10.0}};
  core::Shadower hunter;
  hunter.id = "shadower";
  hunter.focal_point = {0.0, 0.0};
  hunter.chases = 0;
  hunter.initial_r = 10.0;
  hunter.initial_theta = 0.0;
  hunter.gains = {1.0, 1.0, 0.1, {10.0, 10.0}};
  s.shadowees.push_back(prey);
  s.shadowers.push_back(hunter);
  s.capture_radius = 0.5;
  s.integration.step_s = 0.01;
  s.integration.t_max_s = 200.0;
  return s;
}

/// Scenario 2: x(0) = (0, 25, 10, π/2), target (25, 5), obstacle (10, 17) radius 2, β = 1.
inline core::Scenario PaperScenario2() {
  core::Scenario s = PaperScenario1();
  s.name = "paper-scenario-2";
  s.shadowees[0].initial_position = {0.0, 25.0};
  s.shadowees[0].target = {25.0, 5.0};
  s.shadowers[0].initial_theta = M_PI / 2.0;
  s.obstacles.push_back({"obstacle", {10.0, 17.0}, 2.0});
  return s;
}

}  // namespace mocam::testing
