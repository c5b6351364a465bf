// The bag sub-commands of mocam that need DDS types: `mocam summary BAG` (the run rebuilt from
// its bag), `mocam replay BAG` (its messages published again), and the bag side of
// `mocam plot`. Compiled into the mocam binary, like commands.cc, so that the static
// registrations are kept by the linker.

#include <functional>
#include <memory>
#include <string>

#include "common/log/log.h"
#include "services/cli/bag_source.h"
#include "services/cli/command_registry.h"
#include "services/cli/log_option.h"
#include "services/dds/run_from_bag.h"

namespace mocam::cli {
namespace {

int RebuildFromBag(const std::string& bag, const std::string& out_dir, bool plot) {
  return services::RunFromBag({bag, out_dir, plot});
}

std::function<int()> SetupSummary(CLI::App& app) {
  auto o = std::make_shared<services::RunFromBagOptions>();
  app.add_option("BAG", o->bag, "a run's bag (DIR/bag of `mocam run --out DIR`, or its .db3)")
      ->required();
  app.add_option("--out", o->out_dir,
                 "directory for trace.csv, summary.json, scenario.yaml (and samples.csv, figures)")
      ->required();
  app.add_flag("!--no-plot", o->plot, "do not draw the figures");
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  app.footer(
      "Rebuilds the run's files from its bag by the recorder's own logic, fed the bag's messages\n"
      "in receive order with their receive times (docs/OUTPUTS.md, \"Rebuilding a run from its\n"
      "bag\"). Exit status: 0 written, 1 a file could not be written, 2 the bag cannot be read\n"
      "or holds no valid scenario.");
  return [o, level] {
    log::Init("summary", "", ParsedLogLevel(*level));
    return services::RunFromBag(*o);
  };
}

const bool kBagHookSet = [] {
  RunFromBag() = RebuildFromBag;
  return true;
}();

const RegisterCommand kSummary{
    {"summary", "Rebuild a run's trace, summary and figures from its bag", 45, SetupSummary}};

}  // namespace
}  // namespace mocam::cli
