// `mocam simulate FILE --out DIR`: the central reference run of a scenario, with its outputs
// (trace.csv, summary.json, the figures) in DIR. docs/OUTPUTS.md describes the files.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/scenario_loader.h"
#include "common/core/simulator.h"
#include "common/io/figures.h"
#include "common/io/io_error.h"
#include "common/io/number_text.h"
#include "common/io/run_directory.h"
#include "common/io/summary_json.h"
#include "common/io/trace_csv.h"
#include "common/log/log.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {
namespace {

namespace fs = std::filesystem;

/// Runs shorter than this show no progress line.
constexpr double kProgressDelay_s = 0.5;
/// At most one progress update per this interval.
constexpr double kProgressInterval_s = 0.25;

struct SimulateArgs {
  std::string file;
  std::string out_dir;
  std::string method;
  double step_s = 0.0;
  double t_max_s = 0.0;
  double record_interval_s = 0.0;
  bool no_plot = false;
  bool quiet = false;
  CLI::Option* method_opt = nullptr;
  CLI::Option* step_opt = nullptr;
  CLI::Option* t_max_opt = nullptr;
  CLI::Option* record_opt = nullptr;
};

/// One integration override given on the command line.
struct Override {
  const char* option;    ///< "--step"
  const char* key_path;  ///< the scenario key it replaces, as ValidateScenario names it
  double value;
};

/// Applies the command-line overrides to `s` and validates the result. A rejected value is a
/// ScenarioError naming the option.
void ApplyOverrides(const SimulateArgs& a, core::Scenario* s) {
  if (a.method_opt->count() > 0) {
    s->integration.method =
        a.method == "rk4" ? core::IntegratorKind::kRk4 : core::IntegratorKind::kDopri5;
  }
  std::vector<Override> given;
  if (a.step_opt->count() > 0) given.push_back({"--step", "integration.step", a.step_s});
  if (a.t_max_opt->count() > 0) given.push_back({"--t-max", "integration.t_max", a.t_max_s});
  if (a.record_opt->count() > 0) {
    given.push_back({"--record-interval", "integration.record_interval", a.record_interval_s});
  }
  for (const Override& o : given) {
    if (!core::SatisfiesBound(o.value, core::Bound::kPositive)) {
      throw core::ScenarioError({}, o.option, io::FormatNumber(o.value),
                                core::BoundRule(o.value, core::Bound::kPositive));
    }
  }
  if (a.step_opt->count() > 0) s->integration.step_s = a.step_s;
  if (a.t_max_opt->count() > 0) s->integration.t_max_s = a.t_max_s;
  if (a.record_opt->count() > 0) s->integration.record_interval_s = a.record_interval_s;
  try {
    core::ValidateScenario(*s);
  } catch (const core::ScenarioError& e) {
    // A rule between an override and a file value (t_max >= step): name the option.
    for (const Override& o : given) {
      if (e.key_path() == o.key_path) {
        throw core::ScenarioError({}, o.option, e.value(), e.rule());
      }
    }
    throw;
  }
}

/// Creates `dir` (and its parents). A directory that cannot be created is bad input.
void CreateRunDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw core::ScenarioError({}, "--out", dir,
                              "cannot create the output directory" +
                                  (ec ? ": " + ec.message() : std::string(": not a directory")));
  }
}

/// Copies the scenario file into the run directory, so that `mocam plot DIR` needs DIR alone.
void CopyScenario(const std::string& file, const std::string& dir) {
  const std::string target = io::RunFile(dir, io::kScenarioFileName);
  std::error_code ec;
  if (fs::exists(target, ec) && fs::equivalent(file, target, ec)) return;
  fs::copy_file(file, target, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    throw core::ScenarioError({}, "--out", dir, "cannot write " + target + ": " + ec.message());
  }
}

/// The progress line on stderr: only on a terminal, only for runs longer than kProgressDelay_s,
/// and at most every kProgressInterval_s.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled)
      : enabled_(enabled && ::isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}

  void Update(double t_s, double t_max_s) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (Seconds(now - start_) < kProgressDelay_s) return;
    if (shown_ && Seconds(now - last_) < kProgressInterval_s) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rsimulating: t = %.1f of %.1f s (%3.0f%%)  ", t_s, t_max_s,
                 100.0 * t_s / t_max_s);
    std::fflush(stderr);
  }

  /// Erases the line if it was shown.
  void Clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r%60s\r", "");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

  bool enabled_;
  bool shown_ = false;
  Clock::time_point start_;
  Clock::time_point last_;
};

std::string Human(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string When(const std::optional<double>& t) {
  return t ? "at t = " + Human(*t) + " s" : std::string("never");
}

void PrintSummary(const core::Scenario& s, const core::SimulationResult& r,
                  const std::vector<std::string>& files) {
  const core::RunSummary& m = r.summary;
  const core::IntegrationOptions& o = s.integration;
  std::ostream& out = std::cout;
  out << s.name << ": " << (m.converged ? "converged" : "did NOT converge")
      << (r.stop_reason == "converged" ? std::string() : " (" + r.stop_reason + ")")
      << " at t = " << Human(m.t_end) << " s; " << io::IntegratorName(o.method)
      << (o.method == core::IntegratorKind::kRk4
              ? ", h = " + Human(o.step_s) + " s, "
              : ", tolerances " + Human(o.abs_tol) + " abs / " + Human(o.rel_tol) + " rel, ")
      << r.steps << " steps, " << r.evaluations << " evaluations\n";
  if (m.stall) out << "  " << core::DescribeStall(s, *m.stall) << "\n";
  out << "  final L              " << Human(m.final_L) << "\n";
  out << "  L monotone           " << (m.L_monotone ? "yes" : "NO") << " (max rise "
      << Human(m.max_L_increase) << ", tolerance " << Human(m.L_monotone_tolerance)
      << " x max(1, L))\n";
  out << "  max CCL deviation    " << Human(m.max_ccl_deviation) << " m\n";
  out << "  obstacle clearance   "
      << (m.min_obstacle_clearance ? Human(*m.min_obstacle_clearance) + " m (min)"
                                   : std::string("- (no obstacles)"))
      << "\n";
  out << "  robot clearance      "
      << (m.min_robot_clearance ? Human(*m.min_robot_clearance) + " m (min)"
                                : std::string("- (no avoiding pairs)"))
      << "\n";
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    out << "  shadowee " << s.shadowees[k].id
        << ": arrived in its target disk: " << When(m.arrival_time[k]) << "\n";
  }
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    out << "  shadower " << s.shadowers[j].id << ": captured "
        << s.shadowees[static_cast<std::size_t>(s.shadowers[j].chases)].id << ": "
        << When(m.capture_time[j]) << "\n";
  }
  out << "  files:";
  for (const std::string& f : files) out << " " << f;
  out << "\n";
}

int RunSimulate(const SimulateArgs& a) {
  core::Scenario scenario = core::LoadScenarioFile(a.file);
  ApplyOverrides(a, &scenario);
  CreateRunDirectory(a.out_dir);
  CopyScenario(a.file, a.out_dir);
  std::vector<std::string> files{io::RunFile(a.out_dir, io::kScenarioFileName)};

  ProgressLine progress(!a.quiet);
  core::SimulationHooks hooks;
  hooks.progress = [&progress](double t_s, double t_max_s) { progress.Update(t_s, t_max_s); };
  const core::SimulationResult result = core::Simulate(scenario, hooks);
  progress.Clear();

  try {
    const std::string trace_path = io::RunFile(a.out_dir, io::kTraceFileName);
    {
      io::TraceCsvWriter trace(trace_path, scenario);
      for (const core::TraceRow& row : result.rows) trace.Append(row);
      trace.Flush();
    }
    files.push_back(trace_path);
    const std::string summary_path = io::RunFile(a.out_dir, io::kSummaryFileName);
    io::WriteJsonFile(summary_path, io::SummaryJson(result.summary, scenario,
                                                    io::SimulationMetadata(scenario, result)));
    files.push_back(summary_path);
    if (!a.no_plot) {
      const io::FigureResult figures =
          io::DrawFigures(a.out_dir, scenario, io::ReadTraceCsv(trace_path));
      files.insert(files.end(), figures.files.begin(), figures.files.end());
      if (!figures.drawn) log::Warn(figures.message);
    }
  } catch (const io::IoError& e) {
    log::Error(e.what());
    return kExitFailure;
  }

  if (!a.quiet) PrintSummary(scenario, result, files);
  return result.summary.converged ? kExitOk : kExitFailure;
}

std::function<int()> SetupSimulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  app.add_option("file", a->file, "Scenario file (YAML, docs/SCENARIO_FORMAT.md)")->required();
  app.add_option("--out", a->out_dir, "Output directory (created if needed)")->required();
  a->method_opt = app.add_option("--method", a->method, "Integrator, overrides integration.method")
                      ->check(CLI::IsMember({"rk4", "dopri5"}));
  a->step_opt = app.add_option("--step", a->step_s,
                               "Step h in s (RK4) or initial step (DOPRI5), > 0; overrides "
                               "integration.step");
  a->t_max_opt =
      app.add_option("--t-max", a->t_max_s, "End time in s, > 0; overrides integration.t_max");
  a->record_opt = app.add_option("--record-interval", a->record_interval_s,
                                 "Spacing of trace rows in s, > 0; overrides "
                                 "integration.record_interval");
  app.add_flag("--no-plot", a->no_plot, "Do not draw the figures (trace and summary only)");
  app.add_flag("--quiet", a->quiet, "No progress line and no closing summary on stdout");
  app.footer(
      "Writes DIR/scenario.yaml (a copy of FILE), DIR/trace.csv, DIR/summary.json and, unless\n"
      "--no-plot, DIR/figures.gp, DIR/paths.png and DIR/lyapunov.png (docs/OUTPUTS.md).\n"
      "Exit status: 0 if the run converged, 1 if it did not (t_max reached, stalled, the domain "
      "left) or\n"
      "its outputs could not be written, 2 for a bad command line or scenario (nothing is run).");
  return [a]() { return RunSimulate(*a); };
}

const RegisterCommand kRegisterSimulate{
    {"simulate", "Run a scenario in the central reference simulator and write its outputs", 20,
     SetupSimulate}};

}  // namespace
}  // namespace mocam::cli
