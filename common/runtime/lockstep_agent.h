#pragma once

/// @file
/// One robot's share of a lock-step run: the classical RK4 step of the generalised kinematics
/// (1) with the inputs (6), computed by the robot from its own state and the stage points of the
/// robots it needs (docs/MATH.md C), so that the distributed run equals core::Simulate with the
/// same step to rounding.
///
/// Protocol, per step n and stage s = 0..3 (stage points X^{n,0} = x_n, X^{n,1} = x_n + h/2 k0,
/// X^{n,2} = x_n + h/2 k1, X^{n,3} = x_n + h k2; x_{n+1} = x_n + h (k0 + 2k1 + 2k2 + k3) / 6):
///  1. every robot publishes its stage point X^{n,s} (with its input at the previous stage point);
///  2. with X^{n,s} of every robot it needs (LockstepPeers), a robot computes its input u^{n,s}
///     (ShareInput) and its rate: a shadowee's is k^s = u^{n,s}; a shadower's (ṙ, θ̇) of (1)
///     also needs its shadowee's scaled u^{n,s}, which the shadower evaluates itself (ShareInput
///     for its shadowee, on the stage points of the robots that share reads) and which also sets
///     its own speed-limit scale (docs/MATH.md E); a unicycle's heading rate is
///     ψ̇ = ż · e⊥(ψ) / ℓ from its own control-point velocity ż at the stage point (MATH.md F);
///  3. it forms its next stage point (or x_{n+1}) and publishes it, with u^{n,s} attached.
/// Every sample depends only on samples of the previous stage, so the exchange cannot deadlock,
/// and all robots compute a stage at the same time: a stage costs one message from each robot
/// to those that need it, not a round trip.

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/core/controller.h"
#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

/// The robots whose stage points the lock-step agent of `robot` needs: L.RequiredRobots(robot)
/// and, for a shadower, L.RequiredRobots of its shadowee (whose input it evaluates), without
/// `robot` itself; ascending.
std::vector<int> LockstepPeers(const core::LyapunovFunction& L, int robot);

class LockstepAgent {
 public:
  /// `L` must outlive the agent. `robot` is the robot index (shadowees first).
  LockstepAgent(const core::LyapunovFunction& L, int robot);

  /// The first sample: X^{0,0} = x(0) from the scenario.
  RobotSample Start();

  /// Resumes from a committed state x_n (stage 0) this robot published before, e.g. after a
  /// restart. Returns the sample to publish (the same committed state).
  RobotSample Resume(const RobotSample& committed);

  /// The other robots whose samples this agent needs.
  const std::vector<int>& peers() const { return peers_; }

  /// Stores a sample of a peer. Samples of robots that are not peers and samples older than the
  /// current stage are ignored; returns whether it was kept.
  bool Receive(const RobotSample& sample);

  /// If every sample the current stage needs has arrived, computes the stage and returns the
  /// next sample to publish. Returns nullopt while waiting or once finished(). Call again after
  /// each Receive until it returns nullopt.
  std::optional<RobotSample> TryAdvance();

  /// The (step, stage) keys held for `robot`, for diagnostics: "141.2 141.3".
  std::string HeldKeys(int robot) const;

  /// The step that ends at t_max has been committed.
  bool finished() const { return finished_; }
  /// What the agent waits for, for status reports: the first missing peer, or −1.
  int waiting_for() const { return waiting_for_; }
  std::uint64_t step() const { return step_; }
  int stage() const { return stage_; }
  /// The last sample this agent produced.
  const RobotSample& last() const { return last_; }
  /// The samples of the last RK4 step this agent produced (up to 4, oldest first). A stalled
  /// agent publishes them again: a peer that lost one of them (the transport lost it) gets it
  /// back, and receivers store samples by (step, stage), so a repeat changes nothing.
  const std::deque<RobotSample>& recent() const { return recent_; }
  bool outside_domain() const { return outside_domain_; }

 private:
  /// The peer's sample with exactly this key, or null.
  const RobotSample* Find(int robot, std::uint64_t key) const;
  RobotSample MakeSample(const Vec2& own_input) const;
  double StepTime(std::uint64_t n) const;

  const core::LyapunovFunction& L_;
  const core::StateLayout layout_;
  const int robot_;
  const bool is_shadower_;
  const int shadower_index_;  ///< j, or −1
  const int chased_robot_;    ///< σ(j), or −1
  std::vector<int> peers_;
  std::map<int, std::map<std::uint64_t, RobotSample>> inbox_;
  core::ControllerWorkspace ws_;
  core::StateVector x_;  ///< full-size state holding the current stage point of the needed robots

  std::uint64_t step_ = 0;
  std::uint64_t num_steps_ = 0;
  int stage_ = 0;
  Vec2 x_n_{0, 0};  ///< own committed state: p (shadowee) or (r, θ) (shadower)
  Vec2 stage_point_{0, 0};
  Vec2 k_[4];  ///< own stage rates
  /// Unicycle: own heading ψ, its committed value, stage point and stage rates (docs/MATH.md F).
  const bool is_unicycle_;
  double look_ahead_ = 0.0;  ///< ℓ, m (unicycle)
  double psi_n_ = 0.0;
  double psi_stage_ = 0.0;
  double k_psi_[4] = {0.0, 0.0, 0.0, 0.0};
  RobotSample last_;
  std::deque<RobotSample> recent_;
  bool finished_ = false;
  bool outside_domain_ = false;
  int waiting_for_ = -1;
};

}  // namespace mocam::runtime
