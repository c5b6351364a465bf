#pragma once

/// @file
/// trace.csv: one row per recorded instant of a run (columns in docs/OUTPUTS.md), written as the
/// rows arrive, and its reader.
///
/// Columns, in this order, robots in scenario order (shadowees, then shadowers):
///   t;
///   per robot <id>.x,<id>.y,<id>.vx,<id>.vy, for a shadower also <id>.r,<id>.theta (one at
///   infinity, docs/MATH.md G: <id>.s), and for a
///   unicycle also <id>.heading,<id>.v,<id>.omega (ψ, forward speed, turn rate; docs/MATH.md F);
///   L, Ldot (L̇ = Σ w·u, = −Σ δ|u|² of (6)), Ldot_dq ((L_n − L_{n−1}) / (t_n − t_{n−1}), empty on
///   the first row);
///   the measures of docs/MATH.md D (core::Measure): <id>.ccl per shadower, <id>.capture_dist per
///   shadower, <id>.target_dist per shadowee, <id>.obstacle_clearance per robot (only with
///   obstacles), robot_clearance (only with avoiding pairs);
///   per robot <id>.ux,<id>.uy, the input of (6).
/// Every number is the shortest decimal text that reads back bit-exactly (number_text.h).

#include <cstddef>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/core/lyapunov.h"
#include "common/core/simulator.h"

namespace mocam::io {

/// The column names of trace.csv for the scenario of `L`, in file order.
std::vector<std::string> TraceColumnNames(const core::LyapunovFunction& L);

/// As above for a valid `scenario`.
std::vector<std::string> TraceColumnNames(const core::Scenario& scenario);

/// Streaming writer of trace.csv. The header is written on construction, each Append() writes one
/// row; the instant measures and Ldot_dq are computed here from the row, so every producer of a
/// trace (the central simulator, the distributed recorder) gets the same columns.
class TraceCsvWriter {
 public:
  /// Creates (or truncates) the file at `path` and writes the header. Throws IoError if the file
  /// cannot be created. `scenario` must be valid.
  TraceCsvWriter(const std::string& path, const core::Scenario& scenario);

  /// Writes to `out`, which must outlive the writer. `scenario` must be valid.
  TraceCsvWriter(std::ostream& out, const core::Scenario& scenario);

  TraceCsvWriter(const TraceCsvWriter&) = delete;
  TraceCsvWriter& operator=(const TraceCsvWriter&) = delete;
  ~TraceCsvWriter();

  /// Writes the row of one instant. Rows must come in increasing time; Ldot_dq is left empty on
  /// the first row and when t does not increase. `row` must hold every robot (x, position,
  /// velocity and input sized for the scenario; heading, forward_speed and turn_rate too when the
  /// scenario has a unicycle), else std::invalid_argument. Throws IoError when
  /// the stream fails.
  void Append(const core::TraceRow& row);

  /// Flushes the stream (a recorder calls this now and then so a crash loses little). Throws
  /// IoError when the stream has failed.
  void Flush();

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows_written() const { return rows_written_; }

 private:
  void WriteHeader();
  void CheckStream(const char* what) const;

  core::LyapunovFunction L_;
  core::StateLayout layout_;
  std::vector<std::string> columns_;
  std::unique_ptr<std::ofstream> file_;  ///< set when the writer owns the file
  std::ostream* out_ = nullptr;
  std::string name_;  ///< the file name for messages ("<stream>" for a caller's stream)
  std::string line_;  ///< row buffer, reused
  std::optional<double> last_t_;
  double last_L_ = 0.0;
  std::size_t rows_written_ = 0;
};

/// A trace file read back: the header and every column by name. Empty cells are NaN.
class TraceTable {
 public:
  TraceTable() = default;
  /// `columns[c]` holds column `header[c]`; all columns have the same length.
  TraceTable(std::vector<std::string> header, std::vector<std::vector<double>> columns);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t num_rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  std::size_t num_columns() const { return header_.size(); }

  /// Position of column `name` in the header, if present.
  std::optional<std::size_t> Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name).has_value(); }

  /// The values of column `name`, one per row. Throws IoError if there is no such column.
  const std::vector<double>& Column(const std::string& name) const;
  /// The values of column `index` (0-based position in the header).
  const std::vector<double>& Column(std::size_t index) const { return columns_.at(index); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<double>> columns_;
};

/// Reads trace.csv at `path`. Throws IoError if the file cannot be read or is malformed (a row
/// with the wrong number of cells, a cell that is not a number, a duplicate or empty column name),
/// naming the file and line.
TraceTable ReadTraceCsv(const std::string& path);

/// As above from a stream; `source_name` stands for the file in messages.
TraceTable ReadTraceCsv(std::istream& in, const std::string& source_name);

}  // namespace mocam::io
