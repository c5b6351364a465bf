#include "common/runtime/lockstep_agent.h"

#include <set>

#include "common/core/index.h"
#include "common/core/kinematics.h"
#include "common/core/simulator.h"

namespace mocam::runtime {
namespace {

/// Stage-point coefficients of the classical RK4 tableau: X^{n,s} = x_n + c_s h k_{s−1}.
constexpr double kStageC[4] = {0.0, 0.5, 0.5, 1.0};
/// Weights b of the final combination, formed as Boost.Odeint's runge_kutta4 forms them.
const double kWeightB[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

}  // namespace

std::vector<int> LockstepPeers(const core::LyapunovFunction& L, int robot) {
  std::set<int> peers(L.RequiredRobots(robot).begin(), L.RequiredRobots(robot).end());
  const core::StateLayout layout(L.scenario());
  if (layout.is_shadower(robot)) {
    const int chased = L.scenario().shadowers[core::Idx(robot - layout.num_shadowees())].chases;
    peers.insert(L.RequiredRobots(chased).begin(), L.RequiredRobots(chased).end());
  }
  peers.erase(robot);
  return {peers.begin(), peers.end()};
}

LockstepAgent::LockstepAgent(const core::LyapunovFunction& L, int robot)
    : L_(L),
      layout_(L.scenario()),
      robot_(robot),
      is_shadower_(layout_.is_shadower(robot)),
      shadower_index_(is_shadower_ ? robot - layout_.num_shadowees() : -1),
      chased_robot_(is_shadower_ ? L.scenario().shadowers[core::Idx(shadower_index_)].chases : -1),
      ws_(L.num_robots()),
      x_(layout_.size(), 0.0),
      is_unicycle_(layout_.is_unicycle(robot)) {
  if (is_unicycle_) look_ahead_ = core::BodyOf(L.scenario(), robot).unicycle->look_ahead;
  peers_ = LockstepPeers(L, robot);
  num_steps_ = core::FixedStepCount(L.scenario().integration);
}

double LockstepAgent::StepTime(std::uint64_t n) const {
  return core::FixedStepTime(L_.scenario().integration, n);
}

RobotSample LockstepAgent::Start() {
  const core::StateVector x0 = core::InitialState(L_.scenario());
  RobotSample committed;
  committed.robot = robot_;
  if (is_shadower_) {
    committed.r = x0[layout_.r(shadower_index_)];
    committed.theta = x0[layout_.theta(shadower_index_)];
  } else {
    committed.position = Vec2(x0[layout_.p(robot_)], x0[layout_.p(robot_) + 1]);
  }
  if (is_unicycle_) committed.heading = x0[layout_.heading(robot_)];
  return Resume(committed);
}

RobotSample LockstepAgent::Resume(const RobotSample& committed) {
  step_ = committed.step;
  stage_ = 0;
  x_n_ = is_shadower_ ? Vec2(committed.r, committed.theta) : committed.position;
  stage_point_ = x_n_;
  psi_n_ = is_unicycle_ ? committed.heading : 0.0;
  psi_stage_ = psi_n_;
  finished_ = step_ >= num_steps_;
  const std::uint64_t key = 4 * step_;
  for (auto& [robot, samples] : inbox_) samples.erase(samples.begin(), samples.lower_bound(key));
  last_ = MakeSample(committed.input);
  last_.velocity = committed.velocity;
  recent_.assign(1, last_);
  return last_;
}

bool LockstepAgent::Receive(const RobotSample& sample) {
  bool is_peer = false;
  for (int p : peers_) is_peer = is_peer || p == sample.robot;
  if (!is_peer || sample.key() < 4 * step_ + static_cast<std::uint64_t>(stage_)) return false;
  inbox_[sample.robot][sample.key()] = sample;
  return true;
}

std::string LockstepAgent::HeldKeys(int robot) const {
  std::string out;
  const auto per_robot = inbox_.find(robot);
  if (per_robot == inbox_.end()) return "none";
  for (const auto& [key, sample] : per_robot->second) {
    if (!out.empty()) out += " ";
    out += std::to_string(key / 4) + "." + std::to_string(key % 4);
  }
  return out.empty() ? "none" : out;
}

const RobotSample* LockstepAgent::Find(int robot, std::uint64_t key) const {
  const auto per_robot = inbox_.find(robot);
  if (per_robot == inbox_.end()) return nullptr;
  const auto it = per_robot->second.find(key);
  return it == per_robot->second.end() ? nullptr : &it->second;
}

RobotSample LockstepAgent::MakeSample(const Vec2& own_input) const {
  RobotSample s;
  s.robot = robot_;
  s.step = step_;
  s.stage = stage_;
  const double t_n = StepTime(step_);
  s.t_s = t_n + kStageC[stage_] * (StepTime(step_ + 1) - t_n);
  if (is_shadower_) {
    s.r = stage_point_.x();
    s.theta = stage_point_.y();
    s.position = L_.scenario().shadowers[core::Idx(shadower_index_)].focal_point +
                 s.r * core::UnitVector(s.theta);
  } else {
    s.position = stage_point_;
  }
  s.heading = psi_stage_;
  s.input = own_input;
  return s;
}

std::optional<RobotSample> LockstepAgent::TryAdvance() {
  if (finished_ || outside_domain_) return std::nullopt;
  const std::uint64_t key = 4 * step_ + static_cast<std::uint64_t>(stage_);

  // 1. The stage points X^{n,s} of every robot needed, and the own one.
  for (int peer : peers_) {
    const RobotSample* s = Find(peer, key);
    if (s == nullptr) {
      waiting_for_ = peer;
      return std::nullopt;
    }
    if (layout_.is_shadower(peer)) {
      const int j = peer - layout_.num_shadowees();
      x_[layout_.r(j)] = s->r;
      x_[layout_.theta(j)] = s->theta;
    } else {
      x_[layout_.p(peer)] = s->position.x();
      x_[layout_.p(peer) + 1] = s->position.y();
    }
    // A shadowee's scale reads its unicycle chasers' headings (their limits turn with them).
    if (layout_.is_unicycle(peer)) x_[layout_.heading(peer)] = s->heading;
  }
  if (is_shadower_) {
    x_[layout_.r(shadower_index_)] = stage_point_.x();
    x_[layout_.theta(shadower_index_)] = stage_point_.y();
  } else {
    x_[layout_.p(robot_)] = stage_point_.x();
    x_[layout_.p(robot_) + 1] = stage_point_.y();
  }
  if (is_unicycle_) x_[layout_.heading(robot_)] = psi_stage_;

  // 2. The own input u^{n,s} of (6) and the own rate k_s of (1).
  core::ControlInput input;
  Vec2 rate;
  Vec2 velocity;
  if (is_shadower_) {
    // θ̇_j of (1), and the shadower's own speed-limit scale (docs/MATH.md E), need the scaled
    // u_σ(j) at this stage point. The shadower evaluates it itself, with ShareInput for σ(j) on
    // the stage points of the robots σ(j)'s share reads (its peers hold them: LockstepPeers):
    // the same function of the same numbers as in σ(j)'s own agent, so the same value, and a
    // stage needs one message from each robot instead of waiting for the shadowee's next
    // sample, which carries u_σ(j) (docs/PERFORMANCE.md).
    core::ControlInput chased;
    if (!core::ShareInput(L_, chased_robot_, x_, &ws_, &chased) ||
        !core::ShareInput(L_, robot_, x_, &ws_, &input, chased.u)) {
      outside_domain_ = true;
      return std::nullopt;
    }
    const core::Shadower& me = L_.scenario().shadowers[core::Idx(shadower_index_)];
    const Vec2 p_chased(x_[layout_.p(chased_robot_)], x_[layout_.p(chased_robot_) + 1]);
    rate = core::ShadowerRates(me, stage_point_.y(), input.u, p_chased, chased.u);
    // q̇ = ṙ e(θ) + r θ̇ e⊥(θ)
    velocity = rate.x() * core::UnitVector(stage_point_.y()) +
               stage_point_.x() * rate.y() * core::UnitNormal(stage_point_.y());
  } else {
    if (!core::ShareInput(L_, robot_, x_, &ws_, &input)) {
      outside_domain_ = true;
      return std::nullopt;
    }
    rate = input.u;  // (1): ṗ = u
    velocity = rate;
  }
  waiting_for_ = -1;
  k_[stage_] = rate;
  // F: the control point moves at ż = velocity; its heading turns at ψ̇ = ż · e⊥(ψ) / ℓ.
  if (is_unicycle_) k_psi_[stage_] = core::HeadingRate(velocity, psi_stage_, look_ahead_);

  // 3. The next stage point, or x_{n+1} (Boost.Odeint's runge_kutta4 arithmetic).
  const double h = StepTime(step_ + 1) - StepTime(step_);
  if (stage_ < 3) {
    stage_point_ = x_n_ + (kStageC[stage_ + 1] * h) * k_[stage_];
    if (is_unicycle_) psi_stage_ = psi_n_ + (kStageC[stage_ + 1] * h) * k_psi_[stage_];
    ++stage_;
  } else {
    x_n_ = x_n_ + (kWeightB[0] * h) * k_[0] + (kWeightB[1] * h) * k_[1] +
           (kWeightB[2] * h) * k_[2] + (kWeightB[3] * h) * k_[3];
    stage_point_ = x_n_;
    if (is_unicycle_) {
      psi_n_ = psi_n_ + (kWeightB[0] * h) * k_psi_[0] + (kWeightB[1] * h) * k_psi_[1] +
               (kWeightB[2] * h) * k_psi_[2] + (kWeightB[3] * h) * k_psi_[3];
      psi_stage_ = psi_n_;
    }
    ++step_;
    stage_ = 0;
    finished_ = step_ >= num_steps_;
  }
  // Samples of earlier stages are no longer needed.
  const std::uint64_t now = 4 * step_ + static_cast<std::uint64_t>(stage_);
  for (auto& [robot, samples] : inbox_) samples.erase(samples.begin(), samples.lower_bound(now));
  last_ = MakeSample(input.u);
  last_.velocity = velocity;
  recent_.push_back(last_);
  if (recent_.size() > 4) recent_.pop_front();
  return last_;
}

}  // namespace mocam::runtime
