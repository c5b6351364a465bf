#pragma once

/// @file
/// The exact motion of a differential drive's axle over a period with its forward speed v and
/// turn rate ω held (docs/MATH.md F): shared by the in-agent SimulatedUnicycle and the
/// differential drive of `mocam robot` (runtime::DifferentialDrive), so that both move alike.

#include <cmath>

#include "common/core/scenario.h"

namespace mocam::runtime {

/// Moves the axle (`axle`, `heading` ψ) for `dt_s` at (v, ω) = (`v`, `omega`): the chord of the
/// arc, v dt sinc(ω dt / 2) along ψ + ω dt / 2, then ψ += ω dt. Exact for every ω, and free of
/// the 1/ω of the textbook form as ω → 0.
inline void MoveOnArc(double v, double omega, double dt_s, core::Vec2* axle, double* heading) {
  const double turn = omega * dt_s;
  const double half = 0.5 * turn;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  *axle += (v * dt_s * sinc) * core::UnitVector(*heading + half);
  *heading += turn;
}

}  // namespace mocam::runtime
