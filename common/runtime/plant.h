#pragma once

/// @file
/// The seam between a robot's controller and its body. An agent computes a world-frame velocity
/// command from (6) and hands it to its Plant; the Plant reports the measured position. The
/// simulated plants integrate the command exactly (a point mass; a unicycle with its (v, ω) held
/// over the period, docs/MATH.md F); a real robot's plant forwards the command to
/// the robot over ROS 2 topics (velocity in, measured pose out) without any change to the control
/// code (services::Ros2Plant over DDS; docs/DDS.md, "Robot drivers"). A plant whose measurement is
/// missing or too old is not Fresh: the agent then holds still, as for a stale peer.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "common/core/scenario.h"
#include "common/core/speed_limits.h"
#include "common/runtime/arc_motion.h"

namespace mocam::runtime {

using core::Vec2;

class Plant {
 public:
  virtual ~Plant() = default;
  /// Takes the measurement a control period works on: Position(), Heading(), Fresh() and the
  /// conversion inside Command() (a unicycle's (v, ω) at that heading) refer to it until the next
  /// call, so that a period's command is formed and sent at one heading even while new poses
  /// arrive. The simulated plants are their own measurement: nothing to take.
  virtual void Measure() {}
  /// The measured position, m, world frame: a unicycle's control point z (docs/MATH.md F).
  virtual Vec2 Position() const = 0;
  /// The measured heading ψ, rad, of a unicycle; 0 for a point mass.
  virtual double Heading() const { return 0.0; }
  /// Applies the world velocity command `velocity` (m/s; of the control point for a unicycle)
  /// for `dt_s` seconds of scenario time.
  virtual void Command(const Vec2& velocity, double dt_s) = 0;
  /// True if Position() is a current measurement. Otherwise false, with `why` (if not null) set
  /// to a short reason naming what is missing or how old it is (published as the hold reason).
  virtual bool Fresh(std::string* why) const = 0;
  /// A robot mocam does not command (`plant: observed`, a shadowee moving on its own): the
  /// velocity it is measured to move at, m/s, world. nullopt (the default) for a commanded robot.
  virtual std::optional<Vec2> ObservedVelocity() const { return std::nullopt; }
};

/// A point mass that moves exactly as commanded: z ← z + v dt (exact for a constant command).
class SimulatedPlant final : public Plant {
 public:
  explicit SimulatedPlant(const Vec2& position) : position_(position) {}
  Vec2 Position() const override { return position_; }
  void Command(const Vec2& velocity, double dt_s) override { position_ += velocity * dt_s; }
  /// The simulated plant is its own measurement: always fresh.
  bool Fresh(std::string* /*why*/) const override { return true; }

 private:
  Vec2 position_;
};

/// A differential drive (docs/MATH.md F): pose (x, y, ψ) of its wheel axle, reported as its
/// control point z = (x, y) + ℓ e(ψ) and heading ψ. A command u, the wanted velocity of z, is
/// turned into the forward speed and turn rate (v, ω) = (u · e(ψ), u · e⊥(ψ) / ℓ) at the heading
/// at the period start (core::UnicycleCommandFor), so that ż = u at that instant; (v, ω) are held
/// for the period, as a wheel controller would, and the pose is integrated exactly on the arc.
/// Limits that hold for u at ψ therefore hold for (v, ω) over the whole period.
class SimulatedUnicycle final : public Plant {
 public:
  /// `control_point` z(0), `heading` ψ(0), look-ahead `look_ahead` ℓ > 0.
  SimulatedUnicycle(const Vec2& control_point, double heading, double look_ahead)
      : axle_(control_point - look_ahead * core::UnitVector(heading)),
        heading_(heading),
        look_ahead_(look_ahead) {}
  Vec2 Position() const override { return axle_ + look_ahead_ * core::UnitVector(heading_); }
  double Heading() const override { return heading_; }
  void Command(const Vec2& velocity, double dt_s) override {
    command_ = core::UnicycleCommandFor(velocity, heading_, look_ahead_);
    MoveOnArc(command_.v, command_.omega, dt_s, &axle_, &heading_);
  }
  /// The simulated plant is its own measurement: always fresh.
  bool Fresh(std::string* /*why*/) const override { return true; }
  /// The forward speed and turn rate of the last command, m/s and rad/s.
  const core::UnicycleCommand& last_command() const { return command_; }

 private:
  Vec2 axle_;
  double heading_;
  double look_ahead_;
  core::UnicycleCommand command_;
};

/// The freshness rule of a measured plant (services::Ros2Plant): a measurement `age_s` old
/// (wall clock; nullopt: none received yet) is fresh if age_s ≤ `timeout_s`. If not, and `why`
/// is not null, `*why` says so about `what` ("pose of prey on /prey/odom"): "no pose of prey on
/// /prey/odom", or "pose of prey on /prey/odom is 812 ms old (timeout 500 ms)".
inline bool MeasurementFresh(std::optional<double> age_s, double timeout_s, const std::string& what,
                             std::string* why) {
  if (age_s && *age_s <= timeout_s) return true;
  if (why != nullptr) {
    std::ostringstream out;
    if (!age_s) {
      out << "no " << what;
    } else {
      out << what << " is " << std::lround(*age_s * 1e3) << " ms old (timeout "
          << std::lround(timeout_s * 1e3) << " ms)";
    }
    *why = out.str();
  }
  return false;
}

}  // namespace mocam::runtime
