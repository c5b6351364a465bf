#include "services/launcher/run_plan.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace mocam::launcher {
namespace {

/// The derived domains in order.
std::vector<int> DerivedDomains() {
  std::vector<int> domains;
  for (int d = kFirstDerivedDomain; d <= kLastDerivedDomain; ++d) domains.push_back(d);
  return domains;
}

std::optional<int> ParseDomain(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 0 || value > kMaxDomainId) return std::nullopt;
  return value;
}

}  // namespace

std::string AgentName(const std::string& robot_id) { return "agent " + robot_id; }

std::string RobotName(const std::string& robot_id) { return "robot " + robot_id; }

DomainChoice ChooseDomain(std::optional<int> option, const EnvLookup& env, pid_t pid,
                          const std::function<bool(int)>& in_use, bool on_robots_domain) {
  if (option) {
    if (*option < 0 || *option > kMaxDomainId) {
      throw LaunchConfigError("--domain " + std::to_string(*option) +
                              ": the DDS domain id must be an integer in [0, " +
                              std::to_string(kMaxDomainId) + "]");
    }
    return {*option, "--domain"};
  }
  for (const char* variable : {"MOCAM_DOMAIN_ID", "ROS_DOMAIN_ID"}) {
    const std::optional<std::string> text = env(variable);
    if (!text || text->empty()) continue;
    const std::optional<int> d = ParseDomain(*text);
    if (!d) {
      throw LaunchConfigError(std::string(variable) + "=\"" + *text +
                              "\": the DDS domain id must be an integer in [0, " +
                              std::to_string(kMaxDomainId) + "]");
    }
    return {*d, variable};
  }
  // ROS 2 robots left at their defaults are on domain 0; a derived domain would never meet them.
  if (on_robots_domain) return {0, "the ROS 2 default"};
  const std::vector<int> domains = DerivedDomains();
  const std::size_t n = domains.size();
  const std::size_t first = static_cast<std::size_t>(pid < 0 ? 0 : pid) % n;
  const std::string origin = "derived from PID " + std::to_string(pid);
  for (std::size_t k = 0; k < n; ++k) {
    const int d = domains[(first + k) % n];
    if (!in_use || !in_use(d)) return {d, origin};
  }
  return {domains[first], origin};
}

std::string FormatDouble(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) return std::to_string(value);
  return std::string(buffer, ptr);
}

std::vector<ChildSpec> BuildRunPlan(const RunPlanOptions& o,
                                    const std::vector<std::string>& robot_ids) {
  const std::string domain = std::to_string(o.domain_id);
  auto role = [&](const std::string& name, std::vector<std::string> args) {
    ChildSpec spec;
    spec.name = name;
    spec.program = o.executable;
    spec.argv.push_back(o.argv0);
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.argv.insert(spec.argv.end(), {"--domain", domain});
    if (!o.profile.empty()) spec.argv.insert(spec.argv.end(), {"--profile", o.profile});
    if (!o.team.empty()) spec.argv.insert(spec.argv.end(), {"--team", o.team});
    if (o.log_level) spec.argv.insert(spec.argv.end(), {"--log-level", *o.log_level});
    spec.env.emplace_back("MOCAM_LOG_PREFIX", "0");
    return spec;
  };

  std::vector<ChildSpec> plan;
  plan.push_back(role(kRecorderName, {"recorder", "--out", o.out_dir}));
  for (const std::string& id : o.simulated_robot_ids) {
    ChildSpec spec;
    spec.name = RobotName(id);
    spec.program = o.executable;
    spec.argv = {o.argv0, "robot", "--id", id, "--fleet", o.fleet_file};
    spec.env = {{"MOCAM_LOG_PREFIX", "0"}, {"MOCAM_DOMAIN_ID", domain}};
    if (!o.profile.empty()) spec.env.emplace_back("MOCAM_DDS_PROFILE", o.profile);
    if (!o.team.empty()) spec.env.emplace_back("MOCAM_TEAM", o.team);
    plan.push_back(spec);
  }
  for (const std::string& id : robot_ids) {
    std::vector<std::string> agent = {"agent", "--id", id};
    if (!o.fleet_file.empty()) agent.insert(agent.end(), {"--fleet", o.fleet_file});
    plan.push_back(role(AgentName(id), agent));
  }
  std::vector<std::string> coordinator = {"coordinator", o.scenario_file, "--mode", o.mode};
  if (!o.fleet_file.empty()) coordinator.insert(coordinator.end(), {"--fleet", o.fleet_file});
  if (o.rate_hz) coordinator.insert(coordinator.end(), {"--rate", FormatDouble(*o.rate_hz)});
  if (o.time_scale) {
    coordinator.insert(coordinator.end(), {"--time-scale", FormatDouble(*o.time_scale)});
  }
  if (o.stale_timeout_ms) {
    coordinator.insert(coordinator.end(),
                       {"--stale-timeout-ms", std::to_string(*o.stale_timeout_ms)});
  }
  if (o.ready_timeout_s) {
    coordinator.insert(coordinator.end(), {"--ready-timeout", FormatDouble(*o.ready_timeout_s)});
  }
  plan.push_back(role(kCoordinatorName, coordinator));
  return plan;
}

double DefaultReadyTimeoutSeconds(int num_processes) {
  return std::max(kCoordinatorReadyTimeout_s,
                  kReadyPerProcess_s * static_cast<double>(num_processes));
}

double DefaultTimeoutSeconds(const std::string& mode, double t_max_s, double step_s,
                             double time_scale, int num_robots) {
  // The processes: one agent per robot, the recorder, the coordinator.
  const double setup =
      kSetupAllowance_s + DefaultReadyTimeoutSeconds(num_robots + 2) - kCoordinatorReadyTimeout_s;
  if (mode == "realtime") return setup + 1.5 * t_max_s / time_scale;
  const double steps = std::ceil(t_max_s / step_s);
  const double robots_factor = std::max(1.0, static_cast<double>(num_robots) / 4.0);
  return setup + steps * 4.0 * kLockstepStage_s * robots_factor;
}

}  // namespace mocam::launcher
