#include "common/io/summary_json.h"

#include <fstream>
#include <stdexcept>

#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/io/io_error.h"

namespace mocam::io {
namespace {

nlohmann::ordered_json OrNull(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json OrNull(const std::optional<std::size_t>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

/// The robot's commanded peaks against its limits (docs/MATH.md E, F); null where the producer
/// measured none or the robot has no such limit.
template <typename Robot>
void AddCommandedPeak(const Robot& robot, const core::CommandedPeak* peak,
                      nlohmann::ordered_json* entry) {
  const bool unicycle = robot.kinematics == core::Kinematics::kUnicycle;
  (*entry)["kinematics"] = unicycle ? "unicycle" : "holonomic";
  (*entry)["max_commanded_speed"] = peak ? nlohmann::ordered_json(peak->speed) : nullptr;
  (*entry)["max_speed"] = OrNull(robot.max_speed);
  (*entry)["max_commanded_turn_rate"] =
      peak && unicycle ? OrNull(peak->turn_rate) : nlohmann::ordered_json(nullptr);
  (*entry)["max_turn_rate"] =
      unicycle ? OrNull(robot.unicycle.max_turn_rate) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string IntegratorName(core::IntegratorKind kind) {
  switch (kind) {
    case core::IntegratorKind::kRk4:
      return "rk4";
    case core::IntegratorKind::kDopri5:
      return "dopri5";
  }
  return "unknown";
}

RunMetadata SimulationMetadata(const core::Scenario& scenario,
                               const core::SimulationResult& result) {
  RunMetadata m;
  m.producer = "simulate";
  m.stop_reason = result.stop_reason;
  m.left_domain = result.left_domain;
  m.integration = scenario.integration;
  m.steps = result.steps;
  m.evaluations = result.evaluations;
  m.measured_at = "integration steps";
  return m;
}

nlohmann::ordered_json SummaryJson(const core::RunSummary& summary, const core::Scenario& scenario,
                                   const RunMetadata& metadata) {
  if (summary.arrival_time.size() != scenario.shadowees.size() ||
      summary.capture_time.size() != scenario.shadowers.size()) {
    throw std::invalid_argument("SummaryJson: the RunSummary is not one of scenario " +
                                scenario.name);
  }
  // Empty: the producer did not measure commanded motion; the peaks are then null.
  const bool has_peaks = !summary.commanded_peak.empty();
  if (has_peaks && summary.commanded_peak.size() != core::Idx(scenario.num_robots())) {
    throw std::invalid_argument("SummaryJson: commanded_peak is not sized for scenario " +
                                scenario.name);
  }
  const auto peak_of = [&](std::size_t robot) {
    return has_peaks ? &summary.commanded_peak[robot] : nullptr;
  };
  const core::IntegrationOptions& o = metadata.integration;
  nlohmann::ordered_json j;
  j["format_version"] = kSummaryFormatVersion;
  j["scenario"] = scenario.name;
  j["producer"] = metadata.producer;
  j["converged"] = summary.converged;
  j["stop_reason"] = metadata.stop_reason;
  j["left_domain"] = metadata.left_domain;
  j["t_end"] = summary.t_end;
  j["final_L"] = summary.final_L;
  j["L_monotone"] = summary.L_expected_monotone ? nlohmann::ordered_json(summary.L_monotone)
                                                : nlohmann::ordered_json(nullptr);
  j["L_monotone_tolerance"] = summary.L_monotone_tolerance;
  j["max_L_increase"] = summary.max_L_increase;
  j["max_ccl_deviation"] = summary.max_ccl_deviation;
  j["min_obstacle_clearance"] = OrNull(summary.min_obstacle_clearance);
  j["min_robot_clearance"] = OrNull(summary.min_robot_clearance);
  j["capture_radius"] = scenario.capture_radius;
  j["stall"] = nullptr;
  if (const std::optional<core::Stall>& stall = summary.stall) {
    nlohmann::ordered_json robots = nlohmann::ordered_json::array();
    for (std::size_t n = 0; n < stall->robots.size(); ++n) {
      robots.push_back({{"id", core::RobotId(scenario, stall->robots[n])},
                        {"position", {stall->positions[n].x(), stall->positions[n].y()}}});
    }
    j["stall"] = {{"t_from", stall->t_from}, {"t", stall->t}, {"L", stall->L}, {"robots", robots}};
  }
  j["gaps"] = nlohmann::ordered_json::array();
  for (const RunMetadata::Gap& g : metadata.gaps) {
    j["gaps"].push_back({{"t_from", g.t_from}, {"t_to", g.t_to}, {"robots", g.robots}});
  }
  j["integrator"] = {
      {"method", IntegratorName(o.method)},
      {"step", o.step_s},
      {"t_max", o.t_max_s},
      {"record_interval", o.record_interval_s},
      {"abs_tol", o.abs_tol},
      {"rel_tol", o.rel_tol},
      {"stop_when_converged", o.stop_when_converged},
      {"stall_time", o.stall_time_s},
      {"stall_speed", o.stall_speed},
      {"stall_L_rate", o.stall_L_rate},
      {"stop_when_stalled", o.stop_when_stalled},
  };
  j["steps"] = OrNull(metadata.steps);
  j["evaluations"] = OrNull(metadata.evaluations);
  j["instants"] = summary.instants;
  j["measured_at"] = metadata.measured_at;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < scenario.shadowees.size(); ++k) {
    const core::Shadowee& se = scenario.shadowees[k];
    nlohmann::ordered_json entry = {{"id", se.id},
                                    {"role", "shadowee"},
                                    {"observed", se.observed},
                                    {"target_radius", se.target_radius},
                                    {"arrival_time", OrNull(summary.arrival_time[k])}};
    AddCommandedPeak(se, peak_of(k), &entry);
    robots.push_back(std::move(entry));
  }
  for (std::size_t n = 0; n < scenario.shadowers.size(); ++n) {
    const core::Shadower& sh = scenario.shadowers[n];
    const auto chased = static_cast<std::size_t>(sh.chases);
    nlohmann::ordered_json entry = {
        {"id", sh.id},
        {"role", "shadower"},
        {"chases", chased < scenario.shadowees.size()
                       ? nlohmann::ordered_json(scenario.shadowees[chased].id)
                       : nlohmann::ordered_json(nullptr)},
        {"capture_time", OrNull(summary.capture_time[n])},
        {"max_ccl_deviation", n < summary.shadower_max_ccl_deviation.size()
                                  ? nlohmann::ordered_json(summary.shadower_max_ccl_deviation[n])
                                  : nlohmann::ordered_json(nullptr)}};
    // docs/MATH.md G: the direction its max_ccl_deviation is measured against; only for a
    // shadower at infinity, so that other summaries keep their keys.
    if (sh.at_infinity()) {
      entry["focal_direction"] = {sh.focal_direction->x(), sh.focal_direction->y()};
    }
    AddCommandedPeak(sh, peak_of(scenario.shadowees.size() + n), &entry);
    robots.push_back(std::move(entry));
  }
  j["robots"] = std::move(robots);
  return j;
}

void WriteJsonFile(const std::string& path, const nlohmann::ordered_json& document) {
  std::ofstream out(path, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out.is_open()) throw IoError(path + ": cannot create the file");
  // Non-finite numbers (impossible in a RunSummary of a run inside D) would become null.
  out << document.dump(2) << '\n';
  out.flush();
  if (!out) throw IoError(path + ": cannot write the file");
}

}  // namespace mocam::io
