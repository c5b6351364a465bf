#include "services/dds/agent_service.h"

#include <sstream>

#include "common/core/robot_ids.h"
#include "common/core/scenario_error.h"
#include "common/dds/identity.h"
#include "services/dds/agent.h"

namespace mocam::services {

using Clock = std::chrono::steady_clock;

std::string PlantRefusal(const runtime::FleetRobot& robot, const dds::ScenarioAndRun& run,
                         int index, const std::string& how) {
  if (robot.plant == runtime::PlantType::kSim) return "";
  const std::string& id = core::RobotId(run.scenario, index);
  const std::string plant = robot.plant == runtime::PlantType::kRos2 ? "ros2" : "observed";
  if (run.run.mode == dds::RunMode::kLockstep) {
    // A lock-step agent integrates its own state exactly, stage by stage; a robot moves on its
    // own clock and cannot be stepped.
    return how + ": robot " + id + " is plant " + plant +
           ", which needs a real-time run; scenario " + run.scenario.name +
           " runs lock-step (coordinator --mode realtime)";
  }
  if (run.run.time_scale != 1.0) {
    // A time scale would multiply a real robot's velocity; the commands a robot receives are
    // m/s of wall clock, within its limits only at time scale 1.
    std::ostringstream out;
    out << how << ": robot " << id << " is plant " << plant << ", which needs time scale 1; run "
        << run.run.run_id << " of scenario " << run.scenario.name << " has time scale "
        << run.run.time_scale << " (coordinator --time-scale 1)";
    return out.str();
  }
  return "";
}

int RunAgent(const AgentOptions& options) {
  InstallStopSignals();
  // The fleet file is read before joining DDS: a bad file exits 2 at once.
  std::optional<runtime::Fleet> fleet;
  if (!options.fleet_file.empty()) {
    try {
      fleet = runtime::LoadFleetFile(options.fleet_file);
    } catch (const core::ScenarioError& e) {
      LogError(e.what());
      return 2;
    }
  }
  auto participant = MakeParticipant(options.dds, dds::AgentParticipantName(options.robot_id));
  Inbox inbox;
  StatusWriter status(participant, dds::ProcessRole::kAgent, options.robot_id);
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  status.Publish(msg::PROCESS_JOINED, "waiting for the scenario");
  Log("joined domain " + std::to_string(participant->domain_id()) + " (" +
      std::string(dds::ToString(participant->profile())) + " profile), team " +
      participant->team() + "; waiting for the scenario");

  std::vector<InboxEvent> pending;
  std::optional<dds::ScenarioAndRun> run =
      WaitForScenario(&inbox, Clock::now() + options.scenario_timeout, &pending);
  if (!run) {
    if (StopRequested()) return 1;
    status.Publish(msg::PROCESS_FAILED, "no scenario received");
    LogError("no valid scenario within " + std::to_string(options.scenario_timeout.count()) + " s");
    return 1;
  }
  status.set_run_id(run->run.run_id);
  const int robot = core::RobotIndex(run->scenario, options.robot_id);
  if (robot < 0) {
    const std::string why =
        "robot " + options.robot_id + " is not in scenario " + run->scenario.name;
    status.Publish(msg::PROCESS_FAILED, why);
    LogError(why);
    return 2;
  }
  Log("scenario " + run->scenario.name + ", run " + std::to_string(run->run.run_id) + ": " +
      (robot < run->scenario.num_shadowees() ? "shadowee" : "shadower"));
  runtime::FleetRobot embodiment;
  std::string how = "--plant sim";
  if (fleet) {
    // The scenario message carries the run as the coordinator set it (its --mode and
    // --time-scale may differ from the file's run section): that is what is checked.
    try {
      runtime::ValidateFleetAgainst(*fleet, dds::ScenarioAsRun(*run));
    } catch (const core::ScenarioError& e) {
      status.Publish(msg::PROCESS_FAILED, "the fleet file does not fit the run");
      LogError(std::string("the fleet file does not fit run ") + std::to_string(run->run.run_id) +
               " of scenario " + run->scenario.name +
               " (as the coordinator published it): " + e.what());
      return 2;
    }
    embodiment = fleet->Robot(options.robot_id);
    how = "fleet file " + options.fleet_file;
  } else if (options.plant == PlantKind::kDriver) {
    embodiment = runtime::DefaultRos2Robot(options.robot_id);
    how = "--plant driver";
    if (core::BodyOf(run->scenario, robot).kinematics == core::Kinematics::kUnicycle) {
      // DefaultRos2Robot's interface is a world-frame Twist, which a differential drive cannot
      // follow; a body-frame interface is declared in a fleet file.
      const std::string why = "--plant driver: robot " + options.robot_id +
                              " is a unicycle (kinematics: unicycle), and --plant driver commands "
                              "a world-frame velocity (Twist on /mocam/robot/" +
                              options.robot_id +
                              "/cmd_vel); give it a body-frame command interface in a fleet "
                              "file (--fleet FILE, docs/ROBOTS.md), or run it with --plant sim";
      status.Publish(msg::PROCESS_FAILED, why);
      LogError(why);
      return 2;
    }
  }
  if (const std::string why = PlantRefusal(embodiment, *run, robot, how); !why.empty()) {
    status.Publish(msg::PROCESS_FAILED, why);
    LogError(why);
    return 2;
  }
  // Process status: only a lock-step agent reads it, to follow the recorder's progress and
  // notice its loss (RecorderWindow); not reading it elsewhere keeps the status topic from being
  // all-to-all (docs/PERFORMANCE.md, "Scale on one host"). Statuses are transient local, so the
  // recorder's latest arrives even if published before this reader existed.
  std::optional<ControlReaders> status_reader;
  if (run->run.mode == dds::RunMode::kLockstep) {
    status_reader.emplace(participant, &inbox, /*scenario=*/false, /*control=*/false,
                          /*status=*/true);
  }
  Agent agent(participant, std::move(*run), robot, &status, &inbox, embodiment);
  std::vector<InboxEvent> early;
  early.reserve(pending.size());
  for (InboxEvent& e : pending) early.push_back(std::move(e));
  // The run may have ended before this agent took part: DONE exits 0, STOP 1.
  if (!agent.HandleAll(&early)) return agent.exit_status();
  return agent.Run();
}

}  // namespace mocam::services
