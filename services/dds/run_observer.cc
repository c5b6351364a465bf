#include "services/dds/run_observer.h"

#include <algorithm>
#include <chrono>

#include "common/core/robot_ids.h"
#include "common/core/simulator.h"
#include "services/dds/admission_report.h"

namespace mocam::services {

namespace {

/// Real time: a robot is interpolated between two of its samples at most this many of its
/// control periods apart; farther apart (lost, killed, starved, cut off) it is missing.
constexpr double kMaxSpanPeriods = 3.0;

}  // namespace

RunObserver::RunObserver(const dds::ScenarioAndRun& run)
    : run_(run),
      L_(run.scenario),
      filter_(run.scenario, {run.run.run_id, run.run.stale_timeout, {}}),
      steps_(run.scenario) {
  if (!lockstep()) {
    // Scenario seconds: a control period is time_scale / rate; a row waits for a robot as long
    // as it may be silent before it counts as stale.
    const double period_s = run.run.time_scale / run.run.control_rate_hz;
    const double max_span_s = kMaxSpanPeriods * period_s;
    const double wait_s =
        std::max(max_span_s,
                 std::chrono::duration<double>(run.run.stale_timeout).count() * run.run.time_scale);
    rows_.emplace(run.scenario, run.scenario.integration.record_interval_s, max_span_s, wait_s);
  }
}

std::optional<runtime::RobotSample> RunObserver::OnState(const StateArrival& arrival) {
  const dds::RobotStateSample wire = dds::FromMessage(arrival.data);
  if (!filter_.Admit(wire, dds::ToOrigin(arrival.meta, arrival.topic_robot_id)).accepted()) {
    return std::nullopt;
  }
  const runtime::RobotSample sample =
      dds::ToRobotSample(arrival.data, core::RobotIndex(run_.scenario, wire.robot_id));
  if (rows_) {
    rows_->Add(sample);
  } else {
    steps_.Add(sample);
  }
  return sample;
}

bool RunObserver::OnWriterLost(const WriterLost& lost) { return filter_.OnWriterLost(lost.writer); }

bool RunObserver::EndsRun(const core::InstantMeasures& m, std::uint64_t step, double t_s) const {
  const core::IntegrationOptions& opt = run_.scenario.integration;
  if (m.converged() && opt.stop_when_converged) return true;
  if (m.stalled && opt.stop_when_stalled) return true;
  if (lockstep()) return step >= core::FixedStepCount(opt);
  return t_s >= opt.t_max_s;
}

std::string RunObserver::AdmissionReport() const {
  return services::AdmissionReport(filter_.accepted(), filter_.rejected(), "robot");
}

}  // namespace mocam::services
