// The DDS sub-commands of mocam: coordinator, agent, recorder. Compiled into the mocam binary
// (not a library) so that their static registrations are kept by the linker.

#include "common/dds/participant_options.h"
#include "services/cli/command_registry.h"
#include "services/dds/agent_service.h"
#include "services/dds/coordinator_service.h"
#include "services/dds/recorder_service.h"

namespace mocam::cli {
namespace {

/// Runs a service, turning DDS configuration errors into exit status 2.
int Guarded(const std::function<int()>& run) {
  try {
    return run();
  } catch (const dds::DdsConfigError& e) {
    std::cerr << "mocam: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

std::function<int()> SetupCoordinator(CLI::App& app) {
  auto o = std::make_shared<services::CoordinatorOptions>();
  app.add_option("FILE", o->scenario_file, "scenario file (YAML)")->required();
  app.add_option("--mode", o->mode,
                 "lockstep or realtime (default: the scenario's run.mode, else lockstep)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--rate", o->control_rate_hz,
                 "real time: control rate of every agent, Hz (default: run.control_rate_hz)")
      ->check(CLI::PositiveNumber);
  app.add_option("--time-scale", o->time_scale,
                 "real time: scenario seconds per wall-clock second, 10 runs 200 s in 20 s "
                 "(default: run.time_scale)")
      ->check(CLI::PositiveNumber);
  app.add_option("--stale-timeout-ms", o->stale_timeout_ms,
                 "a robot silent this long is stale; agents needing it hold still (default: "
                 "run.stale_timeout_ms)")
      ->check(CLI::Range(1, 600000));
  app.add_flag("!--no-recorder", o->expect_recorder,
               "do not wait for a recorder (robots started by hand, nothing recorded)");
  auto ready = std::make_shared<int>(60);
  app.add_option("--ready-timeout", *ready, "seconds to wait for every process to be ready")
      ->check(CLI::Range(1, 3600));
  auto lost = std::make_shared<int>(30);
  app.add_option("--lost-timeout", *lost, "seconds a robot may stay silent before the run stops")
      ->check(CLI::Range(1, 3600));
  auto adopt = std::make_shared<int>(5000);
  app.add_option("--adopt-wait-ms", *adopt,
                 "milliseconds to listen for a run of this scenario under way, which a restarted "
                 "coordinator takes over instead of starting a new one (0: never)")
      ->check(CLI::Range(0, 60000));
  services::AddDdsOptions(app, &o->dds);
  return [o, ready, lost, adopt] {
    o->ready_timeout = std::chrono::seconds(*ready);
    o->lost_timeout = std::chrono::seconds(*lost);
    o->adopt_wait = std::chrono::milliseconds(*adopt);
    return Guarded([&] { return services::RunCoordinator(*o); });
  };
}

std::function<int()> SetupAgent(CLI::App& app) {
  auto o = std::make_shared<services::AgentOptions>();
  app.add_option("--id", o->robot_id, "robot id (a shadowee or shadower of the scenario)")
      ->required();
  auto timeout = std::make_shared<int>(120);
  app.add_option("--scenario-timeout", *timeout, "seconds to wait for the scenario")
      ->check(CLI::Range(1, 86400));
  services::AddDdsOptions(app, &o->dds);
  return [o, timeout] {
    o->scenario_timeout = std::chrono::seconds(*timeout);
    return Guarded([&] { return services::RunAgent(*o); });
  };
}

std::function<int()> SetupRecorder(CLI::App& app) {
  auto o = std::make_shared<services::RecorderOptions>();
  app.add_option("--out", o->out_dir, "directory for trace.csv, summary.json and figures")
      ->required();
  app.add_flag("!--no-plot", o->plot, "do not draw the figures");
  auto timeout = std::make_shared<int>(120);
  app.add_option("--scenario-timeout", *timeout, "seconds to wait for the scenario")
      ->check(CLI::Range(1, 86400));
  services::AddDdsOptions(app, &o->dds);
  return [o, timeout] {
    o->scenario_timeout = std::chrono::seconds(*timeout);
    return Guarded([&] { return services::RunRecorder(*o); });
  };
}

const RegisterCommand kCoordinator{
    {"coordinator", "Publish a scenario, wait for every robot, run it and watch it (DDS)", 40,
     SetupCoordinator}};
const RegisterCommand kAgent{{"agent",
                              "One robot as its own process: its share of controller (6) over DDS",
                              41, SetupAgent}};
const RegisterCommand kRecorder{
    {"recorder", "Record every robot's state into trace.csv, summary.json and figures (DDS)", 42,
     SetupRecorder}};

}  // namespace
}  // namespace mocam::cli
