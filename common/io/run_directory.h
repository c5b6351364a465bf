#pragma once

/// @file
/// The files of a run directory (`mocam simulate FILE --out DIR`, the recorder's output), by name.
/// docs/OUTPUTS.md describes each.

#include <string>

namespace mocam::io {

inline constexpr const char* kScenarioFileName = "scenario.yaml";   ///< copy of the scenario file
inline constexpr const char* kTraceFileName = "trace.csv";          ///< trace_csv.h
inline constexpr const char* kSummaryFileName = "summary.json";     ///< summary_json.h
inline constexpr const char* kFiguresScriptName = "figures.gp";     ///< figures.h
inline constexpr const char* kPathsFigureName = "paths.png";        ///< the paper's Figs. 3/5
inline constexpr const char* kLyapunovFigureName = "lyapunov.png";  ///< the paper's Figs. 4/6
inline constexpr const char* kBagDirName = "bag";  ///< the run's rosbag2 bag (a directory)

/// `dir`/`name` (no separator added when `dir` is empty or already ends with '/').
inline std::string RunFile(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

}  // namespace mocam::io
