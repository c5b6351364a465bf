// The gnuplot figures: the generated script (columns, geometry, equal scale, file names) and, when
// gnuplot is installed, the PNG files it draws; a missing gnuplot is reported, not thrown.

#include "common/io/figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/core/simulator.h"
#include "common/core/state.h"
#include "common/io/io_error.h"
#include "common/io/run_directory.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::io {
namespace {

namespace fs = std::filesystem;
using core::Scenario;

/// A fresh empty directory for one test, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("mocam-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

/// Runs `s` for `t_max_s`, writes its trace.csv into `dir` and returns the trace read back.
TraceTable WriteTrace(Scenario s, double t_max_s, const std::string& dir) {
  s.integration.t_max_s = t_max_s;
  const core::SimulationResult result = core::Simulate(s);
  {
    TraceCsvWriter writer(RunFile(dir, kTraceFileName), s);
    for (const core::TraceRow& row : result.rows) writer.Append(row);
  }
  return ReadTraceCsv(RunFile(dir, kTraceFileName));
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool IsPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, sizeof magic);
  return in && std::string(magic, sizeof magic) == "\x89PNG\r\n\x1a\n";
}

TEST(GnuplotScript, PaperScenario2) {
  const TempDir dir("figures-script");
  const Scenario s = testing::PaperScenario2();
  const std::string g = GnuplotScript(s, WriteTrace(s, 20.0, dir.str()));
  EXPECT_TRUE(Contains(g, "set output 'paths.png'"));
  EXPECT_TRUE(Contains(g, "set output 'lyapunov.png'"));
  EXPECT_TRUE(Contains(g, "set size ratio -1"));  // equal axis scale
  EXPECT_TRUE(Contains(g, "set datafile separator ','"));
  EXPECT_TRUE(Contains(g, "$obstacles << EOD\n10,17,2\nEOD"));
  EXPECT_TRUE(Contains(g, "$target_0 << EOD\n25,5,0.5\nEOD"));
  EXPECT_TRUE(Contains(g, "$focal_points << EOD\n0,0\nEOD"));
  // Paths from trace.csv columns: shadowee.x, .y are columns 2, 3; shadower.x, .y are 6, 7.
  EXPECT_TRUE(Contains(g, "'trace.csv' skip 1 using 2:3 with lines"));
  EXPECT_TRUE(Contains(g, "'trace.csv' skip 1 using 6:7 with lines"));
  EXPECT_TRUE(Contains(g, "title 'shadowee (shadowee)'"));
  EXPECT_TRUE(Contains(g, "title 'shadower (shadower)'"));
  // L (column 12) and Ldot (column 13) against t.
  EXPECT_TRUE(Contains(g, "using 1:12 with lines lw 2.5 lc rgb 'black' title 'L(t)'"));
  EXPECT_TRUE(Contains(g, "using 1:13 with lines"));
  // The shadowee in blue, the shadower in brown, as in the paper.
  EXPECT_TRUE(Contains(g, "lc rgb '#1f4fbf' title 'shadowee (shadowee)'"));
  EXPECT_TRUE(Contains(g, "lc rgb '#8b4513' title 'shadower (shadower)'"));
  // kCclSnapshots camouflage constraint lines, each from the focal point (0, 0). At t = 0 the
  // shadowee (0, 25) is farther from f than the shadower (0, 10): the segment ends on it.
  const std::size_t at = g.find("$ccl_0 << EOD\n");
  ASSERT_NE(at, std::string::npos);
  std::istringstream block(g.substr(at + 14));
  std::string line;
  int lines = 0;
  while (std::getline(block, line) && line != "EOD") {
    EXPECT_EQ(line.rfind("0,0,", 0), 0u) << line;
    if (lines == 0) {
      EXPECT_EQ(line, "0,0,0,25");
    }
    ++lines;
  }
  EXPECT_EQ(lines, kCclSnapshots);
}

/// Paper scenario 2 with the shadower a unicycle of look-ahead 0.5 m.
Scenario UnicycleHunter() {
  Scenario s = testing::PaperScenario2();
  s.shadowers[0].kinematics = core::Kinematics::kUnicycle;
  s.shadowers[0].unicycle.look_ahead = 0.5;
  s.shadowers[0].safety_radius = 0.5;
  return s;
}

/// trace.csv of `unicycle` in `dir` from the holonomic run of paper scenario 2 over `t_max_s`,
/// the shadower's heading taken as the direction of its velocity (the trace's geometry is all the
/// figure reads), read back.
TraceTable WriteUnicycleTrace(const Scenario& unicycle, double t_max_s, const std::string& dir) {
  Scenario holonomic = testing::PaperScenario2();
  holonomic.integration.t_max_s = t_max_s;
  const core::StateLayout layout(unicycle);
  {
    TraceCsvWriter writer(RunFile(dir, kTraceFileName), unicycle);
    for (core::TraceRow row : core::Simulate(holonomic).rows) {
      const core::Vec2 v = row.velocity[1];
      row.heading = {0.0, std::atan2(v.y(), v.x())};
      row.forward_speed = {0.0, v.norm()};
      row.turn_rate = {0.0, 0.0};
      row.x.push_back(row.heading[1]);
      EXPECT_EQ(row.x.size(), layout.size());
      writer.Append(row);
    }
  }
  return ReadTraceCsv(RunFile(dir, kTraceFileName));
}

TEST(GnuplotScript, DrawsAUnicyclesBodyAndHeadingAtTheSnapshots) {
  const TempDir dir("figures-unicycle");
  const Scenario s = UnicycleHunter();
  const TraceTable trace = WriteUnicycleTrace(s, 20.0, dir.str());
  const std::string g = GnuplotScript(s, trace);
  // Robot 1 (the shadower) has body, arm and heading blocks; the holonomic shadowee has none.
  EXPECT_FALSE(Contains(g, "$body_0"));
  const std::size_t at = g.find("$body_1 << EOD\n");
  ASSERT_NE(at, std::string::npos);
  EXPECT_TRUE(Contains(g, "$arm_1 << EOD\n"));
  EXPECT_TRUE(Contains(g, "$heading_1 << EOD\n"));
  EXPECT_TRUE(Contains(g, "$body_1 using 1:2:3 with circles lc rgb '#8b4513'"));
  EXPECT_TRUE(Contains(g, "title 'unicycle body and heading'"));
  EXPECT_TRUE(Contains(g, "$heading_1 using 1:2:3:4 with vectors head"));
  // One disk per snapshot, on the axle a = z − ℓ e(ψ) of that row.
  const std::vector<double>& x = trace.Column("shadower.x");
  const std::vector<double>& y = trace.Column("shadower.y");
  const std::vector<double>& psi = trace.Column("shadower.heading");
  std::istringstream block(g.substr(at + 15));
  std::string line;
  int lines = 0;
  while (std::getline(block, line) && line != "EOD") {
    double ax = 0, ay = 0, radius = 0;
    char comma = 0;
    std::istringstream cells(line);
    cells >> ax >> comma >> ay >> comma >> radius;
    if (lines == 0) {
      EXPECT_NEAR(ax, x[0] - 0.5 * std::cos(psi[0]), 1e-12) << line;
      EXPECT_NEAR(ay, y[0] - 0.5 * std::sin(psi[0]), 1e-12) << line;
    }
    EXPECT_GE(radius, 0.5);
    ++lines;
  }
  EXPECT_EQ(lines, kCclSnapshots);
}

// docs/MATH.md G: a shadower at infinity has its fixed-direction line through its shadowee drawn
// at the snapshots (from p back along −d), and no focal point; a team with none draws no focal
// point block at all.
TEST(GnuplotScript, DrawsTheFixedDirectionLineOfAShadowerAtInfinity) {
  const TempDir dir("figures-infinity");
  Scenario s = testing::PaperScenario1();
  s.shadowers[0].focal_direction = core::Vec2(0.0, 1.0);
  s.shadowers[0].initial_distance = 5.0;
  const TraceTable trace = WriteTrace(s, 20.0, dir.str());
  const std::string g = GnuplotScript(s, trace);
  // The first snapshot: p(0) = (25, 0), the line back along −d = (0, −1), at least 5 m long.
  const std::size_t block = g.find("$ccl_0 << EOD\n");
  ASSERT_NE(block, std::string::npos);
  EXPECT_EQ(g.compare(block + 14, 8, "25,0,0,-"), 0) << g.substr(block, 60);
  EXPECT_FALSE(Contains(g, "$focal_points"));
  EXPECT_FALSE(Contains(g, "focal point'"));
}

TEST(GnuplotScript, NoBodyForAHolonomicTeam) {
  const TempDir dir("figures-holonomic");
  const Scenario s = testing::PaperScenario2();
  const std::string g = GnuplotScript(s, WriteTrace(s, 5.0, dir.str()));
  EXPECT_FALSE(Contains(g, "$body_"));
  EXPECT_FALSE(Contains(g, "$heading_"));
  EXPECT_FALSE(Contains(g, "unicycle body"));
}

TEST(GnuplotScript, AUnicycleTraceNeedsItsHeadingColumn) {
  const TempDir dir("figures-no-heading");
  const TraceTable holonomic = WriteTrace(testing::PaperScenario2(), 1.0, dir.str());
  EXPECT_THROW(GnuplotScript(UnicycleHunter(), holonomic), IoError);
}

TEST(GnuplotScript, RejectsATraceOfAnotherScenario) {
  const TempDir dir("figures-mismatch");
  const TraceTable trace = WriteTrace(testing::PaperScenario1(), 1.0, dir.str());
  Scenario other = testing::PaperScenario1();
  other.shadowers[0].id = "hawk";
  EXPECT_THROW(GnuplotScript(other, trace), IoError);
  EXPECT_THROW(GnuplotScript(testing::PaperScenario1(), TraceTable{}), IoError);
}

TEST(DrawFigures, DrawsBothPngs) {
  if (!FindGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir("figures-draw");
  const Scenario s = testing::PaperScenario2();
  const FigureResult r = DrawFigures(dir.str(), s, WriteTrace(s, 200.0, dir.str()));
  ASSERT_TRUE(r.drawn) << r.message;
  EXPECT_EQ(r.files.size(), 3u);
  EXPECT_TRUE(fs::exists(RunFile(dir.str(), kFiguresScriptName)));
  EXPECT_TRUE(IsPng(RunFile(dir.str(), kPathsFigureName)));
  EXPECT_TRUE(IsPng(RunFile(dir.str(), kLyapunovFigureName)));
}

TEST(DrawFigures, DrawsAUnicycleTeam) {
  if (!FindGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir("figures-draw-unicycle");
  const Scenario s = UnicycleHunter();
  const FigureResult r = DrawFigures(dir.str(), s, WriteUnicycleTrace(s, 30.0, dir.str()));
  ASSERT_TRUE(r.drawn) << r.message;
  EXPECT_TRUE(IsPng(RunFile(dir.str(), kPathsFigureName)));
}

TEST(DrawFigures, MissingGnuplotIsReported) {
  const TempDir dir("figures-nognuplot");
  const Scenario s = testing::PaperScenario1();
  const TraceTable trace = WriteTrace(s, 1.0, dir.str());
  const char* saved = std::getenv("PATH");
  const std::string old_path = saved != nullptr ? saved : "";
  ::setenv("PATH", dir.str().c_str(), 1);  // a PATH without gnuplot
  const FigureResult r = DrawFigures(dir.str(), s, trace);
  ::setenv("PATH", old_path.c_str(), 1);
  EXPECT_FALSE(r.drawn);
  EXPECT_TRUE(Contains(r.message, "gnuplot not found")) << r.message;
  EXPECT_TRUE(fs::exists(RunFile(dir.str(), kFiguresScriptName)));  // the script is still there
  EXPECT_FALSE(fs::exists(RunFile(dir.str(), kPathsFigureName)));
}

}  // namespace
}  // namespace mocam::io
