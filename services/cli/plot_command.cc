// `mocam plot PATH [--out DIR]`: draws the figures of a run (docs/OUTPUTS.md) from a run
// directory (its trace.csv and scenario.yaml), a trace file (scenario.yaml beside it), or a
// bag (the run rebuilt from it first, as `mocam summary BAG` does).

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/core/scenario_loader.h"
#include "common/io/figures.h"
#include "common/io/io_error.h"
#include "common/io/run_directory.h"
#include "common/io/trace_csv.h"
#include "common/log/log.h"
#include "services/cli/bag_source.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {
namespace {

namespace fs = std::filesystem;

/// Draws the figures of run directory `dir` from its trace.csv and scenario.yaml.
int DrawRun(const std::string& dir) {
  const core::Scenario scenario = core::LoadScenarioFile(io::RunFile(dir, io::kScenarioFileName));
  const std::string trace_path = io::RunFile(dir, io::kTraceFileName);
  io::TraceTable trace;
  try {
    trace = io::ReadTraceCsv(trace_path);
  } catch (const io::IoError& e) {
    log::Error(e.what());
    return kExitBadInput;
  }
  const std::vector<std::string> expected = io::TraceColumnNames(scenario);
  if (trace.header() != expected) {
    log::Error(trace_path + ": the columns are not those of scenario '" + scenario.name + "' in " +
               io::RunFile(dir, io::kScenarioFileName));
    return kExitBadInput;
  }
  if (trace.num_rows() == 0) {
    log::Error(trace_path + ": no rows, nothing to draw");
    return kExitBadInput;
  }

  io::FigureResult figures;
  try {
    figures = io::DrawFigures(dir, scenario, trace);
  } catch (const io::IoError& e) {
    log::Error(e.what());
    return kExitFailure;
  }
  if (!figures.drawn) {
    log::Error(figures.message);
    return kExitFailure;
  }
  std::cout << "wrote";
  for (const std::string& f : figures.files) std::cout << " " << f;
  std::cout << "\n";
  return kExitOk;
}

/// Copies `trace` and `scenario` into `out` as its trace.csv and scenario.yaml, so that the
/// figures' script, which names them relative to its directory, finds them there.
int CopyRun(const fs::path& trace, const fs::path& scenario, const std::string& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  for (const auto& [from, name] :
       {std::pair{trace, io::kTraceFileName}, std::pair{scenario, io::kScenarioFileName}}) {
    const fs::path to = fs::path(out) / name;
    if (!ec && !fs::equivalent(from, to, ec)) {
      ec.clear();
      fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    }
    if (ec) {
      log::Error("--out " + out + ": cannot copy " + from.string() + " there (" + ec.message() +
                 ")");
      return kExitFailure;
    }
  }
  return kExitOk;
}

int RunPlot(const std::string& path, const std::string& out) {
  std::error_code ec;
  const bool bag = LooksLikeBag(path);
  // A run directory whose recorder left only its bag (killed before the trace was written).
  const bool run_with_bag_only = !bag && fs::is_directory(path, ec) &&
                                 !fs::exists(fs::path(path) / io::kTraceFileName, ec) &&
                                 LooksLikeBag((fs::path(path) / "bag").string());
  if (bag || run_with_bag_only) {
    if (!RunFromBag()) {
      log::Error(path + ": this mocam is built without DDS and cannot read a bag's messages");
      return kExitBadInput;
    }
    if (bag && out.empty()) {
      log::Error(path + " is a bag: give --out DIR for the run rebuilt from it");
      return kExitBadInput;
    }
    const std::string bag_path = bag ? path : (fs::path(path) / "bag").string();
    const std::string dir = out.empty() ? path : out;
    // The figures are drawn here, so that a missing gnuplot fails `mocam plot` as it does for
    // a run directory.
    const int rebuilt = RunFromBag()(bag_path, dir, /*plot=*/false);
    return rebuilt != kExitOk ? rebuilt : DrawRun(dir);
  }
  if (fs::is_directory(path, ec)) {
    if (out.empty()) return DrawRun(path);
    const int copied =
        CopyRun(fs::path(path) / io::kTraceFileName, fs::path(path) / io::kScenarioFileName, out);
    return copied != kExitOk ? copied : DrawRun(out);
  }
  if (fs::is_regular_file(path, ec)) {
    const fs::path trace(path);
    const fs::path scenario = trace.parent_path() / io::kScenarioFileName;
    if (!fs::is_regular_file(scenario, ec)) {
      log::Error(path + ": no " + io::kScenarioFileName + " beside the trace");
      return kExitBadInput;
    }
    if (out.empty()) {
      if (trace.filename() != io::kTraceFileName) {
        log::Error(path + ": a trace not named " + std::string(io::kTraceFileName) +
                   " is drawn into --out DIR");
        return kExitBadInput;
      }
      return DrawRun(trace.parent_path().empty() ? "." : trace.parent_path().string());
    }
    const int copied = CopyRun(trace, scenario, out);
    return copied != kExitOk ? copied : DrawRun(out);
  }
  log::Error(path + ": not a run directory, a trace or a bag");
  return kExitBadInput;
}

std::function<int()> SetupPlot(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app.add_option("path", *path,
                 "A run directory (`mocam simulate --out DIR`, a recorder's), a trace.csv (with "
                 "scenario.yaml beside it) or a bag (a run's DIR/bag)")
      ->required();
  app.add_option("--out", *out,
                 "Directory to draw into (required for a bag: the run rebuilt from it is written "
                 "there, as by `mocam summary BAG --out DIR`)");
  app.footer(
      "Regenerates figures.gp and runs gnuplot on it, which writes paths.png and lyapunov.png,\n"
      "in the run directory or --out DIR. Exit status: 0 if drawn, 1 if gnuplot is missing or\n"
      "failed, 2 if the path, its scenario.yaml, its trace.csv or the bag is missing or\n"
      "malformed.");
  return [path, out]() { return RunPlot(*path, *out); };
}

const RegisterCommand kRegisterPlot{
    {"plot", "Draw the figures of a run directory, a trace or a bag (paths.png, lyapunov.png)", 30,
     SetupPlot}};

}  // namespace
}  // namespace mocam::cli
