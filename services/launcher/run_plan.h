#pragma once

/// @file
/// What `mocam run` starts: the command line of the coordinator, the recorder, one agent per
/// robot and, with --simulate-robots, one stand-in per ROS 2 robot; the DDS domain of the run and
/// the default wall-clock bound. Pure functions.

#include <sys/types.h>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "services/launcher/process_supervisor.h"

namespace mocam::launcher {

/// A bad option or environment value of the launcher (exit status 2, nothing started).
class LaunchConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Child names: "coordinator", "recorder", "agent <robot id>", "robot <robot id>".
inline constexpr const char* kCoordinatorName = "coordinator";
inline constexpr const char* kRecorderName = "recorder";
std::string AgentName(const std::string& robot_id);
/// The stand-in process of a ROS 2 robot (`mocam robot`).
std::string RobotName(const std::string& robot_id);

/// Largest DDS domain id (the RTPS port formula; same as dds::kMaxDomainId).
inline constexpr int kMaxDomainId = 232;
/// Derived domains: 100..149. The rest of 100..199 belongs to the tests, which pass their own
/// (tests/dds 150..179, tests/integration 180..199).
inline constexpr int kFirstDerivedDomain = 100;
inline constexpr int kLastDerivedDomain = 149;

struct DomainChoice {
  int domain_id = 0;
  /// "--domain", "MOCAM_DOMAIN_ID", "ROS_DOMAIN_ID", "the ROS 2 default",
  /// "derived from PID 1234".
  std::string origin;
};

using EnvLookup = std::function<std::optional<std::string>(const char* variable)>;

/// The domain of a run: `option` (--domain) if given; else MOCAM_DOMAIN_ID if set and not
/// empty; else ROS_DOMAIN_ID if set and not empty (the precedence of every role, docs/DDS.md).
/// Else, with `on_robots_domain` (the run talks to real ROS 2 robots, which are on their own
/// domain), 0, the ROS 2 default. Else derived from `pid`: domain 100 + (pid mod 50), moving on
/// to the next one (cyclically within 100..149) while `in_use(domain)` says a live participant of
/// that domain is on this host (with all taken, the first). Values must be integers in
/// [0, 232]; throws LaunchConfigError naming the option or variable.
DomainChoice ChooseDomain(std::optional<int> option, const EnvLookup& env, pid_t pid,
                          const std::function<bool(int)>& in_use, bool on_robots_domain = false);

/// What the run looks like; every path absolute.
struct RunPlanOptions {
  std::string executable;  ///< the mocam binary to run the roles with
  std::string argv0 = "mocam";
  std::string scenario_file;
  std::string out_dir;
  int domain_id = 0;
  std::string mode = "lockstep";  ///< lockstep | realtime
  std::string profile;            ///< empty: the children's default (MOCAM_DDS_PROFILE, local)
  /// Every process's team (--team; docs/DDS.md, "Teams"); empty: the children's default
  /// (MOCAM_TEAM, else "mocam"). `mocam run` always sets one.
  std::string team;
  std::optional<double> rate_hz;
  std::optional<double> time_scale;
  std::optional<int> stale_timeout_ms;
  /// The coordinator's --ready-timeout, s; passed only when set (its own default is 60 s).
  std::optional<double> ready_timeout_s;
  /// Every process's --log-level; passed only when set (their own default is info).
  std::optional<std::string> log_level;
  /// The fleet file (docs/ROBOTS.md) the coordinator, every agent and every stand-in robot
  /// read; empty: none.
  std::string fleet_file;
  /// The robots whose stand-in `mocam robot` runs in place of the ROS 2 robot
  /// (`mocam run --simulate-robots`); needs `fleet_file`.
  std::vector<std::string> simulated_robot_ids;
};

/// The recorder, one stand-in per simulated robot, one agent per robot id (in the order given)
/// and the coordinator, last:
///   mocam recorder --out DIR --domain N [--profile P] [--team T] [--log-level L]
///   mocam robot --id ROBOT --fleet FLEET
///   mocam agent --id ROBOT [--fleet FLEET] --domain N [--profile P] [--team T] [--log-level L]
///   mocam coordinator FILE --mode M [--fleet FLEET] --domain N [--rate HZ] [--time-scale X]
///                     [--stale-timeout-ms MS] [--profile P] [--team T] [--log-level L]
/// Each with MOCAM_LOG_PREFIX=0 in its environment: the launcher prefixes their lines with
/// "[name] " itself, so they leave out their own "[role/id] " (common/log/log.h). A stand-in
/// robot takes its domain (profile, team) from the environment, MOCAM_DOMAIN_ID=N
/// [MOCAM_DDS_PROFILE=P] [MOCAM_TEAM=T], which every DDS role reads: its command line is the one a
/// user types next to a real robot's. Stand-ins start before the agents, whose first pose they
/// provide.
std::vector<ChildSpec> BuildRunPlan(const RunPlanOptions& options,
                                    const std::vector<std::string>& robot_ids);

/// Time allowed for starting, discovery, the end and the figures, s.
inline constexpr double kSetupAllowance_s = 60.0;
/// Lock-step: wall time allowed per RK4 stage exchange (4 per step) per 4 robots, s.
inline constexpr double kLockstepStage_s = 0.002;

/// The coordinator's own ready timeout, s (services/dds/commands.cc).
inline constexpr double kCoordinatorReadyTimeout_s = 60.0;
/// Ready time allowed per process beyond kCoordinatorReadyTimeout_s, s.
inline constexpr double kReadyPerProcess_s = 1.5;

/// The default time every process of a run may take to be ready (the coordinator's
/// --ready-timeout), s: max(60, 1.5 · processes). Discovery costs grow with the square of the
/// processes on a host, so a large run needs more than the coordinator's 60 s (figures:
/// docs/PERFORMANCE.md, "Scale on one host"); up to 40 processes it stays 60 s.
double DefaultReadyTimeoutSeconds(int num_processes);

/// The default --timeout, s: generous, a bound for a hung run, not an estimate. With
/// setup = kSetupAllowance_s + DefaultReadyTimeoutSeconds(N + 2) − 60 (kSetupAllowance_s up
/// to 38 robots):
///   realtime: setup + 1.5 · t_max / time_scale
///   lockstep: setup + (t_max / h) · 4 · kLockstepStage_s · max(1, N / 4)
double DefaultTimeoutSeconds(const std::string& mode, double t_max_s, double step_s,
                             double time_scale, int num_robots);

/// Shortest text that reads back as `value` ("20", "0.5", "1e-05").
std::string FormatDouble(double value);

}  // namespace mocam::launcher
