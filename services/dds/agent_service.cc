#include "services/dds/agent_service.h"

#include "common/dds/identity.h"
#include "services/dds/agent.h"

namespace mocam::services {

using Clock = std::chrono::steady_clock;

int RunAgent(const AgentOptions& options) {
  InstallStopSignals();
  auto participant = MakeParticipant(options.dds, dds::AgentParticipantName(options.robot_id));
  Inbox inbox;
  StatusWriter status(participant, dds::ProcessRole::kAgent, options.robot_id);
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  status.Publish(msg::PROCESS_JOINED, "waiting for the scenario");
  Log("joined domain " + std::to_string(participant->domain_id()) + " (" +
      std::string(dds::ToString(participant->profile())) + " profile); waiting for the scenario");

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
  if (options.plant == PlantKind::kDriver && run->run.mode == dds::RunMode::kLockstep) {
    // A lock-step agent integrates its own state exactly, stage by stage; a robot moves on its
    // own clock and cannot be stepped: a driver plant takes part in real-time runs only.
    const std::string why = "--plant driver needs a real-time run; scenario " + run->scenario.name +
                            " runs lock-step (coordinator --mode realtime)";
    status.Publish(msg::PROCESS_FAILED, why);
    LogError(why);
    return 2;
  }
  if (options.plant == PlantKind::kDriver &&
      core::BodyOf(run->scenario, robot).kinematics == core::Kinematics::kUnicycle) {
    // The driver seam carries a point mass's world velocity and position (docs/DDS.md): a
    // differential drive's heading, forward speed and turn rate, and so its limits, are not on it.
    const std::string why = "--plant driver: robot " + options.robot_id +
                            " is a unicycle (kinematics: unicycle), and the driver protocol "
                            "(cmd_vel, pose) carries only a point mass's world velocity and "
                            "position, not its heading, forward speed and turn rate; run it with "
                            "--plant sim";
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
  Agent agent(participant, std::move(*run), robot, &status, &inbox, options.plant);
  std::vector<InboxEvent> early;
  early.reserve(pending.size());
  for (InboxEvent& e : pending) early.push_back(std::move(e));
  // The run may have ended before this agent took part: DONE exits 0, STOP 1.
  if (!agent.HandleAll(&early)) return agent.exit_status();
  return agent.Run();
}

}  // namespace mocam::services
