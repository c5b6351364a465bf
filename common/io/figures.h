#pragma once

/// @file
/// The figures of a run, drawn by gnuplot from trace.csv: paths.png (the paper's Figs. 3 and 5:
/// every robot's path, the camouflage constraint lines at a few instants, obstacles, targets,
/// focal points, and each unicycle's body and heading at those instants) and lyapunov.png
/// (Figs. 4 and 6: L(t) and L̇(t)).
///
/// The figures are not drawn here: a gnuplot script, figures.gp, is generated into the run
/// directory and gnuplot is run on it in that directory. The script names its files relative to
/// the directory, so `cd DIR && gnuplot figures.gp` redraws them, and it can be edited by hand.

#include <optional>
#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/io/trace_csv.h"

namespace mocam::io {

/// Number of instants at which each shadower's camouflage constraint line is drawn.
inline constexpr int kCclSnapshots = 6;

/// The gnuplot script that draws paths.png and lyapunov.png from trace.csv in the current
/// directory. `trace` is the content of that trace.csv (for the ranges and the constraint lines);
/// it must have the columns of `scenario` (TraceColumnNames) and at least one row, else IoError.
std::string GnuplotScript(const core::Scenario& scenario, const TraceTable& trace);

/// The gnuplot executable found on PATH, if any.
std::optional<std::string> FindGnuplot();

/// What DrawFigures() did.
struct FigureResult {
  bool drawn = false;              ///< gnuplot ran and exited with status 0
  std::string message;             ///< why not, when not drawn
  std::vector<std::string> files;  ///< the files written (the script, and the figures if drawn)
};

/// Writes `run_dir`/figures.gp and runs gnuplot on it with `run_dir` as working directory
/// (fork and exec, no shell), which writes paths.png and lyapunov.png there. `trace` must be the
/// content of `run_dir`/trace.csv. A missing or failing gnuplot is reported in the result, not
/// thrown; IoError if the script cannot be written or `trace` does not fit `scenario`.
FigureResult DrawFigures(const std::string& run_dir, const core::Scenario& scenario,
                         const TraceTable& trace);

}  // namespace mocam::io
