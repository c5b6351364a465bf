#pragma once

/// @file
/// One robot's control period in a real-time run: each agent runs at its own rate on the
/// freshest admitted states of the robots it needs (docs/MATH.md C), commands its Plant, and holds
/// still (zero velocity) while a needed state is missing or stale, or while its Plant's own
/// measured position is not Fresh (a ROS 2 robot whose pose is missing or stale). An observed
/// robot (Plant::ObservedVelocity, a shadowee mocam does not command) is not controlled: its
/// sample is its measured position with its measured velocity, zero while its pose is stale.
///
/// A shadower keeps to its camouflage constraint line in the bearing form of docs/MATH.md C: its
/// new angle is the bearing from f_j of its shadowee's latest position, extrapolated with the
/// shadowee's published velocity over the sample's age and the period, so it cannot drift; its
/// new distance integrates ṙ = u_j · e(θ_j) of (1). L(t) is then non-increasing only within a
/// tolerance that grows with the delays (measured by the tests).
///
/// Every command is within the robot's limits (docs/MATH.md E, F) at its heading at the period
/// start: a shadowee's input carries its scale; a shadower's bearing-form command, which follows
/// its shadowee's last published motion, is scaled down uniformly to its limits when it would
/// exceed them. A unicycle's plant turns the command into (v, ω) at that heading and holds them
/// over the period (SimulatedUnicycle), so they stay within limits throughout.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/core/controller.h"
#include "common/runtime/plant.h"
#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

/// The freshest admitted sample of a peer, how old it is, and whether its writer was lost.
struct PeerState {
  RobotSample sample;
  double age_s = 0.0;        ///< wall-clock age of the sample at this tick, s
  bool source_lost = false;  ///< its writer was lost (dds::StateFilter::SourceLost)
};

/// The robots whose states the real-time agent of `robot` reads: L.RequiredRobots(robot)
/// without `robot` itself, ascending.
std::vector<int> RealtimePeers(const core::LyapunovFunction& L, int robot);

class RealtimeAgent {
 public:
  /// `L` and `plant` must outlive the agent. A peer state older than `stale_timeout_s` (wall
  /// clock) or whose source was lost is absent (core::ClassifyPeerInput). `time_scale` converts
  /// wall seconds to scenario seconds.
  RealtimeAgent(const core::LyapunovFunction& L, int robot, Plant* plant, double stale_timeout_s,
                double time_scale);

  const std::vector<int>& peers() const { return peers_; }

  struct Tick {
    RobotSample sample;    ///< the state to publish after the period
    bool holding = false;  ///< the robot held still this period
    std::string reason;    ///< why it held ("" when not)
  };

  /// One control period of `dt_s` seconds of scenario time starting at scenario time `t_s`:
  /// the returned sample holds the state at t_s and the velocity commanded until t_s + dt_s.
  /// `latest(peer)` returns the freshest admitted sample of a peer, or nullopt.
  Tick Step(const std::function<std::optional<PeerState>(int peer)>& latest, double t_s,
            double dt_s);

  /// The current sample (measured position, last input), without a control step.
  RobotSample Current(double t_s) const;

 private:
  const core::LyapunovFunction& L_;
  const core::StateLayout layout_;
  const int robot_;
  const bool is_shadower_;
  const int shadower_index_;
  Plant* plant_;
  const double stale_timeout_s_;
  const double time_scale_;
  std::vector<int> peers_;
  core::ControllerWorkspace ws_;
  core::StateVector x_;
  std::uint64_t step_ = 0;
  Vec2 last_input_{0, 0};
  Vec2 last_velocity_{0, 0};
};

}  // namespace mocam::runtime
