#pragma once

/// @file
/// The seam between a robot's controller and its body. An agent computes a world-frame velocity
/// command from (6) and hands it to its Plant; the Plant reports the measured position. The
/// simulated plant integrates the command exactly; a real robot's plant forwards the command to
/// the robot's driver (velocity in, measured pose out) without any change to the control code
/// (services::DriverPlant over DDS; docs/DDS.md, "Robot drivers"). A plant whose measurement is
/// missing or too old is not Fresh: the agent then holds still, as for a stale peer.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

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
  /// True if Position() is a current measurement. Otherwise false, with `why` (if not null) set
  /// to a short reason naming what is missing or how old it is (published as the hold reason).
  virtual bool Fresh(std::string* why) const = 0;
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

/// The freshness rule of a measured plant (services::DriverPlant): a measurement `age_s` old
/// (wall clock; nullopt: none received yet) is fresh if age_s ≤ `timeout_s`. If not, and `why`
/// is not null, `*why` says so about `what` ("pose from the driver of prey"): "no pose from
/// the driver of prey", or "pose from the driver of prey is 812 ms old (timeout 500 ms)".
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
