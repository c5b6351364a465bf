// The checks of a fleet file against the scenario it runs (docs/ROBOTS.md, "Rules against the
// scenario"), with errors at the fleet's own keys.

#include <optional>
#include <string>

#include "common/core/scenario_error.h"
#include "common/core/scenario_validation.h"
#include "common/core/strict_yaml.h"
#include "common/runtime/fleet.h"
#include "common/runtime/fleet_summary.h"

namespace mocam::runtime {
namespace {

using core::Child;

/// One robot of the scenario as the fleet checks see it.
struct ScenarioRobot {
  std::string path;  ///< "shadowees[0]" or "shadowers[1]"
  bool is_shadower = false;
  core::Kinematics kinematics = core::Kinematics::kHolonomic;
  std::optional<double> max_speed;
  std::optional<double> max_turn_rate;
};

std::optional<ScenarioRobot> FindRobot(const core::Scenario& s, const std::string& id) {
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    const core::Shadowee& e = s.shadowees[k];
    if (e.id == id) {
      return ScenarioRobot{core::Item("shadowees", k), false, e.kinematics, e.max_speed,
                           e.unicycle.max_turn_rate};
    }
  }
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    const core::Shadower& h = s.shadowers[j];
    if (h.id == id) {
      return ScenarioRobot{core::Item("shadowers", j), true, h.kinematics, h.max_speed,
                           h.unicycle.max_turn_rate};
    }
  }
  return std::nullopt;
}

}  // namespace

void ValidateFleetAgainst(const Fleet& fleet, const core::Scenario& scenario) {
  const auto fail = [&](const std::string& path, const std::string& value,
                        const std::string& rule) {
    throw core::ScenarioError(fleet.where.Find(path), path, value, rule);
  };
  const std::string in_scenario =
      scenario.source.empty() ? "the scenario" : "the scenario " + scenario.source;
  for (const auto& [id, robot] : fleet.robots) {
    const std::string path = Child("robots", id);
    const std::optional<ScenarioRobot> r = FindRobot(scenario, id);
    if (!r) {
      std::string ids;
      for (const core::Shadowee& e : scenario.shadowees) ids += (ids.empty() ? "" : ", ") + e.id;
      for (const core::Shadower& h : scenario.shadowers) ids += (ids.empty() ? "" : ", ") + h.id;
      fail(path, "", "no robot of " + in_scenario + " has this id; its robots: " + ids);
    }
    const std::string label = r->path + " '" + id + "'";
    const std::string plant_path = Child(path, "plant");
    const std::string plant = PlantName(robot.plant);
    if (robot.plant == PlantType::kObserved && r->is_shadower) {
      fail(plant_path, plant,
           "only a shadowee may be observed (a robot mocam does not command); " + label + " of " +
               in_scenario + " is a shadower");
    }
    if (robot.command) {
      const bool unicycle = r->kinematics == core::Kinematics::kUnicycle;
      const std::string frame_path = Child(Child(path, "command"), "frame");
      if (robot.command->frame == CommandFrame::kBody && !unicycle) {
        fail(frame_path, "body",
             "a body-frame command (forward speed and turn rate) is for a differential drive; " +
                 label + " is holonomic in " + in_scenario +
                 " (use frame: world, or kinematics: unicycle there)");
      }
      if (robot.command->frame == CommandFrame::kWorld && unicycle) {
        fail(frame_path, "world",
             "a world-frame velocity is for a holonomic robot; " + label +
                 " is a unicycle (kinematics: unicycle) in " + in_scenario + " (use frame: body)");
      }
    }
    if (robot.plant == PlantType::kRos2) {
      if (!r->max_speed) {
        fail(plant_path, plant,
             "the commands sent to a robot must be bounded: " + label + " has no max_speed in " +
                 in_scenario + " (set " + r->path + ".max_speed or defaults.max_speed)");
      }
      if (r->kinematics == core::Kinematics::kUnicycle && !r->max_turn_rate) {
        fail(plant_path, plant,
             "the commands sent to a robot must be bounded: the unicycle " + label +
                 " has no max_turn_rate in " + in_scenario + " (set " + r->path +
                 ".max_turn_rate or defaults.max_turn_rate)");
      }
    }
    if (robot.plant != PlantType::kSim) {
      if (scenario.run.mode != core::RunMode::kRealtime) {
        fail(plant_path, plant,
             "a run with a ros2 or observed robot runs in real time: run.mode of " + in_scenario +
                 " is lockstep (set run.mode: realtime)");
      }
      if (scenario.run.time_scale != 1.0) {
        fail(plant_path, plant,
             "a run with a ros2 or observed robot runs at the wall clock's pace: run.time_scale "
             "of " +
                 in_scenario + " is " + core::FormatNumber(scenario.run.time_scale) +
                 " (it must be 1)");
      }
    }
  }
}

}  // namespace mocam::runtime
