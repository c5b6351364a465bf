#include "services/dds/run_observer.h"

#include <cmath>

#include "common/core/simulator.h"

namespace mocam::services {

RunObserver::RunObserver(const dds::ScenarioAndRun& run)
    : run_(run),
      L_(run.scenario),
      filter_(run.scenario, {run.run.run_id, run.run.stale_timeout, {}}),
      steps_(run.scenario) {}

bool RunObserver::OnState(const StateArrival& arrival) {
  const dds::RobotStateSample wire = dds::FromMessage(arrival.data);
  if (!filter_.Admit(wire, dds::ToOrigin(arrival.meta, arrival.topic_robot_id)).accepted()) {
    return false;
  }
  const runtime::RobotSample sample = FromWire(wire, RobotIndex(run_.scenario, wire.robot_id));
  if (lockstep()) {
    steps_.Add(sample);
  }
  latest_[sample.robot] = sample;
  return true;
}

bool RunObserver::OnWriterLost(const WriterLost& lost) { return filter_.OnWriterLost(lost.writer); }

std::optional<core::StateVector> RunObserver::LatestState() const {
  const core::StateLayout layout(run_.scenario);
  if (static_cast<int>(latest_.size()) < layout.num_robots()) return std::nullopt;
  core::StateVector x(layout.size(), 0.0);
  for (const auto& [robot, s] : latest_) {
    if (layout.is_shadower(robot)) {
      const int j = robot - layout.num_shadowees();
      x[layout.r(j)] = s.r;
      x[layout.theta(j)] = s.theta;
    } else {
      x[layout.p(robot)] = s.position.x();
      x[layout.p(robot) + 1] = s.position.y();
    }
  }
  return x;
}

std::optional<core::StateVector> RunObserver::AlignedLatestState(double* t_s) const {
  const core::StateLayout layout(run_.scenario);
  if (static_cast<int>(latest_.size()) < layout.num_robots()) return std::nullopt;
  double t = latest_.begin()->second.t_s;
  for (const auto& [robot, s] : latest_) t = std::max(t, s.t_s);
  core::StateVector x(layout.size(), 0.0);
  for (const auto& [robot, s] : latest_) {
    const core::Vec2 z = s.position + s.velocity * (t - s.t_s);
    if (layout.is_shadower(robot)) {
      const int j = robot - layout.num_shadowees();
      const core::Vec2 d = z - run_.scenario.shadowers[static_cast<std::size_t>(j)].focal_point;
      x[layout.r(j)] = d.norm();
      x[layout.theta(j)] = std::atan2(d.y(), d.x());
    } else {
      x[layout.p(robot)] = z.x();
      x[layout.p(robot) + 1] = z.y();
    }
  }
  *t_s = t;
  return x;
}

bool RunObserver::EndsRun(const core::InstantMeasures& m, std::uint64_t step, double t_s) const {
  const core::IntegrationOptions& opt = run_.scenario.integration;
  if (m.converged() && opt.stop_when_converged) return true;
  if (lockstep()) return step >= core::FixedStepCount(opt);
  return t_s >= opt.t_max_s;
}

}  // namespace mocam::services
