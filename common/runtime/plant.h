#pragma once

/// @file
/// The seam between a robot's controller and its body. An agent computes a world-frame velocity
/// command from (6) and hands it to its Plant; the Plant reports the measured position. The
/// simulated plant integrates the command exactly; a real robot's plant forwards the command to
/// the robot's driver (velocity in, measured pose out) without any change to the control code.

#include "common/core/scenario.h"

namespace mocam::runtime {

using core::Vec2;

class Plant {
 public:
  virtual ~Plant() = default;
  /// The measured position, m, world frame.
  virtual Vec2 Position() const = 0;
  /// Applies the world velocity command `velocity` (m/s) for `dt_s` seconds of scenario time.
  virtual void Command(const Vec2& velocity, double dt_s) = 0;
};

/// A point mass that moves exactly as commanded: z ← z + v dt (exact for a constant command).
class SimulatedPlant final : public Plant {
 public:
  explicit SimulatedPlant(const Vec2& position) : position_(position) {}
  Vec2 Position() const override { return position_; }
  void Command(const Vec2& velocity, double dt_s) override { position_ += velocity * dt_s; }

 private:
  Vec2 position_;
};

}  // namespace mocam::runtime
