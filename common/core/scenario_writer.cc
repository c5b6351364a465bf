#include "common/core/scenario_writer.h"

#include <sstream>

#include "common/core/scenario_validation.h"

namespace mocam::core {
namespace {

std::string Num(double v) { return FormatNumber(v); }
std::string Pair(const Vec2& z) { return "[" + Num(z.x()) + ", " + Num(z.y()) + "]"; }
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void WriteGains(std::ostringstream& out, const Gains& g, bool with_gamma) {
  out << "    gains: {alpha: " << Num(g.alpha) << ", beta: " << Num(g.beta);
  if (with_gamma) out << ", gamma: " << Num(g.gamma);
  out << ", delta: " << Pair(g.delta) << "}\n";
}

/// kinematics and the unicycle body; nothing for a holonomic robot, whose file stays as before.
void WriteBody(std::ostringstream& out, Kinematics kinematics, const UnicycleBody& body) {
  if (kinematics != Kinematics::kUnicycle) return;
  out << "    kinematics: unicycle\n"
      << "    look_ahead: " << Num(body.look_ahead) << "\n";
  if (body.max_turn_rate) out << "    max_turn_rate: " << Num(*body.max_turn_rate) << "\n";
  if (body.heading) out << "    heading: " << Num(*body.heading) << "\n";
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s) {
  std::ostringstream out;
  out << "version: " << s.version << "\n";
  out << "name: " << s.name << "\n";
  if (!s.description.empty()) out << "description: " << Quoted(s.description) << "\n";
  out << "eta: " << Num(s.eta) << "\n";
  out << "capture_radius: " << Num(s.capture_radius) << "\n";
  const IntegrationOptions& i = s.integration;
  out << "integration:\n"
      << "  method: " << (i.method == IntegratorKind::kRk4 ? "rk4" : "dopri5") << "\n"
      << "  step: " << Num(i.step_s) << "\n"
      << "  t_max: " << Num(i.t_max_s) << "\n"
      << "  record_interval: " << Num(i.record_interval_s) << "\n"
      << "  abs_tol: " << Num(i.abs_tol) << "\n"
      << "  rel_tol: " << Num(i.rel_tol) << "\n"
      << "  stop_when_converged: " << (i.stop_when_converged ? "true" : "false") << "\n"
      << "  stall_time: " << Num(i.stall_time_s) << "\n"
      << "  stall_speed: " << Num(i.stall_speed) << "\n"
      << "  stall_L_rate: " << Num(i.stall_L_rate) << "\n"
      << "  stop_when_stalled: " << (i.stop_when_stalled ? "true" : "false") << "\n";
  out << "run:\n"
      << "  mode: " << (s.run.mode == RunMode::kLockstep ? "lockstep" : "realtime") << "\n"
      << "  control_rate_hz: " << Num(s.run.control_rate_hz) << "\n"
      << "  time_scale: " << Num(s.run.time_scale) << "\n"
      << "  stale_timeout_ms: " << s.run.stale_timeout_ms << "\n";
  out << "shadowees:\n";
  for (const Shadowee& e : s.shadowees) {
    out << "  - id: " << e.id << "\n"
        << "    position: " << Pair(e.initial_position) << "\n"
        << "    target: " << Pair(e.target) << "\n"
        << "    target_radius: " << Num(e.target_radius) << "\n";
    WriteGains(out, e.gains, false);
    out << "    safety_radius: " << Num(e.safety_radius) << "\n";
    if (e.max_speed) out << "    max_speed: " << Num(*e.max_speed) << "\n";
    WriteBody(out, e.kinematics, e.unicycle);
  }
  if (!s.shadowers.empty()) out << "shadowers:\n";
  for (const Shadower& h : s.shadowers) {
    out << "  - id: " << h.id << "\n";
    if (h.at_infinity()) {
      // docs/MATH.md G: the direction and the distance replace the focal point, r and θ.
      out << "    focal_direction: " << Pair(*h.focal_direction) << "\n"
          << "    chases: " << s.shadowees[static_cast<std::size_t>(h.chases)].id << "\n"
          << "    distance: " << Num(h.initial_distance) << "\n";
    } else {
      out << "    focal_point: " << Pair(h.focal_point) << "\n"
          << "    chases: " << s.shadowees[static_cast<std::size_t>(h.chases)].id << "\n"
          << "    r: " << Num(h.initial_r) << "\n"
          << "    theta: " << Num(h.initial_theta) << "\n";
    }
    WriteGains(out, h.gains, !h.at_infinity());
    out << "    safety_radius: " << Num(h.safety_radius) << "\n";
    if (h.max_speed) out << "    max_speed: " << Num(*h.max_speed) << "\n";
    WriteBody(out, h.kinematics, h.unicycle);
  }
  if (!s.obstacles.empty()) out << "obstacles:\n";
  for (const Obstacle& o : s.obstacles) {
    out << "  - id: " << o.id << "\n"
        << "    center: " << Pair(o.center) << "\n"
        << "    radius: " << Num(o.radius) << "\n";
  }
  return out.str();
}

}  // namespace mocam::core
