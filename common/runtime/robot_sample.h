#pragma once

/// @file
/// One robot's published state as the runtime sees it: a received DDS sample after admission
/// (finite, known robot, in order, from the right process), or a sample about to be published.

#include <cstdint>

#include "common/core/scenario.h"

namespace mocam::runtime {

using core::Vec2;

struct RobotSample {
  int robot = -1;          ///< robot index in the scenario (shadowees first)
  std::uint64_t step = 0;  ///< integration step n
  /// Lock-step: the RK4 stage s = 0..3 whose stage point X^{n,s} `position`/`r`/`theta` hold
  /// (s = 0 is the committed state x_n). Real time: always 0.
  int stage = 0;
  double t_s = 0.0;      ///< scenario time of the state, s
  Vec2 position{0, 0};   ///< z: p_k or q_j, m, world
  double r = 0.0;        ///< shadower: r_j, m
  double theta = 0.0;    ///< shadower: θ_j, rad
  double heading = 0.0;  ///< unicycle: ψ, rad (docs/MATH.md F); 0 for a holonomic robot
  /// Lock-step: the robot's input u of (6) at its previous stage point (zero in the very first
  /// sample). Real time: the input applied over the last period. m/s, world.
  Vec2 input{0, 0};
  Vec2 velocity{
      0, 0};  ///< the robot's world velocity, m/s (real time; lock-step: q̇/ṗ at the previous stage)

  /// Key ordering samples of one robot: 4 n + s.
  std::uint64_t key() const { return 4 * step + static_cast<std::uint64_t>(stage); }
};

}  // namespace mocam::runtime
