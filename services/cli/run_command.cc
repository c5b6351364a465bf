// `mocam run FILE --out DIR [--fleet FLEET [--simulate-robots]]`: a distributed run on this host.
// The coordinator, the recorder, one agent per robot and, with --simulate-robots, one stand-in per
// ROS 2 robot run as separate processes of this same binary, supervised by services/launcher
// (docs/LAUNCHER.md, docs/ROBOTS.md).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "common/core/distributed_run.h"
#include "common/core/scenario_loader.h"
#include "common/core/team.h"
#include "common/log/log.h"
#include "common/runtime/fleet.h"
#include "common/runtime/fleet_summary.h"
#include "services/cli/command_registry.h"
#include "services/cli/log_option.h"
#include "services/launcher/launch.h"
#include "services/launcher/launch_console.h"
#include "services/launcher/run_plan.h"
#include "services/launcher/shm_cleanup.h"

namespace mocam::cli {
namespace {

namespace fs = std::filesystem;

/// Default of --grace, s.
constexpr double kDefaultGrace_s = 5.0;

struct RunArgs {
  std::string file;
  std::string out_dir;
  std::string mode = "lockstep";
  std::string profile;
  std::string team;
  double rate_hz = 0.0;
  double time_scale = 0.0;
  int stale_timeout_ms = 0;
  int domain = 0;
  double timeout_s = 0.0;
  double ready_timeout_s = 0.0;
  double grace_s = kDefaultGrace_s;
  std::string log_level;
  std::string fleet_file;
  bool simulate_robots = false;
  CLI::Option* domain_opt = nullptr;
  CLI::Option* mode_opt = nullptr;
  CLI::Option* rate_opt = nullptr;
  CLI::Option* time_scale_opt = nullptr;
  CLI::Option* stale_opt = nullptr;
  CLI::Option* timeout_opt = nullptr;
  CLI::Option* ready_timeout_opt = nullptr;
  CLI::Option* log_level_opt = nullptr;
};

int Fail(int status, const std::string& message) {
  log::Error(message);
  return status;
}

bool HasCommand(const std::string& name) {
  const std::vector<CommandSpec>& commands = Commands();
  return std::any_of(commands.begin(), commands.end(),
                     [&](const CommandSpec& c) { return c.name == name; });
}

/// The running binary: its children run the roles with the same code, even if the file on
/// disk is rebuilt meanwhile ("/proc/self/exe" in the child is the image the launcher runs).
std::string SelfName() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("mocam") : self.string();
}

/// The run's team: --team, else MOCAM_TEAM (as every role reads it), else a private one for
/// this run (core::PrivateTeamName), so that two runs on one domain never hear each other.
/// `origin` says which, for the console.
std::string ChooseTeam(const std::string& option, const core::Scenario& scenario,
                       std::string* origin) {
  if (!option.empty()) {
    *origin = "--team";
    return option;
  }
  if (const char* env = std::getenv("MOCAM_TEAM"); env != nullptr && *env != '\0') {
    if (const std::string problem = core::TeamNameProblem(env); !problem.empty()) {
      throw launcher::LaunchConfigError("MOCAM_TEAM='" + std::string(env) + "': " + problem);
    }
    *origin = "MOCAM_TEAM";
    return env;
  }
  *origin = "private to this run";
  std::random_device random;
  return core::PrivateTeamName(scenario.name, static_cast<std::uint32_t>(random()));
}

std::chrono::milliseconds Milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(seconds * 1000.0)));
}

int RunRun(const RunArgs& a) {
  log::Init("mocam run", "", ParsedLogLevel(a.log_level));
  // A bad file or run is exit status 2 (ScenarioError, through main) before anything starts.
  const core::Scenario scenario = core::LoadScenarioFile(a.file);
  // Unset options come from the scenario's run block, as in the coordinator.
  core::RunOptions run = scenario.run;
  if (a.mode_opt->count() > 0) {
    run.mode = a.mode == "realtime" ? core::RunMode::kRealtime : core::RunMode::kLockstep;
  }
  if (a.rate_opt->count() > 0) run.control_rate_hz = a.rate_hz;
  if (a.time_scale_opt->count() > 0) run.time_scale = a.time_scale;
  if (a.stale_opt->count() > 0) run.stale_timeout_ms = a.stale_timeout_ms;
  core::CheckDistributedRun(scenario, run);

  // The fleet is checked against the run as it will go: the scenario with the command line's
  // overrides, which may not slow a ROS 2 robot's clock or step it in lock-step either.
  std::optional<runtime::Fleet> fleet;
  if (!a.fleet_file.empty()) {
    fleet = runtime::LoadFleetFile(a.fleet_file);
    if (fleet->HasRos2Robots()) {
      const std::string why = ": a run with a ros2 or observed robot (" + a.fleet_file + ") ";
      if (a.time_scale_opt->count() > 0 && run.time_scale != 1.0) {
        return Fail(kExitBadInput, "--time-scale " + launcher::FormatDouble(run.time_scale) + why +
                                       "runs at the wall clock's pace; it must be 1");
      }
      if (a.mode_opt->count() > 0 && run.mode != core::RunMode::kRealtime) {
        return Fail(kExitBadInput, "--mode " + a.mode + why + "runs in real time");
      }
    }
    core::Scenario as_run = scenario;
    as_run.run = run;
    runtime::ValidateFleetAgainst(*fleet, as_run);
  }
  const bool real_robots = fleet && fleet->HasRos2Robots() && !a.simulate_robots;

  std::vector<const char*> roles = {"coordinator", "agent", "recorder"};
  if (a.simulate_robots) roles.push_back("robot");
  for (const char* role : roles) {
    if (!HasCommand(role)) {
      return Fail(kExitBadInput, std::string("this mocam has no '") + role +
                                     "' command (built with MOCAM_WITH_DDS=OFF?); `mocam run` "
                                     "needs the DDS services");
    }
  }

  launcher::DomainChoice domain;
  std::string team_origin;
  std::string team;
  try {
    team = ChooseTeam(a.team, scenario, &team_origin);
    std::optional<int> option;
    if (a.domain_opt->count() > 0) option = a.domain;
    domain = launcher::ChooseDomain(
        option,
        [](const char* name) -> std::optional<std::string> {
          const char* value = std::getenv(name);
          return value == nullptr ? std::nullopt : std::optional<std::string>(value);
        },
        ::getpid(), [](int d) { return launcher::ShmDomainInUse(d); }, real_robots);
  } catch (const launcher::LaunchConfigError& e) {
    return Fail(kExitBadInput, e.what());
  }

  std::error_code ec;
  const fs::path out_dir = fs::absolute(a.out_dir, ec);
  if (ec || (fs::create_directories(out_dir, ec), ec)) {
    return Fail(kExitBadInput, a.out_dir + ": cannot create the output directory: " + ec.message());
  }

  std::vector<std::string> robot_ids;
  for (const core::Shadowee& s : scenario.shadowees) robot_ids.push_back(s.id);
  for (const core::Shadower& s : scenario.shadowers) robot_ids.push_back(s.id);

  launcher::RunPlanOptions plan;
  plan.executable = "/proc/self/exe";
  plan.argv0 = SelfName();
  plan.scenario_file = fs::absolute(a.file).string();
  plan.out_dir = out_dir.string();
  plan.domain_id = domain.domain_id;
  const std::string mode = run.mode == core::RunMode::kRealtime ? "realtime" : "lockstep";
  plan.mode = mode;
  plan.profile = a.profile;
  plan.team = team;
  if (a.log_level_opt->count() > 0) plan.log_level = a.log_level;
  plan.rate_hz = run.control_rate_hz;
  plan.time_scale = run.time_scale;
  plan.stale_timeout_ms = run.stale_timeout_ms;
  if (fleet) {
    plan.fleet_file = fs::absolute(a.fleet_file).string();
    if (a.simulate_robots) plan.simulated_robot_ids = runtime::NonSimRobotIds(*fleet, scenario);
  }
  const int num_processes =
      scenario.num_robots() + 2 + static_cast<int>(plan.simulated_robot_ids.size());
  // Passed only when it differs from the coordinator's own 60 s (more than 40 processes).
  const double ready_timeout_s = a.ready_timeout_opt->count() > 0
                                     ? a.ready_timeout_s
                                     : launcher::DefaultReadyTimeoutSeconds(num_processes);
  if (a.ready_timeout_opt->count() > 0 || ready_timeout_s > launcher::kCoordinatorReadyTimeout_s) {
    plan.ready_timeout_s = ready_timeout_s;
  }

  const double timeout_s =
      a.timeout_opt->count() > 0
          ? a.timeout_s
          : launcher::DefaultTimeoutSeconds(mode, scenario.integration.t_max_s,
                                            scenario.integration.step_s,
                                            plan.time_scale.value_or(1.0), scenario.num_robots());

  launcher::LaunchSettings settings;
  settings.children = launcher::BuildRunPlan(plan, robot_ids);
  settings.main_child = launcher::kCoordinatorName;
  settings.outputs_child = launcher::kRecorderName;
  for (const std::string& id : plan.simulated_robot_ids) {
    settings.stopped_at_end.push_back(launcher::RobotName(id));
  }
  settings.grace = Milliseconds(a.grace_s);
  settings.timeout = Milliseconds(timeout_s);
  settings.domain_id = domain.domain_id;

  launcher::LaunchConsole console;
  console.Message(
      core::DescribeScenario(scenario) + "; " + mode + ", domain " +
          std::to_string(domain.domain_id) + " (" + domain.origin + "), team " + team + " (" +
          team_origin + "), profile " + (a.profile.empty() ? std::string("default") : a.profile) +
          "; " + std::to_string(settings.children.size()) + " processes, timeout " +
          launcher::FormatDouble(std::round(timeout_s)) + " s; output in " + plan.out_dir,
      launcher::Stream::kStdout);
  if (fleet) {
    std::string robots = std::to_string(plan.simulated_robot_ids.size()) + " simulated robot";
    robots += plan.simulated_robot_ids.size() == 1 ? "" : "s";
    for (const std::string& id : plan.simulated_robot_ids) robots += " " + id;
    console.Message("fleet " + a.fleet_file + (a.simulate_robots ? "; " + robots : ""),
                    launcher::Stream::kStdout);
  }
  if (real_robots) {
    std::string topics;
    for (const std::string& awaited : runtime::AwaitedPoses(*fleet, scenario)) {
      topics += (topics.empty() ? "" : ", ") + awaited;
    }
    console.Message("the agents wait for the real robots' poses on domain " +
                        std::to_string(domain.domain_id) + ": " + topics +
                        " (no robot: add --simulate-robots)",
                    launcher::Stream::kStdout);
  }
  return launcher::Launch(settings, console).exit_code;
}

std::function<int()> SetupRun(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("file", a->file, "Scenario file (YAML, docs/SCENARIO_FORMAT.md)")->required();
  app.add_option("--out", a->out_dir, "Output directory of the recorder (created if needed)")
      ->required();
  a->mode_opt = app.add_option("--mode", a->mode,
                               "lockstep or realtime (default: the scenario's run.mode, else "
                               "lockstep)")
                    ->check(CLI::IsMember({"lockstep", "realtime"}));
  a->domain_opt = app.add_option("--domain", a->domain,
                                 "DDS domain id 0..232; default MOCAM_DOMAIN_ID, else "
                                 "ROS_DOMAIN_ID, else (with real ROS 2 robots) 0, else one "
                                 "derived from the PID in 100..149 (docs/LAUNCHER.md)")
                      ->check(CLI::Range(0, launcher::kMaxDomainId));
  app.add_option("--profile", a->profile,
                 "DDS profile of every process: local, lan or discovery-server (default: "
                 "MOCAM_DDS_PROFILE, else local)")
      ->check(CLI::IsMember({"local", "lan", "discovery-server"}));
  app.add_option("--team", a->team,
                 "Team of every process: the DDS partition of the run's topics, so that runs "
                 "sharing a domain do not hear each other (ROS 2 robot topics excepted); default "
                 "MOCAM_TEAM, else one private to this run, <scenario name>-<8 random hex "
                 "digits>. Processes started by hand join with the same --team (docs/DDS.md)")
      ->check(CLI::Validator([](std::string& t) { return core::TeamNameProblem(t); }, "TEAM",
                             "team name"));
  a->rate_opt = app.add_option("--rate", a->rate_hz,
                               "Real-time control rate in Hz, > 0 "
                               "(forwarded to the coordinator)")
                    ->check(CLI::PositiveNumber);
  a->time_scale_opt = app.add_option("--time-scale", a->time_scale,
                                     "Scenario seconds per wall-clock second, > 0 (forwarded)")
                          ->check(CLI::PositiveNumber);
  a->stale_opt = app.add_option("--stale-timeout-ms", a->stale_timeout_ms,
                                "Age in ms after which a peer state is absent input, > 0 "
                                "(forwarded)")
                     ->check(CLI::PositiveNumber);
  a->timeout_opt = app.add_option("--timeout", a->timeout_s,
                                  "Wall-clock bound of the whole run in s, > 0; default from "
                                  "t_max, the step and the mode (docs/LAUNCHER.md)")
                       ->check(CLI::PositiveNumber);
  a->ready_timeout_opt =
      app.add_option("--ready-timeout", a->ready_timeout_s,
                     "Seconds every process may take to be ready, > 0 (forwarded to the "
                     "coordinator); default max(60, 1.5 per process) (docs/LAUNCHER.md)")
          ->check(CLI::PositiveNumber);
  app.add_option("--grace", a->grace_s,
                 "Seconds the other processes get to end after the coordinator, and a process "
                 "between SIGTERM and SIGKILL, > 0 (default 5)")
      ->check(CLI::PositiveNumber);
  CLI::Option* fleet_opt =
      app.add_option("--fleet", a->fleet_file,
                     "Fleet file (YAML, docs/ROBOTS.md): which robots are ROS 2 robots and on "
                     "which topics; checked against the scenario before anything starts, and "
                     "given to every agent");
  app.add_flag("--simulate-robots", a->simulate_robots,
               "Start one `mocam robot --id X --fleet FLEET` per ros2 or observed robot of the "
               "fleet, before the agents: a stand-in that speaks the robot's topics and types")
      ->needs(fleet_opt);
  a->log_level_opt = AddLogLevelOption(app, &a->log_level);
  a->log_level_opt->description(
      "Events logged on stderr by this command and every process it starts: " +
      std::string(log::LevelNames()) + " (default info; docs/LOGGING.md)");
  app.footer(
      "Starts `mocam recorder`, one `mocam agent` per robot and `mocam coordinator` as separate\n"
      "processes on this host (with --simulate-robots also one `mocam robot` per ROS 2 robot)\n"
      "and prefixes each line they print with [name]. Without --simulate-robots, the agents of\n"
      "ROS 2 robots wait for the real robots' poses, on the domain --domain, MOCAM_DOMAIN_ID,\n"
      "ROS_DOMAIN_ID or else 0 names. A ros2 or observed robot needs real time at time scale 1.\n"
      "Every process is in the run's team (printed at the start); a process started by hand\n"
      "joins the run with the same --domain and --team.\n"
      "Ctrl-C (SIGINT) or SIGTERM stops them all: SIGTERM, SIGKILL after --grace; a second\n"
      "signal kills at once.\n"
      "Exit status: the coordinator's (0 converged, 1 not, 2 bad input); 2 for a bad command\n"
      "line or scenario (nothing started); 1 for a timeout, a process that cannot start, or a\n"
      "recorder that failed; 128+N if the coordinator died of signal N; 130 after Ctrl-C.");
  return [a]() { return RunRun(*a); };
}

const RegisterCommand kRegisterRun{
    {"run", "Run a scenario distributed: coordinator, agents and recorder as processes", 35,
     SetupRun}};

}  // namespace
}  // namespace mocam::cli
