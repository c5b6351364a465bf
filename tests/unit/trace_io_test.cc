// trace.csv: the column layout (docs/OUTPUTS.md), the bit-exact write → read round trip that
// lets distributed runs be compared with simulate runs from their files, the difference quotient
// Ldot_dq against L̇ = −Σ δ|u|², and the reader's rejection of malformed files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/index.h"
#include "common/core/measures.h"
#include "common/core/scenario_validation.h"
#include "common/core/simulator.h"
#include "common/core/state.h"
#include "common/io/io_error.h"
#include "common/io/number_text.h"
#include "common/io/trace_csv.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::io {
namespace {

using core::Scenario;
using core::TraceRow;
using Names = std::vector<std::string>;

/// Two shadowees and three shadowers (two chase prey_a from different focal points), one
/// obstacle, safety radii: every column group of the trace is present, robot_clearance included.
Scenario TwoPreyThreeHunters() {
  Scenario s = testing::PaperScenario1();
  s.name = "two-prey-three-hunters";
  s.shadowees.clear();
  s.shadowers.clear();
  const auto prey = [&s](const std::string& id, core::Vec2 p0, core::Vec2 target) {
    core::Shadowee k;
    k.id = id;
    k.initial_position = p0;
    k.target = target;
    k.safety_radius = 0.3;
    s.shadowees.push_back(k);
  };
  const auto hunter = [&s](const std::string& id, core::Vec2 f, int chases, double r) {
    core::Shadower j;
    j.id = id;
    j.focal_point = f;
    j.chases = chases;
    j.initial_r = r;
    const core::Vec2 d = s.shadowees[static_cast<std::size_t>(chases)].initial_position - f;
    j.initial_theta = std::atan2(d.y(), d.x());  // on the camouflage constraint line
    j.safety_radius = 0.3;
    s.shadowers.push_back(j);
  };
  prey("prey_a", {20, 0}, {10, 30});
  prey("prey_b", {-20, 5}, {-15, 30});
  hunter("hunter_a1", {0, -10}, 0, 10);
  hunter("hunter_a2", {40, -10}, 0, 10);
  hunter("hunter_b", {-30, -10}, 1, 8);
  s.obstacles.push_back({"rock", {0, 20}, 1.5});
  s.integration.t_max_s = 300;
  return s;
}

/// Runs `s` for at most `t_max_s` and returns its rows.
std::vector<TraceRow> RunRows(Scenario s, double t_max_s, double step_s = 0.01,
                              double record_interval_s = 0.1) {
  s.integration.t_max_s = t_max_s;
  s.integration.step_s = step_s;
  s.integration.record_interval_s = record_interval_s;
  core::ValidateScenario(s);
  return core::Simulate(s).rows;
}

std::string WriteToString(const Scenario& s, const std::vector<TraceRow>& rows) {
  std::ostringstream out;
  TraceCsvWriter writer(out, s);
  for (const TraceRow& row : rows) writer.Append(row);
  writer.Flush();
  EXPECT_EQ(writer.rows_written(), rows.size());
  return out.str();
}

std::uint64_t Bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Expects `column` of `table` to hold exactly (bit for bit) `expected`.
void ExpectBits(const TraceTable& table, const std::string& column,
                const std::vector<double>& expected) {
  const std::vector<double>& got = table.Column(column);
  ASSERT_EQ(got.size(), expected.size()) << column;
  for (std::size_t n = 0; n < got.size(); ++n) {
    ASSERT_EQ(Bits(got[n]), Bits(expected[n]))
        << column << " row " << n << ": read " << got[n] << ", wrote " << expected[n];
  }
}

TEST(TraceColumns, PaperScenario1) {
  // One line per column group of docs/OUTPUTS.md.
  // clang-format off
  const Names expected{
      "t",
      "shadowee.x", "shadowee.y", "shadowee.vx", "shadowee.vy",
      "shadower.x", "shadower.y", "shadower.vx", "shadower.vy", "shadower.r", "shadower.theta",
      "L", "Ldot", "Ldot_dq",
      "shadower.ccl", "shadower.capture_dist", "shadowee.target_dist",
      "shadowee.ux", "shadowee.uy", "shadower.ux", "shadower.uy"};
  // clang-format on
  EXPECT_EQ(TraceColumnNames(testing::PaperScenario1()), expected);
}

// The paper's scenario 1 with a second shadower at infinity (docs/MATH.md G) on the same
// shadowee, 6 m west of it.
Scenario WithABat() {
  Scenario s = testing::PaperScenario1();
  core::Shadower bat = s.shadowers[0];
  bat.id = "bat";
  bat.focal_direction = core::Vec2(1.0, 0.0);
  bat.initial_distance = 6.0;
  s.shadowers.push_back(bat);
  core::ValidateScenario(s);
  return s;
}

TEST(TraceColumns, AShadowerAtInfinityHasSInsteadOfRAndTheta) {
  // clang-format off
  const Names expected{
      "t",
      "shadowee.x", "shadowee.y", "shadowee.vx", "shadowee.vy",
      "shadower.x", "shadower.y", "shadower.vx", "shadower.vy", "shadower.r", "shadower.theta",
      "bat.x", "bat.y", "bat.vx", "bat.vy", "bat.s",
      "L", "Ldot", "Ldot_dq",
      "shadower.ccl", "bat.ccl", "shadower.capture_dist", "bat.capture_dist",
      "shadowee.target_dist",
      "shadowee.ux", "shadowee.uy", "shadower.ux", "shadower.uy", "bat.ux", "bat.uy"};
  // clang-format on
  EXPECT_EQ(TraceColumnNames(WithABat()), expected);
}

TEST(TraceColumns, PaperScenario2AddsObstacleClearancePerRobot) {
  const Names names = TraceColumnNames(testing::PaperScenario2());
  ASSERT_EQ(names.size(), 23u);
  EXPECT_EQ(names[17], "shadowee.obstacle_clearance");
  EXPECT_EQ(names[18], "shadower.obstacle_clearance");
  EXPECT_EQ(names[19], "shadowee.ux");
}

TEST(TraceColumns, TwoShadoweesThreeShadowers) {
  const Scenario s = TwoPreyThreeHunters();
  ASSERT_NO_THROW(core::ValidateScenario(s));
  // One line per column group of docs/OUTPUTS.md.
  // clang-format off
  const Names expected{
      "t",
      "prey_a.x", "prey_a.y", "prey_a.vx", "prey_a.vy",
      "prey_b.x", "prey_b.y", "prey_b.vx", "prey_b.vy",
      "hunter_a1.x", "hunter_a1.y", "hunter_a1.vx", "hunter_a1.vy", "hunter_a1.r", "hunter_a1.theta",
      "hunter_a2.x", "hunter_a2.y", "hunter_a2.vx", "hunter_a2.vy", "hunter_a2.r", "hunter_a2.theta",
      "hunter_b.x", "hunter_b.y", "hunter_b.vx", "hunter_b.vy", "hunter_b.r", "hunter_b.theta",
      "L", "Ldot", "Ldot_dq",
      "hunter_a1.ccl", "hunter_a2.ccl", "hunter_b.ccl",
      "hunter_a1.capture_dist", "hunter_a2.capture_dist", "hunter_b.capture_dist",
      "prey_a.target_dist", "prey_b.target_dist",
      "prey_a.obstacle_clearance", "prey_b.obstacle_clearance", "hunter_a1.obstacle_clearance",
      "hunter_a2.obstacle_clearance", "hunter_b.obstacle_clearance",
      "robot_clearance",
      "prey_a.ux", "prey_a.uy", "prey_b.ux", "prey_b.uy",
      "hunter_a1.ux", "hunter_a1.uy", "hunter_a2.ux", "hunter_a2.uy", "hunter_b.ux", "hunter_b.uy"};
  // clang-format on
  EXPECT_EQ(expected.size(), 54u);
  EXPECT_EQ(TraceColumnNames(s), expected);
}

TEST(TraceColumns, NoRobotClearanceWithoutPairs) {
  Scenario s = TwoPreyThreeHunters();
  s.eta = 0.0;  // no inter-robot avoidance terms: no pairs
  const Names names = TraceColumnNames(s);
  EXPECT_EQ(std::count(names.begin(), names.end(), "robot_clearance"), 0);
}

TEST(TraceCsvWriter, HeaderIsTheFirstLine) {
  const Scenario s = testing::PaperScenario1();
  const std::string text = WriteToString(s, {});
  std::string expected;
  for (const std::string& name : TraceColumnNames(s))
    expected += (expected.empty() ? "" : ",") + name;
  EXPECT_EQ(text, expected + "\n");
}

/// Writes the rows of `s` and reads them back; every cell must equal, bit for bit, what the
/// writer was given or computes (the measures, Ldot_dq) from it.
void ExpectExactRoundTrip(const Scenario& s, const std::vector<TraceRow>& rows) {
  const std::string text = WriteToString(s, rows);
  std::istringstream in(text);
  const TraceTable table = ReadTraceCsv(in, "round-trip");
  ASSERT_EQ(table.header(), TraceColumnNames(s));
  ASSERT_EQ(table.num_rows(), rows.size());

  const core::LyapunovFunction L(s);
  const core::StateLayout layout(s);
  const auto column = [&rows](auto value_of) {
    std::vector<double> c;
    for (const TraceRow& row : rows) c.push_back(value_of(row));
    return c;
  };
  ExpectBits(table, "t", column([](const TraceRow& r) { return r.t; }));
  ExpectBits(table, "L", column([](const TraceRow& r) { return r.L; }));
  ExpectBits(table, "Ldot", column([](const TraceRow& r) { return r.L_dot; }));
  std::vector<double> dq{std::nan("")};
  for (std::size_t n = 1; n < rows.size(); ++n) {
    dq.push_back((rows[n].L - rows[n - 1].L) / (rows[n].t - rows[n - 1].t));
  }
  ASSERT_TRUE(std::isnan(table.Column("Ldot_dq").front()));  // empty cell on the first row
  dq.front() = table.Column("Ldot_dq").front();
  ExpectBits(table, "Ldot_dq", dq);

  for (int i = 0; i < s.num_robots(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const bool shadower = layout.is_shadower(i);
    const std::string& id = shadower ? s.shadowers[u - s.shadowees.size()].id : s.shadowees[u].id;
    ExpectBits(table, id + ".x", column([u](const TraceRow& r) { return r.position[u].x(); }));
    ExpectBits(table, id + ".y", column([u](const TraceRow& r) { return r.position[u].y(); }));
    ExpectBits(table, id + ".vx", column([u](const TraceRow& r) { return r.velocity[u].x(); }));
    ExpectBits(table, id + ".vy", column([u](const TraceRow& r) { return r.velocity[u].y(); }));
    ExpectBits(table, id + ".ux", column([u](const TraceRow& r) { return r.input[u].x(); }));
    ExpectBits(table, id + ".uy", column([u](const TraceRow& r) { return r.input[u].y(); }));
    if (shadower && layout.at_infinity(i - s.num_shadowees())) {
      const int j = i - s.num_shadowees();
      ExpectBits(table, id + ".s", column([&](const TraceRow& r) { return r.x[layout.s(j)]; }));
      EXPECT_FALSE(table.Has(id + ".r"));
      EXPECT_FALSE(table.Has(id + ".theta"));
    } else if (shadower) {
      const int j = i - s.num_shadowees();
      EXPECT_FALSE(table.Has(id + ".s"));
      ExpectBits(table, id + ".r", column([&](const TraceRow& r) { return r.x[layout.r(j)]; }));
      ExpectBits(table, id + ".theta",
                 column([&](const TraceRow& r) { return r.x[layout.theta(j)]; }));
    }
    if (layout.is_unicycle(i)) {
      ExpectBits(table, id + ".heading", column([u](const TraceRow& r) { return r.heading[u]; }));
      ExpectBits(table, id + ".v", column([u](const TraceRow& r) { return r.forward_speed[u]; }));
      ExpectBits(table, id + ".omega", column([u](const TraceRow& r) { return r.turn_rate[u]; }));
    } else {
      EXPECT_FALSE(table.Has(id + ".heading"));
    }
  }
  std::vector<core::InstantMeasures> m;
  for (const TraceRow& row : rows) m.push_back(core::Measure(L, row.position));
  const auto measure = [&m](auto value_of) {
    std::vector<double> c;
    for (const core::InstantMeasures& mi : m) c.push_back(value_of(mi));
    return c;
  };
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    const std::string& id = s.shadowers[j].id;
    ExpectBits(table, id + ".ccl", measure([j](const auto& mi) { return mi.ccl_deviation[j]; }));
    ExpectBits(table, id + ".capture_dist",
               measure([j](const auto& mi) { return mi.capture_distance[j]; }));
  }
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    ExpectBits(table, s.shadowees[k].id + ".target_dist",
               measure([k](const auto& mi) { return mi.target_distance[k]; }));
  }
  if (!s.obstacles.empty()) {
    ExpectBits(table, s.shadowees[0].id + ".obstacle_clearance",
               measure([](const auto& mi) { return mi.obstacle_clearance[0]; }));
  }
  if (!L.pairs().empty()) {
    ExpectBits(table, "robot_clearance",
               measure([](const auto& mi) { return mi.robot_clearance; }));
  }
  // Printing what was read gives the file's text again, character for character.
  std::string again;
  for (std::size_t c = 0; c < table.num_columns(); ++c) again += (c ? "," : "") + table.header()[c];
  again += "\n";
  for (std::size_t n = 0; n < table.num_rows(); ++n) {
    for (std::size_t c = 0; c < table.num_columns(); ++c) {
      if (c > 0) again += ",";
      const double v = table.Column(c)[n];
      if (!std::isnan(v)) again += FormatNumber(v);
    }
    again += "\n";
  }
  EXPECT_EQ(again, text);
}

TEST(TraceRoundTrip, PaperScenario2IsBitExact) {
  const Scenario s = testing::PaperScenario2();
  const std::vector<TraceRow> rows = RunRows(s, 10.0);
  ASSERT_EQ(rows.size(), 101u);
  ExpectExactRoundTrip(s, rows);
}

TEST(TraceRoundTrip, TwoShadoweesThreeShadowersIsBitExact) {
  const Scenario s = TwoPreyThreeHunters();
  const std::vector<TraceRow> rows = RunRows(s, 10.0);
  ExpectExactRoundTrip(s, rows);
}

TEST(TraceRoundTrip, AShadowerAtInfinityIsBitExact) {
  const Scenario s = WithABat();
  const std::vector<TraceRow> rows = RunRows(s, 10.0);
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows.front().x[core::StateLayout(s).s(1)], 6.0);
  ExpectExactRoundTrip(s, rows);
}

TEST(TraceRoundTrip, Dopri5RowsAreBitExact) {
  Scenario s = testing::PaperScenario2();
  s.integration.method = core::IntegratorKind::kDopri5;
  ExpectExactRoundTrip(s, RunRows(s, 5.0));
}

TEST(TraceRoundTrip, AwkwardNumbersAreBitExact) {
  // A hand-made row whose state holds numbers that are hard to print: subnormals, -0, extremes.
  const Scenario s = testing::PaperScenario1();
  TraceRow row = RunRows(s, 0.01, 0.01, 0.01).front();
  const std::vector<double> awkward{0.1,
                                    1.0 / 3.0,
                                    -0.0,
                                    5e-324,
                                    2.2250738585072014e-308,
                                    1.7976931348623157e308,
                                    -123456789.123456789,
                                    M_PI};
  row.t = awkward[0];
  row.velocity[0] = {awkward[1], awkward[2]};
  row.velocity[1] = {awkward[3], awkward[4]};
  row.input[0] = {awkward[5], awkward[6]};
  row.input[1] = {awkward[7], -awkward[3]};
  std::istringstream in(WriteToString(s, {row}));
  const TraceTable table = ReadTraceCsv(in, "awkward");
  ExpectBits(table, "t", {awkward[0]});
  ExpectBits(table, "shadowee.vx", {awkward[1]});
  ExpectBits(table, "shadowee.vy", {awkward[2]});
  ExpectBits(table, "shadower.vx", {awkward[3]});
  ExpectBits(table, "shadower.vy", {awkward[4]});
  ExpectBits(table, "shadowee.ux", {awkward[5]});
  ExpectBits(table, "shadowee.uy", {awkward[6]});
  ExpectBits(table, "shadower.ux", {awkward[7]});
  ExpectBits(table, "shadower.uy", {-awkward[3]});
}

/// Paper scenario 2 with the shadowee (0) and the shadower (1) made unicycles as `unicycles` says.
Scenario WithUnicycles(std::vector<bool> unicycles) {
  Scenario s = testing::PaperScenario2();
  const auto make = [](auto* robot) {
    robot->kinematics = core::Kinematics::kUnicycle;
    robot->unicycle.look_ahead = 0.1;
    robot->safety_radius = 0.1;
  };
  if (unicycles[0]) make(&s.shadowees[0]);
  if (unicycles[1]) make(&s.shadowers[0]);
  core::ValidateScenario(s);
  return s;
}

/// The holonomic run's rows given the state layout of `s` (its unicycles' headings appended to x)
/// and per-robot heading, v and ω that differ per robot and row, including awkward numbers.
std::vector<TraceRow> WithUnicycleColumns(const Scenario& s, std::vector<TraceRow> rows) {
  const core::StateLayout layout(s);
  for (std::size_t n = 0; n < rows.size(); ++n) {
    TraceRow& row = rows[n];
    const double t = static_cast<double>(n);
    row.heading.assign(2, 0.0);
    row.forward_speed.assign(2, 0.0);
    row.turn_rate.assign(2, 0.0);
    for (int i = 0; i < 2; ++i) {
      if (!layout.is_unicycle(i)) continue;
      const auto u = core::Idx(i);
      row.heading[u] = -3.0 + 0.37 * t + i / 3.0;
      row.forward_speed[u] = 0.26 * std::sin(t) + 1e-17 * i;
      row.turn_rate[u] = n == 1 ? 5e-324 : -1.82 / (t + 1.0 + i);
      row.x.push_back(row.heading[u]);
    }
    EXPECT_EQ(row.x.size(), layout.size());
  }
  return rows;
}

TEST(TraceColumns, UnicycleAddsHeadingVOmegaAfterItsState) {
  // clang-format off
  const Names expected{
      "t",
      "shadowee.x", "shadowee.y", "shadowee.vx", "shadowee.vy",
      "shadower.x", "shadower.y", "shadower.vx", "shadower.vy", "shadower.r", "shadower.theta",
      "shadower.heading", "shadower.v", "shadower.omega",
      "L", "Ldot", "Ldot_dq"};
  // clang-format on
  const Names names = TraceColumnNames(WithUnicycles({false, true}));
  ASSERT_EQ(names.size(), 26u);
  EXPECT_EQ(Names(names.begin(), names.begin() + 17), expected);
  const Names both = TraceColumnNames(WithUnicycles({true, true}));
  ASSERT_EQ(both.size(), 29u);
  EXPECT_EQ(both[5], "shadowee.heading");
  EXPECT_EQ(both[7], "shadowee.omega");
  EXPECT_EQ(both[8], "shadower.x");
}

TEST(TraceRoundTrip, UnicycleColumnsAreBitExact) {
  const std::vector<TraceRow> holonomic = RunRows(testing::PaperScenario2(), 3.0);
  for (const std::vector<bool>& which :
       {std::vector<bool>{true, false}, {false, true}, {true, true}}) {
    const Scenario s = WithUnicycles(which);
    ExpectExactRoundTrip(s, WithUnicycleColumns(s, holonomic));
  }
}

TEST(TraceCsvWriter, HolonomicTraceIgnoresTheUnicycleFields) {
  // A holonomic team's file is the same whether or not a producer fills heading, v and ω.
  const Scenario s = testing::PaperScenario2();
  const std::vector<TraceRow> rows = RunRows(s, 1.0);
  std::vector<TraceRow> filled = rows;
  for (TraceRow& row : filled) {
    row.heading.assign(2, 1.5);
    row.forward_speed.assign(2, 2.5);
    row.turn_rate.assign(2, 3.5);
  }
  std::vector<TraceRow> empty = rows;
  for (TraceRow& row : empty) {
    row.heading.clear();
    row.forward_speed.clear();
    row.turn_rate.clear();
  }
  EXPECT_EQ(WriteToString(s, filled), WriteToString(s, empty));
  EXPECT_EQ(WriteToString(s, empty).find("heading"), std::string::npos);
}

TEST(TraceCsvWriter, RejectsAUnicycleRowWithoutHeading) {
  const Scenario s = WithUnicycles({false, true});
  std::vector<TraceRow> rows =
      WithUnicycleColumns(s, RunRows(testing::PaperScenario2(), 0.01, 0.01, 0.01));
  rows.front().turn_rate.clear();
  std::ostringstream out;
  TraceCsvWriter writer(out, s);
  EXPECT_THROW(writer.Append(rows.front()), std::invalid_argument);
}

TEST(TraceLdot, DifferenceQuotientMatchesLdotOnAFineStepRun) {
  // RK4 with h = 1e-3 s, every step recorded, over the first 5 s of paper scenario 1 (where L̇
  // changes fastest: from −125 to about −20). The backward quotient (L_n − L_{n−1}) / Δ is
  // L̇ at the mid-interval: it differs from L̇_n by Δ/2 |L̈| + O(Δ²), and from the trapezoid mean
  // ½(L̇_n + L̇_{n−1}) only by Δ²/12 |L⃛| plus the RK4 error, O(h⁴).
  const Scenario s = testing::PaperScenario1();
  const double dt = 1e-3;
  std::istringstream in(WriteToString(s, RunRows(s, 5.0, dt, dt)));
  const TraceTable table = ReadTraceCsv(in, "fine");
  const std::vector<double>& Ldot = table.Column("Ldot");
  const std::vector<double>& dq = table.Column("Ldot_dq");
  ASSERT_EQ(table.num_rows(), 5001u);
  double worst_point = 0.0;
  double worst_mid = 0.0;
  for (std::size_t n = 1; n < table.num_rows(); ++n) {
    ASSERT_TRUE(std::isfinite(dq[n])) << n;
    worst_point = std::max(worst_point, std::abs(dq[n] - Ldot[n]) / std::abs(Ldot[n]));
    worst_mid =
        std::max(worst_mid, std::abs(dq[n] - 0.5 * (Ldot[n] + Ldot[n - 1])) / std::abs(Ldot[n]));
  }
  std::printf(
      "Ldot_dq vs Ldot: max relative difference %.3g pointwise, %.3g to the trapezoid "
      "mean (dt = %g s)\n",
      worst_point, worst_mid, dt);
  EXPECT_LT(worst_point, 1e-3);
  EXPECT_LT(worst_mid, 1e-7);
}

TEST(TraceCsvWriter, EmptyDifferenceQuotientWhenTimeDoesNotAdvance) {
  const Scenario s = testing::PaperScenario1();
  const TraceRow row = RunRows(s, 0.01, 0.01, 0.01).front();
  std::istringstream in(WriteToString(s, {row, row}));
  const TraceTable table = ReadTraceCsv(in, "repeat");
  EXPECT_TRUE(std::isnan(table.Column("Ldot_dq")[0]));
  EXPECT_TRUE(std::isnan(table.Column("Ldot_dq")[1]));
}

TEST(TraceCsvWriter, RejectsARowOfAnotherScenario) {
  const std::vector<TraceRow> rows = RunRows(TwoPreyThreeHunters(), 0.01, 0.01, 0.01);
  std::ostringstream out;
  TraceCsvWriter writer(out, testing::PaperScenario1());
  EXPECT_THROW(writer.Append(rows.front()), std::invalid_argument);
}

TEST(TraceCsvWriter, CannotCreateTheFile) {
  EXPECT_THROW(TraceCsvWriter("/nonexistent-dir/trace.csv", testing::PaperScenario1()), IoError);
}

/// Reading `text` must throw IoError whose message contains `expected`.
void ExpectReadError(const std::string& text, const std::string& expected) {
  std::istringstream in(text);
  try {
    ReadTraceCsv(in, "bad.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(ReadTraceCsv, RejectsMalformedFiles) {
  ExpectReadError("", "bad.csv:1: empty file");
  ExpectReadError("t,L\n0,1\n1\n", "bad.csv:3: 1 cells, the header has 2");
  ExpectReadError("t,L\n0,1,2\n", "bad.csv:2: 3 cells");
  ExpectReadError("t,L\n0,abc\n", "bad.csv:2: column 'L': 'abc' is not a number");
  ExpectReadError("t,L\n0,1.5x\n", "'1.5x' is not a number");
  ExpectReadError("t,L\n0, 1\n", "' 1' is not a number");
  ExpectReadError("t,,L\n", "bad.csv:1: empty column name");
  ExpectReadError("t,L,L\n", "bad.csv:1: duplicate column 'L'");
  EXPECT_THROW(ReadTraceCsv("/nonexistent-dir/trace.csv"), IoError);
}

TEST(ReadTraceCsv, AcceptsCrLfAndEmptyCells) {
  std::istringstream in("t,L,Ldot_dq\r\n0,1,\r\n0.5,0.25,-1.5\r\n\r\n");
  const TraceTable table = ReadTraceCsv(in, "crlf.csv");
  ASSERT_EQ(table.num_rows(), 2u);
  EXPECT_EQ(table.Column("L")[1], 0.25);
  EXPECT_TRUE(std::isnan(table.Column("Ldot_dq")[0]));
  EXPECT_EQ(table.Column("Ldot_dq")[1], -1.5);
  EXPECT_FALSE(table.Has("x"));
  EXPECT_THROW(table.Column("x"), IoError);
}

}  // namespace
}  // namespace mocam::io
