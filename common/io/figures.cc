#include "common/io/figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "common/core/index.h"
#include "common/io/io_error.h"
#include "common/io/number_text.h"
#include "common/io/run_directory.h"

namespace mocam::io {
namespace {

// The paper draws the shadowee in blue and the shadower in brown; with several robots of a role
// each gets the next shade (and, past the palette, a dash pattern) so the legend tells them apart.
constexpr const char* kShadoweeColors[] = {"#1f4fbf", "#0096c7", "#5a3fbf", "#3a86ff", "#023e8a"};
constexpr const char* kShadowerColors[] = {"#8b4513", "#d2691e", "#5c3317", "#b8860b", "#a0522d"};
constexpr std::size_t kPaletteSize = 5;
constexpr const char* kObstacleColor = "#9e9e9e";

/// A gnuplot single-quoted string literal ('' stands for one quote inside).
std::string Quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string N(double value) { return FormatNumber(value); }

struct RobotStyle {
  std::string id;
  bool shadower = false;
  std::string color;
  int dash = 1;           ///< gnuplot dashtype
  std::size_t col_x = 0;  ///< 1-based gnuplot column of <id>.x
  std::size_t col_y = 0;
  const std::vector<double>* x = nullptr;
  const std::vector<double>* y = nullptr;
  /// Unicycle only (docs/MATH.md F): ψ per row and the look-ahead ℓ, m.
  const std::vector<double>* heading = nullptr;
  double look_ahead = 0.0;
};

std::size_t RequireColumn(const TraceTable& trace, const std::string& name) {
  const std::optional<std::size_t> c = trace.Find(name);
  if (!c) {
    throw IoError("the trace has no column '" + name + "'; is it a trace of this scenario?");
  }
  return *c;
}

std::vector<RobotStyle> Styles(const core::Scenario& s, const TraceTable& trace) {
  std::vector<RobotStyle> styles;
  for (int i = 0; i < s.num_robots(); ++i) {
    const bool shadower = i >= s.num_shadowees();
    const std::size_t n = core::Idx(shadower ? i - s.num_shadowees() : i);
    RobotStyle r;
    r.id = shadower ? s.shadowers[n].id : s.shadowees[n].id;
    r.shadower = shadower;
    r.color = (shadower ? kShadowerColors : kShadoweeColors)[n % kPaletteSize];
    r.dash = 1 + static_cast<int>(n / kPaletteSize) * 2;
    const std::size_t cx = RequireColumn(trace, r.id + ".x");
    const std::size_t cy = RequireColumn(trace, r.id + ".y");
    r.col_x = cx + 1;
    r.col_y = cy + 1;
    r.x = &trace.Column(cx);
    r.y = &trace.Column(cy);
    const core::Kinematics kinematics =
        shadower ? s.shadowers[n].kinematics : s.shadowees[n].kinematics;
    if (kinematics == core::Kinematics::kUnicycle) {
      r.heading = &trace.Column(RequireColumn(trace, r.id + ".heading"));
      r.look_ahead =
          shadower ? s.shadowers[n].unicycle.look_ahead : s.shadowees[n].unicycle.look_ahead;
    }
    styles.push_back(std::move(r));
  }
  return styles;
}

/// Axis-aligned box that grows to hold points and disks.
struct Box {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = x0;
  double x1 = -x0;
  double y1 = -x0;
  void Add(double x, double y, double radius = 0.0) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x - radius);
    x1 = std::max(x1, x + radius);
    y0 = std::min(y0, y - radius);
    y1 = std::max(y1, y + radius);
  }
};

/// Rows at kCclSnapshots evenly spaced times from the first to the last row (nearest row each).
std::vector<std::size_t> SnapshotRows(const std::vector<double>& t) {
  std::vector<std::size_t> rows;
  const double t0 = t.front();
  const double t1 = t.back();
  std::size_t r = 0;
  for (int k = 0; k < kCclSnapshots; ++k) {
    const double target = t0 + (t1 - t0) * k / (kCclSnapshots - 1);
    while (r + 1 < t.size() && std::abs(t[r + 1] - target) <= std::abs(t[r] - target)) ++r;
    if (rows.empty() || rows.back() != r) rows.push_back(r);
  }
  return rows;
}

void PathsFigure(const core::Scenario& s, const TraceTable& trace,
                 const std::vector<RobotStyle>& robots, std::string* g) {
  const std::vector<double>& t = trace.Column("t");
  const std::vector<std::size_t> snapshots = SnapshotRows(t);
  const std::size_t last = trace.num_rows() - 1;

  Box box;
  for (const RobotStyle& r : robots) {
    for (std::size_t i = 0; i < trace.num_rows(); ++i) box.Add((*r.x)[i], (*r.y)[i]);
  }
  for (const core::Shadowee& se : s.shadowees)
    box.Add(se.target.x(), se.target.y(), se.target_radius);
  bool any_focal_point = false;
  for (const core::Shadower& sh : s.shadowers) {
    if (sh.at_infinity()) continue;
    box.Add(sh.focal_point.x(), sh.focal_point.y());
    any_focal_point = true;
  }
  for (const core::Obstacle& o : s.obstacles) box.Add(o.center.x(), o.center.y(), o.radius);
  const double margin = std::max(1.0, 0.06 * std::max(box.x1 - box.x0, box.y1 - box.y0));

  *g += "# ---- paths.png: the paper's Figs. 3/5 ----\n";
  *g += "set output " + Quote(kPathsFigureName) + "\n";
  *g += "set title " + Quote(s.name + ": paths (shadowees blue, shadowers brown)") + "\n";
  *g += "set xlabel 'x (m)'\nset ylabel 'y (m)'\n";
  *g += "set size ratio -1\n";  // equal scale on both axes
  *g += "set xrange [" + N(box.x0 - margin) + ":" + N(box.x1 + margin) + "]\n";
  *g += "set yrange [" + N(box.y0 - margin) + ":" + N(box.y1 + margin) + "]\n";
  *g += "set grid lc rgb '#e0e0e0'\n";
  // The legend goes beside a tall or square workspace and below a wide one.
  const bool wide = (box.x1 - box.x0) > 1.3 * (box.y1 - box.y0);
  *g += wide ? "set key outside center bottom horizontal maxrows 4 spacing 1.2 font ',18'\n\n"
             : "set key outside right top spacing 1.2 font ',18'\n\n";

  // Static geometry of the scenario as inline data blocks (comma-separated like trace.csv, since
  // the separator applies to data blocks too): x,y,radius.
  if (!s.obstacles.empty()) {
    *g += "$obstacles << EOD\n";
    for (const core::Obstacle& o : s.obstacles) {
      *g += N(o.center.x()) + "," + N(o.center.y()) + "," + N(o.radius) + "\n";
    }
    *g += "EOD\n";
  }
  if (any_focal_point) {
    *g += "$focal_points << EOD\n";
    for (const core::Shadower& sh : s.shadowers) {
      if (!sh.at_infinity()) *g += N(sh.focal_point.x()) + "," + N(sh.focal_point.y()) + "\n";
    }
    *g += "EOD\n";
  }
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    const core::Shadowee& se = s.shadowees[k];
    *g += "$target_" + std::to_string(k) + " << EOD\n" + N(se.target.x()) + "," + N(se.target.y()) +
          "," + N(se.target_radius) + "\nEOD\n";
  }
  // Camouflage constraint line of shadower j at each snapshot: the segment from f_j through q_j
  // to p_σ(j) (to whichever of the two is farther from f_j), as x,y,dx,dy. At infinity
  // (docs/MATH.md G) the fixed-direction line through p_σ(j): from p_σ(j) back along −d_j through
  // q_j, at least kInfinityLineShare of the span long so that it shows after capture too.
  constexpr double kInfinityLineShare = 0.15;
  const double line_span = std::max(box.x1 - box.x0, box.y1 - box.y0);
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    const core::Shadower& sh = s.shadowers[j];
    const RobotStyle& q = robots[s.shadowees.size() + j];
    const RobotStyle& p = robots[core::Idx(sh.chases)];
    *g += "$ccl_" + std::to_string(j) + " << EOD\n";
    for (std::size_t row : snapshots) {
      if (sh.at_infinity()) {
        const core::Vec2 zq{(*q.x)[row], (*q.y)[row]};
        const core::Vec2 zp{(*p.x)[row], (*p.y)[row]};
        const double length = std::max((zq - zp).norm(), kInfinityLineShare * line_span);
        // As a difference of points, so that a zero component prints as 0, not −0.
        const core::Vec2 end = zp - length * *sh.focal_direction;
        *g += N(zp.x()) + "," + N(zp.y()) + "," + N(end.x() - zp.x()) + "," + N(end.y() - zp.y()) +
              "\n";
        continue;
      }
      const core::Vec2 f = sh.focal_point;
      const core::Vec2 zq{(*q.x)[row], (*q.y)[row]};
      const core::Vec2 zp{(*p.x)[row], (*p.y)[row]};
      const core::Vec2 end = (zq - f).norm() > (zp - f).norm() ? zq : zp;
      *g += N(f.x()) + "," + N(f.y()) + "," + N(end.x() - f.x()) + "," + N(end.y() - f.y()) + "\n";
    }
    *g += "EOD\n";
  }
  // Robot positions at the snapshots, marked on the paths.
  for (std::size_t i = 0; i < robots.size(); ++i) {
    *g += "$snap_" + std::to_string(i) + " << EOD\n";
    for (std::size_t row : snapshots)
      *g += N((*robots[i].x)[row]) + "," + N((*robots[i].y)[row]) + "\n";
    *g += "EOD\n";
  }
  // A unicycle's body at the snapshots (docs/MATH.md F): a disk on its wheel axle
  // a = z − ℓ e(ψ), the arm from the axle to the control point z, and a heading arrow from the
  // axle. A real body (ℓ ~ 0.1 m) vanishes in a workspace of tens of metres, so disk and arrow
  // are drawn at least kBodyShare and 2 kBodyShare of the span.
  constexpr double kBodyShare = 0.012;
  const double body_size = kBodyShare * std::max(box.x1 - box.x0, box.y1 - box.y0);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotStyle& r = robots[i];
    if (r.heading == nullptr) continue;
    std::string body = "$body_" + std::to_string(i) + " << EOD\n";
    std::string arm = "$arm_" + std::to_string(i) + " << EOD\n";
    std::string arrow = "$heading_" + std::to_string(i) + " << EOD\n";
    for (std::size_t row : snapshots) {
      const core::Vec2 z{(*r.x)[row], (*r.y)[row]};
      const core::Vec2 e = core::UnitVector((*r.heading)[row]);
      const core::Vec2 a = z - r.look_ahead * e;
      const double radius = std::max(r.look_ahead, body_size);
      const core::Vec2 tip = std::max(2.0 * r.look_ahead, 2.0 * body_size) * e;
      body += N(a.x()) + "," + N(a.y()) + "," + N(radius) + "\n";
      arm += N(a.x()) + "," + N(a.y()) + "," + N(z.x() - a.x()) + "," + N(z.y() - a.y()) + "\n";
      arrow += N(a.x()) + "," + N(a.y()) + "," + N(tip.x()) + "," + N(tip.y()) + "\n";
    }
    *g += body + "EOD\n" + arm + "EOD\n" + arrow + "EOD\n";
  }
  // The snapshot times, written next to the shadowees; a label that would sit on top of one
  // already placed is left out (the robots barely move near the end of a run).
  // A label is about 12 % of the span wide and 4 % high (left-aligned, right of its point).
  const double span = std::max(box.x1 - box.x0, box.y1 - box.y0);
  std::vector<core::Vec2> placed;
  *g += "$time_labels << EOD\n";
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    for (std::size_t row : snapshots) {
      const core::Vec2 at{(*robots[k].x)[row], (*robots[k].y)[row]};
      bool crowded = false;
      for (const core::Vec2& other : placed) {
        crowded = crowded || (std::abs(at.x() - other.x()) < 0.12 * span &&
                              std::abs(at.y() - other.y()) < 0.04 * span);
      }
      if (crowded) continue;
      placed.push_back(at);
      *g += N(at.x()) + "," + N(at.y()) + ",\"t=" + N(std::round(t[row] * 10.0) / 10.0) + " s\"\n";
    }
  }
  *g += "EOD\n";
  *g += "\n";

  std::vector<std::string> plots;
  if (!s.obstacles.empty()) {
    plots.push_back("$obstacles using 1:2:3 with circles fc rgb '" + std::string(kObstacleColor) +
                    "' fs solid 0.8 noborder title 'obstacle'");
  }
  for (std::size_t k = 0; k < s.shadowees.size(); ++k) {
    plots.push_back("$target_" + std::to_string(k) + " using 1:2:3 with circles lc rgb '" +
                    robots[k].color + "' lw 1.5 fs empty " +
                    (k == 0 ? "title 'target disk'" : "notitle"));
  }
  for (std::size_t j = 0; j < s.shadowers.size(); ++j) {
    const RobotStyle& q = robots[s.shadowees.size() + j];
    plots.push_back("$ccl_" + std::to_string(j) +
                    " using 1:2:3:4 with vectors nohead dt 2 lw 1 lc rgb '" + q.color + "' " +
                    (j == 0 ? "title " + Quote("camouflage constraint line at " +
                                               std::to_string(snapshots.size()) + " times")
                            : std::string("notitle")));
  }
  for (const RobotStyle& r : robots) {
    plots.push_back("'" + std::string(kTraceFileName) + "' skip 1 using " +
                    std::to_string(r.col_x) + ":" + std::to_string(r.col_y) +
                    " with lines lw 2.5 dt " + std::to_string(r.dash) + " lc rgb '" + r.color +
                    "' title " + Quote(r.id + (r.shadower ? " (shadower)" : " (shadowee)")));
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    plots.push_back("$snap_" + std::to_string(i) + " using 1:2 with points pt 7 ps 0.7 lc rgb '" +
                    robots[i].color + "' notitle");
  }
  bool first_body = true;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].heading == nullptr) continue;
    const std::string n = std::to_string(i);
    plots.push_back("$body_" + n + " using 1:2:3 with circles lc rgb '" + robots[i].color +
                    "' lw 1.5 fs empty " +
                    (first_body ? "title 'unicycle body and heading'" : "notitle"));
    plots.push_back("$arm_" + n + " using 1:2:3:4 with vectors nohead lw 1.5 lc rgb '" +
                    robots[i].color + "' notitle");
    plots.push_back("$heading_" + n +
                    " using 1:2:3:4 with vectors head filled size screen 0.008,20 lw 2 lc rgb '" +
                    robots[i].color + "' notitle");
    first_body = false;
  }
  plots.push_back(
      "$time_labels using 1:2:3 with labels left offset 1.2,-1 font ',16' "
      "tc rgb '#505050' notitle");
  // Start (open circle) and end (filled circle) of every path.
  std::string starts = "$starts << EOD\n";
  std::string ends = "$ends << EOD\n";
  for (const RobotStyle& r : robots) {
    starts += N(r.x->front()) + "," + N(r.y->front()) + "\n";
    ends += N((*r.x)[last]) + "," + N((*r.y)[last]) + "\n";
  }
  *g += starts + "EOD\n" + ends + "EOD\n\n";
  plots.push_back("$starts using 1:2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'start'");
  plots.push_back("$ends using 1:2 with points pt 7 ps 1.2 lc rgb 'black' title 'end'");
  if (any_focal_point) {
    plots.push_back(
        "$focal_points using 1:2 with points pt 2 ps 2.5 lw 2.5 lc rgb '#c00000' "
        "title 'focal point'");
  }

  *g += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) {
    *g += plots[i] + (i + 1 < plots.size() ? ", \\\n     " : "\n");
  }
  *g += "unset output\n\n";
}

void LyapunovFigure(const core::Scenario& s, const TraceTable& trace, std::string* g) {
  const std::string col_t = std::to_string(RequireColumn(trace, "t") + 1);
  const std::string col_L = std::to_string(RequireColumn(trace, "L") + 1);
  const std::string col_Ldot = std::to_string(RequireColumn(trace, "Ldot") + 1);
  const std::string data = "'" + std::string(kTraceFileName) + "' skip 1 using " + col_t + ":";

  *g += "# ---- lyapunov.png: the paper's Figs. 4/6 ----\n";
  *g += "reset\n";
  *g += "set datafile separator ','\n";
  *g += "set output " + Quote(kLyapunovFigureName) + "\n";
  *g += "set multiplot layout 2,1 title " +
        Quote(s.name + ": Lyapunov function L and its time derivative") + "\n";
  // Exact time range; a little head room so that a curve along 0 does not hide in the border.
  *g += "set grid lc rgb '#e0e0e0'\nset autoscale xfix\nset offsets 0, 0, graph 0.05, graph 0.05\n";
  *g += "set xlabel 't (s)'\nset key top right\n";
  *g += "set ylabel 'L'\n";
  *g += "plot " + data + col_L + " with lines lw 2.5 lc rgb 'black' title 'L(t)'\n";
  *g += "set ylabel 'dL/dt (1/s)'\nset key bottom right\n";
  *g +=
      "plot " + data + col_Ldot + " with lines lw 2.5 lc rgb '#1f4fbf' title 'dL/dt = −Σ δ|u|²'\n";
  *g += "unset multiplot\nunset output\n";
}

}  // namespace

std::string GnuplotScript(const core::Scenario& scenario, const TraceTable& trace) {
  if (trace.num_rows() == 0) throw IoError("the trace has no rows; nothing to draw");
  const std::vector<RobotStyle> robots = Styles(scenario, trace);
  RequireColumn(trace, "t");

  std::string g;
  g += "# Figures of run '" + scenario.name + "', generated by mocam from " + kTraceFileName +
       ".\n# Redraw in this directory with: gnuplot " + kFiguresScriptName + "\n";
  // noenhanced: ids such as prey_1 are text, not subscripts. Twice the usual pixel size, because
  // pngcairo snaps line vertices to whole pixels and a nearly flat curve (L near the end of a run)
  // then shows visible beads at 1x.
  g += "set encoding utf8\n";
  g += "set terminal pngcairo size 2200,1700 noenhanced font 'sans,22' linewidth 2 pointscale 2\n";
  g += "set datafile separator ','\n\n";
  PathsFigure(scenario, trace, robots, &g);
  LyapunovFigure(scenario, trace, &g);
  return g;
}

std::optional<std::string> FindGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    std::string dir(rest.substr(0, colon));
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

FigureResult DrawFigures(const std::string& run_dir, const core::Scenario& scenario,
                         const TraceTable& trace) {
  FigureResult result;
  const std::string script = GnuplotScript(scenario, trace);
  const std::string script_path = RunFile(run_dir, kFiguresScriptName);
  {
    std::ofstream out(script_path, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out.is_open()) throw IoError(script_path + ": cannot create the gnuplot script");
    out << script;
    out.flush();
    if (!out) throw IoError(script_path + ": cannot write the gnuplot script");
  }
  result.files.push_back(script_path);

  const std::optional<std::string> gnuplot = FindGnuplot();
  if (!gnuplot) {
    result.message =
        "gnuplot not found on PATH (install gnuplot-nox); figures not drawn, run "
        "'gnuplot " +
        std::string(kFiguresScriptName) + "' in " + run_dir + " later";
    return result;
  }
  // Everything the child needs is prepared before fork(): after it only chdir, execv and _exit.
  const std::string dir = run_dir.empty() ? "." : run_dir;
  std::string arg0 = "gnuplot";
  std::string arg1 = kFiguresScriptName;
  char* const argv[] = {arg0.data(), arg1.data(), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.message = std::string("cannot start gnuplot: ") + std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execv(gnuplot->c_str(), argv);
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.message = std::string("cannot wait for gnuplot: ") + std::strerror(errno);
      return result;
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.message = WIFEXITED(status)
                         ? "gnuplot failed with exit status " +
                               std::to_string(WEXITSTATUS(status)) + " on " + script_path
                         : "gnuplot was killed by signal " + std::to_string(WTERMSIG(status));
    return result;
  }
  result.drawn = true;
  result.files.push_back(RunFile(run_dir, kPathsFigureName));
  result.files.push_back(RunFile(run_dir, kLyapunovFigureName));
  return result;
}

}  // namespace mocam::io
