#include "common/core/state.h"

namespace mocam::core {

StateLayout::StateLayout(const Scenario& scenario)
    : StateLayout(scenario.num_shadowees(), scenario.num_shadowers()) {
  for (int i = 0; i < num_robots(); ++i) {
    if (BodyOf(scenario, i).kinematics != Kinematics::kUnicycle) continue;
    if (heading_slot_.empty()) heading_slot_.assign(Idx(num_robots()), -1);
    heading_slot_[Idx(i)] = num_unicycles_++;
  }
}

RobotBody BodyOf(const Scenario& scenario, int robot) {
  RobotBody body;
  const auto fill = [&body](const auto& r) {
    body.kinematics = r.kinematics;
    body.max_speed = r.max_speed;
    if (r.kinematics == Kinematics::kUnicycle) body.unicycle = &r.unicycle;
  };
  if (robot < scenario.num_shadowees()) {
    fill(scenario.shadowees[Idx(robot)]);
  } else {
    fill(scenario.shadowers[Idx(robot - scenario.num_shadowees())]);
  }
  return body;
}

StateVector InitialState(const Scenario& scenario) {
  const StateLayout layout(scenario);
  StateVector x(layout.size());
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    const Vec2& p0 = scenario.shadowees[static_cast<std::size_t>(k)].initial_position;
    x[layout.p(k)] = p0.x();
    x[layout.p(k) + 1] = p0.y();
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Shadower& s = scenario.shadowers[static_cast<std::size_t>(j)];
    x[layout.r(j)] = s.initial_r;
    x[layout.theta(j)] = s.initial_theta;
  }
  return x;
}

void RobotPositions(const Scenario& scenario, const StateVector& x, std::vector<Vec2>* z) {
  const StateLayout layout(scenario);
  z->resize(static_cast<std::size_t>(layout.num_robots()));
  for (int k = 0; k < layout.num_shadowees(); ++k) {
    (*z)[static_cast<std::size_t>(k)] = Vec2(x[layout.p(k)], x[layout.p(k) + 1]);
  }
  for (int j = 0; j < layout.num_shadowers(); ++j) {
    const Vec2& f = scenario.shadowers[static_cast<std::size_t>(j)].focal_point;
    // q_j = f_j + r_j e(θ_j)  (Section II of the paper)
    (*z)[static_cast<std::size_t>(layout.shadower_robot(j))] =
        f + x[layout.r(j)] * UnitVector(x[layout.theta(j)]);
  }
}

}  // namespace mocam::core
