#pragma once

/// @file
/// `mocam agent --id ROBOT`: one robot as its own process. Takes its role and parameters from
/// the published scenario, computes its own share of controller (6) from its own state and the
/// admitted states of the robots it needs (LyapunovFunction::RequiredRobots; in lock-step
/// runtime::LockstepPeers), advances its plant, and publishes its state; lock-step or real time
/// as the scenario's run says.

#include <chrono>
#include <string>

#include "common/dds/conversions.h"
#include "common/runtime/fleet.h"
#include "services/cli/dds_options.h"

namespace mocam::services {

/// What the agent's velocity commands move (`--plant`), when no fleet file says.
enum class PlantKind {
  kSimulated,  ///< `sim`: simulated in-process (runtime::SimulatedPlant, SimulatedUnicycle)
  /// `driver`: the ROS 2 robot of runtime::DefaultRos2Robot (world-frame Twist and PoseStamped
  /// on /mocam/robot/<id>/…; Ros2Plant; real time at time scale 1, holonomic robots only)
  kDriver,
};

struct AgentOptions {
  std::string robot_id;
  DdsCliOptions dds;
  PlantKind plant = PlantKind::kSimulated;
  /// `--fleet FILE`: the robot's plant is its entry there (docs/ROBOTS.md); "" for none.
  std::string fleet_file;
  /// Give up when no valid scenario naming this robot arrives within this long.
  std::chrono::seconds scenario_timeout{120};
};

/// The reason a robot embodied as `robot` cannot take part in `run` (robot index `index`), or ""
/// if it can: a ROS 2 or observed robot moves on its own clock, so the run must be real time at
/// time scale 1 (a lock-step run would step it through RK4 stages; a time scale would reach its
/// hardware's commands). `how` names the option that chose the plant, for the message.
std::string PlantRefusal(const runtime::FleetRobot& robot, const dds::ScenarioAndRun& run,
                         int index, const std::string& how);

/// Runs the agent until the coordinator ends the run. Returns the process exit status:
/// 0 run done, 1 run stopped or failed, 2 bad input (unknown robot, bad scenario or fleet file, a
/// fleet file that does not fit the scenario, a ROS 2 plant in a lock-step run or at a time scale
/// other than 1, `--plant driver` for a unicycle).
int RunAgent(const AgentOptions& options);

}  // namespace mocam::services
