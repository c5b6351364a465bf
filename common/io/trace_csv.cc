#include "common/io/trace_csv.h"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "common/core/index.h"
#include "common/core/measures.h"
#include "common/core/robot_ids.h"
#include "common/io/io_error.h"
#include "common/io/number_text.h"

namespace mocam::io {
namespace {

void AppendCell(double value, std::string* line) {
  line->push_back(',');
  AppendNumber(value, line);
}

/// Splits one CSV line at commas (trace files never quote: ids match [A-Za-z][A-Za-z0-9_]*).
std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return cells;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

}  // namespace

std::vector<std::string> TraceColumnNames(const core::LyapunovFunction& L) {
  const core::Scenario& s = L.scenario();
  const core::StateLayout layout(s);
  std::vector<std::string> names{"t"};
  for (int i = 0; i < s.num_robots(); ++i) {
    const std::string& id = core::RobotId(s, i);
    for (const char* c : {".x", ".y", ".vx", ".vy"}) names.push_back(id + c);
    if (i >= s.num_shadowees() && layout.at_infinity(i - s.num_shadowees())) {
      names.push_back(id + ".s");  // docs/MATH.md G: its one state entry
    } else if (i >= s.num_shadowees()) {
      names.push_back(id + ".r");
      names.push_back(id + ".theta");
    }
    if (layout.is_unicycle(i)) {
      for (const char* c : {".heading", ".v", ".omega"}) names.push_back(id + c);
    }
  }
  for (const char* c : {"L", "Ldot", "Ldot_dq"}) names.emplace_back(c);
  for (const core::Shadower& sh : s.shadowers) names.push_back(sh.id + ".ccl");
  for (const core::Shadower& sh : s.shadowers) names.push_back(sh.id + ".capture_dist");
  for (const core::Shadowee& se : s.shadowees) names.push_back(se.id + ".target_dist");
  if (!s.obstacles.empty()) {
    for (int i = 0; i < s.num_robots(); ++i)
      names.push_back(core::RobotId(s, i) + ".obstacle_clearance");
  }
  if (!L.pairs().empty()) names.emplace_back("robot_clearance");
  for (int i = 0; i < s.num_robots(); ++i) {
    names.push_back(core::RobotId(s, i) + ".ux");
    names.push_back(core::RobotId(s, i) + ".uy");
  }
  return names;
}

std::vector<std::string> TraceColumnNames(const core::Scenario& scenario) {
  return TraceColumnNames(core::LyapunovFunction(scenario));
}

TraceCsvWriter::TraceCsvWriter(const std::string& path, const core::Scenario& scenario)
    : L_(scenario), layout_(scenario), columns_(TraceColumnNames(L_)), name_(path) {
  file_ = std::make_unique<std::ofstream>(path, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!file_->is_open()) throw IoError(path + ": cannot create the trace file");
  out_ = file_.get();
  WriteHeader();
}

TraceCsvWriter::TraceCsvWriter(std::ostream& out, const core::Scenario& scenario)
    : L_(scenario),
      layout_(scenario),
      columns_(TraceColumnNames(L_)),
      out_(&out),
      name_("<stream>") {
  WriteHeader();
}

TraceCsvWriter::~TraceCsvWriter() {
  // Errors were reported by Append()/Flush(); a destructor must not throw.
  if (out_ != nullptr) out_->flush();
}

void TraceCsvWriter::WriteHeader() {
  line_.clear();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c > 0) line_.push_back(',');
    line_ += columns_[c];
  }
  line_.push_back('\n');
  out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
  CheckStream("write the header of");
}

void TraceCsvWriter::CheckStream(const char* what) const {
  if (out_->fail()) throw IoError(name_ + ": cannot " + what + " the trace file");
}

void TraceCsvWriter::Append(const core::TraceRow& row) {
  const core::Scenario& s = L_.scenario();
  const std::size_t robots = core::Idx(s.num_robots());
  // A team without unicycles leaves heading, v and ω unread, so producers need not fill them.
  const bool unicycle_columns_filled =
      layout_.num_unicycles() == 0 ||
      (row.heading.size() == robots && row.forward_speed.size() == robots &&
       row.turn_rate.size() == robots);
  if (row.x.size() != layout_.size() || row.position.size() != robots ||
      row.velocity.size() != robots || row.input.size() != robots || !unicycle_columns_filled) {
    throw std::invalid_argument("TraceCsvWriter::Append: the row does not hold every robot of " +
                                s.name);
  }
  line_.clear();
  AppendNumber(row.t, &line_);
  for (int i = 0; i < s.num_robots(); ++i) {
    AppendCell(row.position[core::Idx(i)].x(), &line_);
    AppendCell(row.position[core::Idx(i)].y(), &line_);
    AppendCell(row.velocity[core::Idx(i)].x(), &line_);
    AppendCell(row.velocity[core::Idx(i)].y(), &line_);
    if (layout_.is_shadower(i)) {
      const int j = i - s.num_shadowees();
      AppendCell(row.x[layout_.r(j)], &line_);  // r_j, or s_j at infinity
      if (!layout_.at_infinity(j)) AppendCell(row.x[layout_.theta(j)], &line_);
    }
    if (layout_.is_unicycle(i)) {
      AppendCell(row.heading[core::Idx(i)], &line_);
      AppendCell(row.forward_speed[core::Idx(i)], &line_);
      AppendCell(row.turn_rate[core::Idx(i)], &line_);
    }
  }
  AppendCell(row.L, &line_);
  AppendCell(row.L_dot, &line_);
  // Ldot_dq: backward difference quotient of L along the recorded trajectory (docs/MATH.md D).
  line_.push_back(',');
  if (last_t_ && row.t > *last_t_) AppendNumber((row.L - last_L_) / (row.t - *last_t_), &line_);
  last_t_ = row.t;
  last_L_ = row.L;

  const core::InstantMeasures m = core::Measure(L_, row.position);
  for (double d : m.ccl_deviation) AppendCell(d, &line_);
  for (double d : m.capture_distance) AppendCell(d, &line_);
  for (double d : m.target_distance) AppendCell(d, &line_);
  if (!s.obstacles.empty()) {
    for (double d : m.obstacle_clearance) AppendCell(d, &line_);
  }
  if (!L_.pairs().empty()) AppendCell(m.robot_clearance, &line_);
  for (const core::Vec2& u : row.input) {
    AppendCell(u.x(), &line_);
    AppendCell(u.y(), &line_);
  }
  line_.push_back('\n');
  out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
  CheckStream("write a row of");
  ++rows_written_;
}

void TraceCsvWriter::Flush() {
  out_->flush();
  CheckStream("flush");
}

TraceTable::TraceTable(std::vector<std::string> header, std::vector<std::vector<double>> columns)
    : header_(std::move(header)), columns_(std::move(columns)) {
  if (header_.size() != columns_.size()) {
    throw std::invalid_argument("TraceTable: header and columns differ in number");
  }
  for (const std::vector<double>& c : columns_) {
    if (c.size() != columns_.front().size()) {
      throw std::invalid_argument("TraceTable: columns differ in length");
    }
  }
}

std::optional<std::size_t> TraceTable::Find(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return c;
  }
  return std::nullopt;
}

const std::vector<double>& TraceTable::Column(const std::string& name) const {
  const std::optional<std::size_t> c = Find(name);
  if (!c) throw IoError("trace has no column '" + name + "'");
  return columns_[*c];
}

TraceTable ReadTraceCsv(const std::string& path) {
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in.is_open()) throw IoError(path + ": cannot open the trace file");
  return ReadTraceCsv(in, path);
}

TraceTable ReadTraceCsv(std::istream& in, const std::string& source_name) {
  std::string line;
  std::size_t line_number = 0;
  const auto fail = [&](const std::string& why) -> IoError {
    return IoError(source_name + ":" + std::to_string(line_number) + ": " + why);
  };
  const auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };

  if (!next_line()) {
    line_number = 1;
    throw fail("empty file, expected the header row");
  }
  std::vector<std::string> header;
  for (std::string_view cell : SplitCells(line)) {
    std::string name(cell);
    if (name.empty()) throw fail("empty column name in the header");
    for (const std::string& seen : header) {
      if (seen == name) throw fail("duplicate column '" + name + "'");
    }
    header.push_back(std::move(name));
  }

  std::vector<std::vector<double>> columns(header.size());
  while (next_line()) {
    if (line.empty()) continue;  // a trailing empty line is harmless
    const std::vector<std::string_view> cells = SplitCells(line);
    if (cells.size() != header.size()) {
      throw fail(std::to_string(cells.size()) + " cells, the header has " +
                 std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double value = std::nan("");
      if (!cells[c].empty() && !ParseNumber(cells[c], &value)) {
        throw fail("column '" + header[c] + "': '" + std::string(cells[c]) + "' is not a number");
      }
      columns[c].push_back(value);
    }
  }
  if (in.bad()) throw fail("read error");
  return TraceTable(std::move(header), std::move(columns));
}

}  // namespace mocam::io
