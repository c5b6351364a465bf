// The DDS sub-commands of mocam: coordinator, agent, recorder, robot. Compiled into the mocam
// binary (not a library) so that their static registrations are kept by the linker.

#include <functional>
#include <iostream>
#include <memory>

#include "common/dds/participant_options.h"
#include "common/log/log.h"
#include "services/cli/command_registry.h"
#include "services/cli/dds_options.h"
#include "services/cli/log_option.h"
#include "services/dds/agent_service.h"
#include "services/dds/bag_record_service.h"
#include "services/dds/coordinator_service.h"
#include "services/dds/recorder_service.h"
#include "services/dds/robot_service.h"

namespace mocam::cli {
namespace {

/// Starts the log of the role (log::Init) and runs the service, turning DDS configuration
/// errors into exit status 2.
int Guarded(const char* role, const std::string& id, const std::string& level,
            const std::function<int()>& run) {
  log::Init(role, id, ParsedLogLevel(level));
  try {
    return run();
  } catch (const dds::DdsConfigError& e) {
    log::Error(e.what());
    return kExitBadInput;
  }
}

std::function<int()> SetupCoordinator(CLI::App& app) {
  auto o = std::make_shared<services::CoordinatorOptions>();
  app.add_option("FILE", o->scenario_file, "scenario file (YAML)")->required();
  app.add_option("--fleet", o->fleet_file,
                 "fleet file (docs/ROBOTS.md): checked against the run; its observed shadowees "
                 "are announced to every process");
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
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  return [o, ready, lost, adopt, level] {
    o->ready_timeout = std::chrono::seconds(*ready);
    o->lost_timeout = std::chrono::seconds(*lost);
    o->adopt_wait = std::chrono::milliseconds(*adopt);
    return Guarded("coordinator", "", *level, [&] { return services::RunCoordinator(*o); });
  };
}

std::function<int()> SetupAgent(CLI::App& app) {
  auto o = std::make_shared<services::AgentOptions>();
  app.add_option("--id", o->robot_id, "robot id (a shadowee or shadower of the scenario)")
      ->required();
  auto timeout = std::make_shared<int>(120);
  app.add_option("--scenario-timeout", *timeout, "seconds to wait for the scenario")
      ->check(CLI::Range(1, 86400));
  auto plant = std::make_shared<std::string>("sim");
  CLI::Option* plant_option =
      app.add_option("--plant", *plant,
                     "sim: simulate the robot in-process (default); driver: a ROS 2 robot on "
                     "/mocam/robot/<id>/cmd_vel (world-frame Twist) and /mocam/robot/<id>/pose "
                     "(PoseStamped in 'world'; holonomic robots, real time at time scale 1; "
                     "docs/DDS.md)")
          ->check(CLI::IsMember({"sim", "driver"}));
  app.add_option("--fleet", o->fleet_file,
                 "fleet file: the robot's plant (sim, ros2, observed) and its ROS 2 topics, "
                 "types and frames (docs/ROBOTS.md)")
      ->excludes(plant_option);
  services::AddDdsOptions(app, &o->dds);
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  return [o, timeout, plant, level] {
    o->scenario_timeout = std::chrono::seconds(*timeout);
    o->plant = *plant == "driver" ? services::PlantKind::kDriver : services::PlantKind::kSimulated;
    if (!services::CheckRobotIdOption(o->robot_id)) return int{kExitBadInput};
    return Guarded("agent", o->robot_id, *level, [&] { return services::RunAgent(*o); });
  };
}

std::function<int()> SetupRobot(CLI::App& app) {
  auto o = std::make_shared<services::RobotOptions>();
  app.add_option("--id", o->robot_id,
                 "robot id whose commands it obeys and whose pose it publishes")
      ->required();
  app.add_option("--fleet", o->fleet_file,
                 "fleet file: the robot's topics, types, frames and simulated body (default: "
                 "Twist in the world frame on /mocam/robot/ID/cmd_vel, PoseStamped in 'world' "
                 "on /mocam/robot/ID/pose)");
  auto x = std::make_shared<double>(0.0);
  auto y = std::make_shared<double>(0.0);
  auto heading = std::make_shared<double>(0.0);
  CLI::Option* ox = app.add_option("--x", *x,
                                   "start position x, m, world (with --y; default: from the "
                                   "run under way or the published scenario)");
  CLI::Option* oy = app.add_option("--y", *y, "start position y, m, world (with --x)");
  CLI::Option* oh =
      app.add_option("--heading", *heading, "start heading, rad, world (with --x --y; default 0)");
  auto rate = std::make_shared<double>(50.0);
  CLI::Option* orate =
      app.add_option("--rate", *rate, "pose publication rate, Hz (default: simulated.rate_hz, 50)")
          ->check(CLI::Range(0.1, 1000.0));
  auto timeout = std::make_shared<int>(120);
  app.add_option("--scenario-timeout", *timeout,
                 "without --x/--y: seconds to wait for the scenario")
      ->check(CLI::Range(1, 86400));
  services::AddDdsOptions(app, &o->dds);
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  return [o, x, y, heading, rate, ox, oy, oh, orate, timeout, level] {
    if (!services::CheckRobotIdOption(o->robot_id)) return int{kExitBadInput};
    if (ox->count() > 0) o->x = *x;
    if (oy->count() > 0) o->y = *y;
    if (oh->count() > 0) o->heading = *heading;
    if (orate->count() > 0) o->rate_hz = *rate;
    o->scenario_timeout = std::chrono::seconds(*timeout);
    return Guarded("robot", o->robot_id, *level, [&] { return services::RunRobot(*o); });
  };
}

std::function<int()> SetupRecorder(CLI::App& app) {
  auto o = std::make_shared<services::RecorderOptions>();
  app.add_option("--out", o->out_dir, "directory for trace.csv, summary.json and figures")
      ->required();
  app.add_flag("!--no-plot", o->plot, "do not draw the figures");
  app.add_flag("!--no-bag", o->bag, "do not record the run's topics into the bag DIR/bag");
  auto timeout = std::make_shared<int>(120);
  app.add_option("--scenario-timeout", *timeout, "seconds to wait for the scenario")
      ->check(CLI::Range(1, 86400));
  services::AddDdsOptions(app, &o->dds);
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  return [o, timeout, level] {
    o->scenario_timeout = std::chrono::seconds(*timeout);
    return Guarded("recorder", "", *level, [&] { return services::RunRecorder(*o); });
  };
}

std::function<int()> SetupRecord(CLI::App& app) {
  auto o = std::make_shared<services::RecordOptions>();
  app.add_option("--out", o->out_dir, "the bag directory to create (must not exist)")->required();
  services::AddDdsOptions(app, &o->dds);
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  app.footer(
      "Records every ROS 2 topic of the running team (robot states, scenario, run control,\n"
      "process status, ROS 2 robots' command and pose topics) into a rosbag2 bag, until the\n"
      "run's DONE or STOP, or Ctrl-C. Publishes nothing: no process waits for it.\n"
      "docs/OUTPUTS.md, \"The bag\".");
  return
      [o, level] { return Guarded("record", "", *level, [&] { return services::RunRecord(*o); }); };
}

const RegisterCommand kCoordinator{
    {"coordinator", "Publish a scenario, wait for every robot, run it and watch it (DDS)", 40,
     SetupCoordinator}};
const RegisterCommand kAgent{{"agent",
                              "One robot as its own process: its share of controller (6) over DDS",
                              41, SetupAgent}};
const RegisterCommand kRobot{
    {"robot",
     "A simulated ROS 2 robot: obeys its command topic, publishes its pose (DDS, docs/ROBOTS.md)",
     43, SetupRobot}};
const RegisterCommand kRecorder{
    {"recorder", "Record every robot's state into trace.csv, summary.json and figures (DDS)", 42,
     SetupRecorder}};
const RegisterCommand kRecord{{"record",
                               "Record a running team's topics into a rosbag2 bag, passively (DDS)",
                               44, SetupRecord}};

}  // namespace
}  // namespace mocam::cli
