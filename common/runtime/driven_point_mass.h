#pragma once

/// @file
/// The robot body of `mocam driver`, the simulated robot driver (the stand-in for a real robot
/// behind the driver seam, docs/DDS.md "Robot drivers"): a point mass in the world frame that
/// follows the latest velocity command, optionally through a first-order lag and a speed
/// limit, and stops when commands stop. Pure: the DDS shell (services/dds/driver_service.cc)
/// feeds it commands and wall-clock time and publishes its position.

#include <cmath>
#include <optional>
#include <stdexcept>

#include "common/core/controller.h"
#include "common/core/scenario.h"

namespace mocam::runtime {

class DrivenPointMass {
 public:
  struct Options {
    /// Time constant τ of the first-order lag v̇ = (c − v) / τ, s of wall clock; 0: none (the
    /// velocity is the command at once).
    double lag_s = 0.0;
    /// Limit of |c|, m/s; a larger command is scaled down uniformly to it. 0: none.
    double max_speed = 0.0;
    /// With no command for this long, s, the command becomes zero (a driver's watchdog: a real
    /// robot must not run on when its controller goes silent). 0: never.
    double command_timeout_s = 0.0;
  };

  /// Throws std::invalid_argument for a negative or non-finite option or position.
  DrivenPointMass(const core::Vec2& position, const Options& options)
      : options_(options), position_(position) {
    if (!position.allFinite()) throw std::invalid_argument("start position is not finite");
    for (double v : {options.lag_s, options.max_speed, options.command_timeout_s}) {
      if (!std::isfinite(v) || v < 0) {
        throw std::invalid_argument("lag, max speed and command timeout must be finite and >= 0");
      }
    }
  }

  /// A new velocity command, m/s, world frame, at wall time `t_s`. A non-finite command is
  /// ignored (returns false) and the previous one stays in force until the watchdog.
  bool SetCommand(const core::Vec2& velocity, double t_s) {
    if (!velocity.allFinite()) return false;
    command_ = core::ApplySpeedLimit(velocity, options_.max_speed > 0
                                                   ? std::optional<double>(options_.max_speed)
                                                   : std::nullopt);
    commanded_at_s_ = t_s;
    has_command_ = true;
    return true;
  }

  /// Advances from wall time `t_s` − `dt_s` to `t_s`. The command is constant over the interval,
  /// so the lag is integrated exactly: v(t) = c + (v₀ − c) e^{−t/τ}, and
  /// z(t) = z₀ + c t + (v₀ − c) τ (1 − e^{−t/τ}); without lag z ← z + c dt.
  void Advance(double t_s, double dt_s) {
    if (dt_s <= 0) return;
    if (has_command_ && options_.command_timeout_s > 0 &&
        t_s - commanded_at_s_ > options_.command_timeout_s) {
      command_.setZero();
      has_command_ = false;
      timed_out_ = true;
    }
    if (options_.lag_s <= 0) {
      velocity_ = command_;
      position_ += command_ * dt_s;
      return;
    }
    const double decay = std::exp(-dt_s / options_.lag_s);
    const core::Vec2 dv = velocity_ - command_;
    position_ += command_ * dt_s + dv * (options_.lag_s * (1.0 - decay));
    velocity_ = command_ + dv * decay;
  }

  const core::Vec2& position() const { return position_; }
  const core::Vec2& velocity() const { return velocity_; }
  const core::Vec2& command() const { return command_; }
  /// True once (and until the next command) the watchdog has zeroed the command.
  bool timed_out() const { return timed_out_ && !has_command_; }

 private:
  Options options_;
  core::Vec2 position_;
  core::Vec2 velocity_{0, 0};
  core::Vec2 command_{0, 0};
  double commanded_at_s_ = 0.0;
  bool has_command_ = false;
  bool timed_out_ = false;
};

}  // namespace mocam::runtime
