#include "common/core/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/core/index.h"
#include "common/core/robot_ids.h"

namespace mocam::core {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double CclDeviation(const Vec2& f, const Vec2& p, const Vec2& q) {
  const Vec2 line = p - f;
  const double length = line.norm();
  if (length == 0.0) return (q - f).norm();
  // |cross(p − f, q − f)| / |p − f|: distance of q from the line through f and p.
  const Vec2 fq = q - f;
  return std::abs(line.x() * fq.y() - line.y() * fq.x()) / length;
}

double DirectionDeviation(const Vec2& d, const Vec2& p, const Vec2& q) {
  // |cross(d, q − p)| with |d| = 1: distance of q from the line through p with direction d.
  const Vec2 pq = q - p;
  return std::abs(d.x() * pq.y() - d.y() * pq.x());
}

InstantMeasures Measure(const LyapunovFunction& L, const std::vector<Vec2>& z) {
  const Scenario& s = L.scenario();
  const int M = s.num_shadowees();
  InstantMeasures m;
  m.all_arrived = true;
  m.all_captured = true;
  m.target_distance.resize(Idx(M));
  for (int k = 0; k < M; ++k) {
    m.target_distance[Idx(k)] = (z[Idx(k)] - s.shadowees[Idx(k)].target).norm();
    m.all_arrived =
        m.all_arrived && (s.shadowees[Idx(k)].observed ||
                          m.target_distance[Idx(k)] <= s.shadowees[Idx(k)].target_radius);
  }
  m.ccl_deviation.resize(s.shadowers.size());
  m.capture_distance.resize(s.shadowers.size());
  for (int j = 0; j < s.num_shadowers(); ++j) {
    const Shadower& sh = s.shadowers[Idx(j)];
    const Vec2& q = z[Idx(M + j)];
    const Vec2& p = z[Idx(sh.chases)];
    m.ccl_deviation[Idx(j)] = sh.at_infinity() ? DirectionDeviation(*sh.focal_direction, p, q)
                                               : CclDeviation(sh.focal_point, p, q);
    m.capture_distance[Idx(j)] = (q - p).norm();
    m.all_captured = m.all_captured && m.capture_distance[Idx(j)] <= s.capture_radius;
  }
  m.obstacle_clearance.assign(z.size(), kInf);
  for (int i = 0; i < static_cast<int>(z.size()); ++i) {
    const double d =
        i < M ? s.shadowees[Idx(i)].safety_radius : s.shadowers[Idx(i - M)].safety_radius;
    for (const Obstacle& o : s.obstacles) {
      m.obstacle_clearance[Idx(i)] =
          std::min(m.obstacle_clearance[Idx(i)], (z[Idx(i)] - o.center).norm() - o.radius - d);
    }
  }
  m.robot_clearance = kInf;
  for (const LyapunovFunction::Pair& pair : L.pairs()) {
    const auto radius = [&](int i) {
      return i < M ? s.shadowees[Idx(i)].safety_radius : s.shadowers[Idx(i - M)].safety_radius;
    };
    m.robot_clearance = std::min(m.robot_clearance, (z[Idx(pair.a)] - z[Idx(pair.b)]).norm() -
                                                        radius(pair.a) - radius(pair.b));
  }
  return m;
}

std::string DescribeStall(const Scenario& scenario, const Stall& stall) {
  std::ostringstream out;
  out << "stalled at t = " << stall.t << " s (since t = " << stall.t_from << " s), L = " << stall.L
      << "; not done:";
  for (std::size_t n = 0; n < stall.robots.size(); ++n) {
    out << (n == 0 ? " " : ", ") << RobotId(scenario, stall.robots[n]) << " at ("
        << stall.positions[n].x() << ", " << stall.positions[n].y() << ")";
  }
  if (stall.robots.empty()) out << " none";
  return out.str();
}

void RunMonitor::UpdateStall(double t, const std::vector<Vec2>& z, double L_value) {
  const Scenario& s = L_.scenario();
  const IntegrationOptions& o = s.integration;
  const double dt = t - last_t_;
  if (!(dt > 0.0)) return;
  bool still = !last_.converged() && std::abs(L_value - *last_L_) <=
                                         o.stall_L_rate * std::max(1.0, std::abs(L_value)) * dt;
  for (std::size_t i = 0; still && i < z.size(); ++i) {
    still = (z[i] - last_z_[i]).norm() <= o.stall_speed * dt;
  }
  if (!still) {
    stall_from_.reset();
    return;
  }
  if (!stall_from_) stall_from_ = last_t_;
  // A relative margin: the instants are sums of steps, so t - t_from may fall a rounding short.
  if (t - *stall_from_ < o.stall_time_s * (1.0 - 1e-9)) return;
  last_.stalled = true;
  if (summary_.stall) return;
  Stall stall;
  stall.t_from = *stall_from_;
  stall.t = t;
  stall.L = L_value;
  const int M = s.num_shadowees();
  for (int i = 0; i < static_cast<int>(z.size()); ++i) {
    const bool done = i < M ? s.shadowees[Idx(i)].observed ||
                                  last_.target_distance[Idx(i)] <= s.shadowees[Idx(i)].target_radius
                            : last_.capture_distance[Idx(i - M)] <= s.capture_radius;
    if (done) continue;
    stall.robots.push_back(i);
    stall.positions.push_back(z[Idx(i)]);
  }
  summary_.stall = std::move(stall);
}

RunMonitor::RunMonitor(const LyapunovFunction& L, double L_tolerance)
    : L_(L), tolerance_(L_tolerance) {
  summary_.arrival_time.resize(L.scenario().shadowees.size());
  summary_.capture_time.resize(L.scenario().shadowers.size());
  summary_.shadower_max_ccl_deviation.assign(L.scenario().shadowers.size(), 0.0);
  summary_.L_monotone_tolerance = L_tolerance;
  for (const Shadowee& k : L.scenario().shadowees) {
    if (k.observed) summary_.L_expected_monotone = false;
  }
}

const InstantMeasures& RunMonitor::Add(double t, const std::vector<Vec2>& z, double L_value) {
  const Scenario& s = L_.scenario();
  last_ = Measure(L_, z);
  RunSummary& out = summary_;
  ++out.instants;
  out.t_end = t;
  out.final_L = L_value;
  out.converged = last_.converged();
  if (last_L_) {
    const double rise = L_value - *last_L_;
    out.max_L_increase = out.instants == 2 ? rise : std::max(out.max_L_increase, rise);
    if (!(rise <= tolerance_ * std::max(1.0, std::abs(*last_L_)))) out.L_monotone = false;
    UpdateStall(t, z, L_value);
  }
  last_L_ = L_value;
  last_t_ = t;
  last_z_ = z;
  for (std::size_t j = 0; j < last_.ccl_deviation.size(); ++j) {
    const double d = last_.ccl_deviation[j];
    out.max_ccl_deviation = std::max(out.max_ccl_deviation, d);
    out.shadower_max_ccl_deviation[j] = std::max(out.shadower_max_ccl_deviation[j], d);
  }
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    if (!out.arrival_time[k] && last_.target_distance[k] <= s.shadowees[k].target_radius) {
      out.arrival_time[k] = t;
    }
  }
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    if (!out.capture_time[j] && last_.capture_distance[j] <= s.capture_radius) {
      out.capture_time[j] = t;
    }
  }
  if (!s.obstacles.empty()) {
    const double c =
        *std::min_element(last_.obstacle_clearance.begin(), last_.obstacle_clearance.end());
    out.min_obstacle_clearance = std::min(out.min_obstacle_clearance.value_or(kInf), c);
  }
  if (!L_.pairs().empty()) {
    out.min_robot_clearance =
        std::min(out.min_robot_clearance.value_or(kInf), last_.robot_clearance);
  }
  return last_;
}

CommandedPeakMonitor::CommandedPeakMonitor(const Scenario& scenario)
    : layout_(scenario),
      look_ahead_(Idx(scenario.num_robots()), 0.0),
      speed_sq_(Idx(scenario.num_robots()), 0.0),
      turn_rate_(Idx(scenario.num_robots()), 0.0) {
  for (int i = 0; i < scenario.num_robots(); ++i) {
    if (layout_.is_unicycle(i)) look_ahead_[Idx(i)] = BodyOf(scenario, i).unicycle->look_ahead;
  }
  if (!layout_.any_at_infinity()) return;
  chases_.resize(scenario.shadowers.size());
  direction_.assign(scenario.shadowers.size(), Vec2::Zero());
  for (std::size_t j = 0; j < scenario.shadowers.size(); ++j) {
    const Shadower& s = scenario.shadowers[j];
    chases_[j] = s.chases;
    if (s.at_infinity()) direction_[j] = *s.focal_direction;
  }
}

void CommandedPeakMonitor::Add(int robot, const Vec2& z_dot, double heading) {
  double& speed_sq = speed_sq_[Idx(robot)];
  if (!layout_.is_unicycle(robot)) {
    speed_sq = std::max(speed_sq, z_dot.squaredNorm());
    return;
  }
  // F: v = ż · e(ψ), ω = ż · e⊥(ψ) / ℓ.
  const double v = z_dot.dot(UnitVector(heading));
  speed_sq = std::max(speed_sq, v * v);
  turn_rate_[Idx(robot)] = std::max(
      turn_rate_[Idx(robot)], std::abs(z_dot.dot(UnitNormal(heading))) / look_ahead_[Idx(robot)]);
}

void CommandedPeakMonitor::Add(const std::vector<Vec2>& z_dot, const std::vector<double>& heading) {
  for (int i = 0; i < layout_.num_robots(); ++i) {
    Add(i, z_dot[Idx(i)], layout_.is_unicycle(i) ? heading[Idx(i)] : 0.0);
  }
}

void CommandedPeakMonitor::AddClosedLoop(const StateVector& x, const StateVector& dxdt) {
  if (layout_.num_unicycles() == 0) {
    // The holonomic team, at every evaluation of the closed loop: squared speeds only.
    for (int k = 0; k < layout_.num_shadowees(); ++k) {
      const double vx = dxdt[layout_.p(k)];
      const double vy = dxdt[layout_.p(k) + 1];
      speed_sq_[Idx(k)] = std::max(speed_sq_[Idx(k)], vx * vx + vy * vy);
    }
    for (int j = 0; j < layout_.num_shadowers(); ++j) {
      double& speed_sq = speed_sq_[Idx(layout_.shadower_robot(j))];
      if (layout_.at_infinity(j)) {
        speed_sq = std::max(speed_sq, InfinityVelocity(j, dxdt).squaredNorm());
        continue;
      }
      const double r_dot = dxdt[layout_.r(j)];
      const double tangential = x[layout_.r(j)] * dxdt[layout_.theta(j)];      // r θ̇
      speed_sq = std::max(speed_sq, r_dot * r_dot + tangential * tangential);  // e ⟂ e⊥
    }
    return;
  }
  for (int k = 0; k < layout_.num_shadowees(); ++k) {
    const Vec2 p_dot(dxdt[layout_.p(k)], dxdt[layout_.p(k) + 1]);
    if (layout_.is_unicycle(k)) {
      Add(k, p_dot, x[layout_.heading(k)]);
    } else {
      speed_sq_[Idx(k)] = std::max(speed_sq_[Idx(k)], p_dot.squaredNorm());
    }
  }
  for (int j = 0; j < layout_.num_shadowers(); ++j) {
    const int i = layout_.shadower_robot(j);
    if (layout_.at_infinity(j)) {
      const Vec2 q_dot = InfinityVelocity(j, dxdt);
      if (layout_.is_unicycle(i)) {
        Add(i, q_dot, x[layout_.heading(i)]);
      } else {
        speed_sq_[Idx(i)] = std::max(speed_sq_[Idx(i)], q_dot.squaredNorm());
      }
      continue;
    }
    const double r_dot = dxdt[layout_.r(j)];
    const double tangential = x[layout_.r(j)] * dxdt[layout_.theta(j)];  // r θ̇
    if (layout_.is_unicycle(i)) {
      const double theta = x[layout_.theta(j)];
      Add(i, r_dot * UnitVector(theta) + tangential * UnitNormal(theta), x[layout_.heading(i)]);
    } else {
      // |q̇|² = ṙ² + (r θ̇)²: e(θ) ⟂ e⊥(θ).
      speed_sq_[Idx(i)] = std::max(speed_sq_[Idx(i)], r_dot * r_dot + tangential * tangential);
    }
  }
}

Vec2 CommandedPeakMonitor::InfinityVelocity(int j, const StateVector& dxdt) const {
  const int k = chases_[Idx(j)];
  // G: q̇_j = ṗ_σ(j) − ṡ_j d_j.
  return Vec2(dxdt[layout_.p(k)], dxdt[layout_.p(k) + 1]) - dxdt[layout_.s(j)] * direction_[Idx(j)];
}

std::vector<CommandedPeak> CommandedPeakMonitor::peaks() const {
  std::vector<CommandedPeak> out(speed_sq_.size());
  for (int i = 0; i < layout_.num_robots(); ++i) {
    out[Idx(i)].speed = std::sqrt(speed_sq_[Idx(i)]);
    if (layout_.is_unicycle(i)) out[Idx(i)].turn_rate = turn_rate_[Idx(i)];
  }
  return out;
}

}  // namespace mocam::core
