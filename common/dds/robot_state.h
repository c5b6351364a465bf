#pragma once

/// @file
/// A robot's published state as a plain struct (the DDS-free twin of msg::RobotState), the
/// form the admission filter and the services work with. conversions.h maps it to and from
/// the wire type; the enum values equal the IDL constants (checked there).

#include <cstdint>
#include <string>

#include "common/core/scenario.h"

namespace mocam::dds {

/// RobotState.role: the kind of robot (IDL ROLE_*).
enum class RobotRole : std::uint8_t {
  kShadowee = 0,
  kShadower = 1,
};

/// RobotState.health (IDL HEALTH_*).
enum class Health : std::uint8_t {
  kOk = 0,            ///< controller ran on admitted, fresh inputs
  kHoldingStale = 1,  ///< holding still: a needed input is missing or older than the stale timeout
};

/// RobotState.stage value of a committed step x(t_n); 0..3 are the RK4 stages of step n.
inline constexpr std::uint8_t kStageCommitted = 255;

/// One state sample of one robot (msg::RobotState without DDS types). Units as the IDL.
struct RobotStateSample {
  std::string robot_id;  ///< the robot this state is of
  RobotRole role = RobotRole::kShadowee;
  std::uint64_t run_id = 0;              ///< Scenario run_id
  std::uint64_t incarnation = 0;         ///< random per process start (RandomIncarnation())
  std::uint64_t sequence_number = 0;     ///< strictly increasing per incarnation, from 1
  std::uint64_t step = 0;                ///< integration step index n
  std::uint8_t stage = kStageCommitted;  ///< RK4 stage 0..3 of step n, or kStageCommitted
  double t = 0.0;                        ///< scenario time, s
  core::Vec2 position{0.0, 0.0};         ///< p_k or q_j, m, world
  core::Vec2 velocity{0.0, 0.0};         ///< actual velocity, m/s, world
  core::Vec2 control{0.0, 0.0};          ///< u of (6) after the speed limit, m/s, world
  double r = 0.0;                        ///< shadower r_j, m (shadowee: 0)
  double theta = 0.0;                    ///< shadower θ_j, rad (shadowee: 0)
  double heading = 0.0;                  ///< unicycle ψ, rad (holonomic: 0)
  std::int64_t stamp_unix_ns = 0;        ///< wall clock at publication, ns since the epoch
  Health health = Health::kOk;
  std::string reason;  ///< ≤ 128 characters; why health is not kOk

  bool operator==(const RobotStateSample& o) const {
    return robot_id == o.robot_id && role == o.role && run_id == o.run_id &&
           incarnation == o.incarnation && sequence_number == o.sequence_number && step == o.step &&
           stage == o.stage && t == o.t && position == o.position && velocity == o.velocity &&
           control == o.control && r == o.r && theta == o.theta && heading == o.heading &&
           stamp_unix_ns == o.stamp_unix_ns && health == o.health && reason == o.reason;
  }
};

/// A fresh non-zero incarnation number for this process run (std::random_device, so two
/// starts of the same agent differ).
std::uint64_t RandomIncarnation();

}  // namespace mocam::dds
