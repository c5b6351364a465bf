#include "common/runtime/realtime_agent.h"

#include <cmath>
#include <sstream>

#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/core/speed_limits.h"
#include "common/core/staleness.h"

namespace mocam::runtime {
using core::Idx;

std::vector<int> RealtimePeers(const core::LyapunovFunction& L, int robot) {
  std::vector<int> peers;
  for (int i : L.RequiredRobots(robot)) {
    if (i != robot) peers.push_back(i);
  }
  return peers;
}

RealtimeAgent::RealtimeAgent(const core::LyapunovFunction& L, int robot, Plant* plant,
                             double stale_timeout_s, double time_scale)
    : L_(L),
      layout_(L.scenario()),
      robot_(robot),
      is_shadower_(layout_.is_shadower(robot)),
      shadower_index_(is_shadower_ ? robot - layout_.num_shadowees() : -1),
      plant_(plant),
      stale_timeout_s_(stale_timeout_s),
      time_scale_(time_scale),
      peers_(RealtimePeers(L, robot)),
      ws_(L.num_robots()),
      x_(layout_.size(), 0.0) {}

RobotSample RealtimeAgent::Current(double t_s) const {
  RobotSample s;
  s.robot = robot_;
  s.step = step_;
  s.t_s = t_s;
  s.position = plant_->Position();
  if (is_shadower_) {
    const Vec2 d = s.position - L_.scenario().shadowers[Idx(shadower_index_)].focal_point;
    s.r = d.norm();
    s.theta = std::atan2(d.y(), d.x());
  }
  s.heading = plant_->Heading();
  s.input = last_input_;
  s.velocity = last_velocity_;
  return s;
}

RealtimeAgent::Tick RealtimeAgent::Step(
    const std::function<std::optional<PeerState>(int peer)>& latest, double t_s, double dt_s) {
  Tick tick;
  const core::Scenario& scenario = L_.scenario();
  std::optional<PeerState> chased;
  // The robot's own measured position first: without it no input can be computed.
  plant_->Measure();
  std::string plant_why;
  if (!plant_->Fresh(&plant_why)) {
    tick.holding = true;
    tick.reason = plant_why.empty() ? "the plant's position is not fresh" : plant_why;
  }
  if (const std::optional<Vec2> observed = plant_->ObservedVelocity()) {
    // A robot mocam does not command moves on its own: its state is the measured one, and its
    // input (ṗ = u of (1)) the velocity it was measured to move at; nothing is computed for it.
    last_input_ = last_velocity_ = tick.holding ? Vec2::Zero() : *observed;
    tick.sample = Current(t_s);
    ++step_;
    return tick;
  }
  for (int peer : peers_) {
    if (tick.holding) break;
    const std::optional<PeerState> state = latest(peer);
    const std::string& id = core::RobotId(scenario, peer);
    const core::PeerInput input =
        state ? core::ClassifyPeerInput(true, state->source_lost,
                                        std::chrono::duration<double>(state->age_s),
                                        std::chrono::duration<double>(stale_timeout_s_))
              : core::PeerInput::kNone;
    if (input == core::PeerInput::kNone || input == core::PeerInput::kSourceLost) {
      tick.holding = true;
      tick.reason = "no state from " + id;
      break;
    }
    if (input == core::PeerInput::kTooOld) {
      std::ostringstream why;
      why << "state from " << id << " is " << std::lround(state->age_s * 1e3) << " ms old (timeout "
          << std::lround(stale_timeout_s_ * 1e3) << " ms)";
      tick.holding = true;
      tick.reason = why.str();
      break;
    }
    const RobotSample& s = state->sample;
    if (layout_.is_shadower(peer)) {
      const int j = peer - layout_.num_shadowees();
      x_[layout_.r(j)] = s.r;
      x_[layout_.theta(j)] = s.theta;
    } else {
      x_[layout_.p(peer)] = s.position.x();
      x_[layout_.p(peer) + 1] = s.position.y();
    }
    // A shadowee's scale reads its unicycle chasers' headings (their limits turn with them).
    if (layout_.is_unicycle(peer)) x_[layout_.heading(peer)] = s.heading;
    if (is_shadower_ && peer == scenario.shadowers[Idx(shadower_index_)].chases) chased = state;
  }

  const Vec2 z = plant_->Position();
  Vec2 command(0, 0);
  if (!tick.holding) {
    core::ControlInput input;
    if (is_shadower_) {
      const core::Shadower& me = scenario.shadowers[Idx(shadower_index_)];
      const Vec2 d = z - me.focal_point;
      x_[layout_.r(shadower_index_)] = d.norm();
      x_[layout_.theta(shadower_index_)] = std::atan2(d.y(), d.x());
    } else {
      x_[layout_.p(robot_)] = z.x();
      x_[layout_.p(robot_) + 1] = z.y();
    }
    const double heading = plant_->Heading();
    if (layout_.is_unicycle(robot_)) x_[layout_.heading(robot_)] = heading;
    // A shadower's scale sees the tangential velocity its shadowee's motion forces on it; in
    // real time that motion is the shadowee's published velocity (docs/MATH.md E).
    const Vec2 u_chased = chased ? chased->sample.velocity : Vec2::Zero();
    if (!core::ShareInput(L_, robot_, x_, &ws_, &input, u_chased)) {
      tick.holding = true;
      tick.reason = "state outside the domain D of L";
    } else if (is_shadower_) {
      const core::Shadower& me = scenario.shadowers[Idx(shadower_index_)];
      const double r = x_[layout_.r(shadower_index_)];
      const double theta = x_[layout_.theta(shadower_index_)];
      // (1): ṙ = u_j · e(θ_j); the angle in the bearing form, at the end of the period.
      const double r_next = r + input.u.dot(core::UnitVector(theta)) * dt_s;
      const Vec2 p_next =
          chased->sample.position + chased->sample.velocity * (chased->age_s * time_scale_ + dt_s);
      const Vec2 bearing = p_next - me.focal_point;
      const Vec2 q_next =
          me.focal_point + r_next * core::UnitVector(std::atan2(bearing.y(), bearing.x()));
      command = (q_next - z) / dt_s;
      // The bearing form moves the shadower with its shadowee as last published; with stale
      // inputs that may ask more than its limits allow: scaled down uniformly to them, which
      // leaves it behind its line for a moment rather than over its limits.
      const double gauge = core::LimitsOf(scenario, robot_, heading).Gauge(command);
      if (gauge > 1.0) command /= gauge;
      last_input_ = input.u;
    } else {
      command = input.u;  // (1): ṗ_k = u_k
      last_input_ = input.u;
    }
  }
  if (tick.holding) last_input_.setZero();
  // The sample is the state at t_s with the velocity commanded for [t_s, t_s + dt]: a receiver
  // extrapolates z + v (t − t_s) exactly for the simulated plant.
  last_velocity_ = command;
  tick.sample = Current(t_s);
  plant_->Command(command, dt_s);
  ++step_;
  return tick;
}

}  // namespace mocam::runtime
