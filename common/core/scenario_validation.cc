#include "common/core/scenario_validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace mocam::core {
namespace {

constexpr double kTwoPi = 6.283185307179586;

const char* const kIdRule = "must match [A-Za-z][A-Za-z0-9_]* and be at most 63 characters";
const char* const kNameRule = "must match [A-Za-z0-9_.-]+";

bool IsValidId(const std::string& id) {
  static const std::regex kPattern("[A-Za-z][A-Za-z0-9_]*");
  return id.size() <= kMaxIdLength && std::regex_match(id, kPattern);
}

bool IsValidName(const std::string& name) {
  static const std::regex kPattern("[A-Za-z0-9_.-]+");
  return std::regex_match(name, kPattern);
}

std::string Indexed(const std::string& list, std::size_t i) {
  return list + "[" + std::to_string(i) + "]";
}

/// "[x, y]": the form a point has in the file.
std::string FormatList(const Vec2& z) {
  return "[" + FormatNumber(z.x()) + ", " + FormatNumber(z.y()) + "]";
}

/// One robot as the pair and obstacle rules see it.
struct RobotRef {
  std::string path;  ///< "shadowees[0]" or "shadowers[1]"
  std::string id;
  std::string position_key;   ///< key whose value places the robot at the start
  std::string position_text;  ///< that key's value
  Vec2 z0;                    ///< initial position z(0), m
  std::size_t group;          ///< k for shadowee k, σ(j) for shadower j
  double d;                   ///< safety radius, m
  bool is_shadower;
  std::string start_rule;  ///< a shadower's q(0) in the file's terms, "f + r e(theta)"

  std::string Label() const { return path + " '" + id + "'"; }
};

class Validator {
 public:
  Validator(const Scenario& s, const SourceMap& where) : s_(s), where_(where) {}

  void Run() {
    CheckTopLevel();
    CheckIntegration();
    CheckShadowees();
    CheckShadowers();
    CheckObstacles();
    CheckUniqueIds();
    CheckBodies();
    BuildRobots();
    CheckFocalPointsAndCcl();
    CheckInitialObstacles();
    CheckInitialPairs();
    CheckEquilibrium();
  }

 private:
  [[noreturn]] void Fail(const std::string& path, const std::string& value,
                         const std::string& rule) const {
    throw ScenarioError(where_.Find(path), path, value, rule);
  }

  void Check(double value, Bound bound, const std::string& path) const {
    if (!SatisfiesBound(value, bound)) Fail(path, FormatNumber(value), BoundRule(value, bound));
  }

  void CheckPoint(const Vec2& z, const std::string& path) const {
    Check(z.x(), Bound::kAny, path + "[0]");
    Check(z.y(), Bound::kAny, path + "[1]");
  }

  void CheckId(const std::string& id, const std::string& path) const {
    if (!IsValidId(id)) Fail(path, id.empty() ? "\"\"" : id, kIdRule);
  }

  void CheckGains(const Gains& g, const std::string& path, bool is_shadower) const {
    Check(g.alpha, Bound::kPositive, path + ".alpha");
    Check(g.beta, Bound::kNonNegative, path + ".beta");
    // γ weighs the singularity term γ V_σ(j) / S_j of (5); only shadowers have it.
    if (is_shadower) Check(g.gamma, Bound::kPositive, path + ".gamma");
    Check(g.delta.x(), Bound::kPositive, path + ".delta[0]");
    Check(g.delta.y(), Bound::kPositive, path + ".delta[1]");
  }

  void CheckTopLevel() const {
    if (s_.version != kScenarioFormatVersion) {
      Fail("version", std::to_string(s_.version), "unsupported format version; must be 1");
    }
    if (!IsValidName(s_.name)) Fail("name", s_.name.empty() ? "\"\"" : s_.name, kNameRule);
    Check(s_.eta, Bound::kNonNegative, "eta");
    Check(s_.capture_radius, Bound::kPositive, "capture_radius");
  }

  void CheckIntegration() const {
    const IntegrationOptions& o = s_.integration;
    if (o.method != IntegratorKind::kRk4 && o.method != IntegratorKind::kDopri5) {
      Fail("integration.method", std::to_string(static_cast<int>(o.method)),
           "must be one of: rk4, dopri5");
    }
    Check(o.step_s, Bound::kPositive, "integration.step");
    Check(o.t_max_s, Bound::kPositive, "integration.t_max");
    Check(o.record_interval_s, Bound::kPositive, "integration.record_interval");
    Check(o.abs_tol, Bound::kPositive, "integration.abs_tol");
    Check(o.rel_tol, Bound::kPositive, "integration.rel_tol");
    Check(o.stall_time_s, Bound::kPositive, "integration.stall_time");
    Check(o.stall_speed, Bound::kPositive, "integration.stall_speed");
    Check(o.stall_L_rate, Bound::kPositive, "integration.stall_L_rate");
    if (o.t_max_s < o.step_s) {
      Fail("integration.t_max", FormatNumber(o.t_max_s),
           "must be >= integration.step = " + FormatNumber(o.step_s));
    }
  }

  void CheckShadowees() const {
    if (s_.shadowees.empty()) Fail("shadowees", "[]", "must list at least one shadowee");
    for (std::size_t k = 0; k < s_.shadowees.size(); ++k) {
      const Shadowee& e = s_.shadowees[k];
      const std::string path = Indexed("shadowees", k);
      CheckId(e.id, path + ".id");
      CheckPoint(e.initial_position, path + ".position");
      CheckPoint(e.target, path + ".target");
      Check(e.target_radius, Bound::kNonNegative, path + ".target_radius");
      CheckGains(e.gains, path + ".gains", /*is_shadower=*/false);
      Check(e.safety_radius, Bound::kNonNegative, path + ".safety_radius");
      if (e.max_speed) Check(*e.max_speed, Bound::kPositive, path + ".max_speed");
    }
  }

  // docs/MATH.md G: d_j a unit vector (the loader normalises it), s_j(0) > 0, a holonomic robot.
  void CheckFocalDirection(const Shadower& h, const std::string& path) const {
    const Vec2& d = *h.focal_direction;
    CheckPoint(d, path + ".focal_direction");
    if (!(std::abs(d.norm() - 1.0) <= 1e-12)) {
      Fail(path + ".focal_direction", FormatList(d),
           "must be a unit vector (|d| = " + FormatNumber(d.norm()) +
               "): the direction from the shadower towards its shadowee (docs/MATH.md G)");
    }
    Check(h.initial_distance, Bound::kPositive, path + ".distance");
    if (h.kinematics == Kinematics::kUnicycle) {
      Fail(path + ".kinematics", "unicycle",
           "not supported for a shadower at infinity (focal_direction): such a shadower must be "
           "holonomic (docs/MATH.md G)");
    }
  }

  void CheckShadowers() const {
    const int num_shadowees = s_.num_shadowees();
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      const Shadower& h = s_.shadowers[j];
      const std::string path = Indexed("shadowers", j);
      CheckId(h.id, path + ".id");
      if (h.chases < 0 || h.chases >= num_shadowees) {
        Fail(path + ".chases", std::to_string(h.chases),
             "must be the index of a shadowee, 0 .. " + std::to_string(num_shadowees - 1));
      }
      if (h.at_infinity()) {
        CheckFocalDirection(h, path);
      } else {
        CheckPoint(h.focal_point, path + ".focal_point");
        Check(h.initial_r, Bound::kPositive, path + ".r");
        Check(h.initial_theta, Bound::kAny, path + ".theta");
      }
      // γ weighs the singularity term, which a shadower at infinity does not have (G).
      CheckGains(h.gains, path + ".gains", /*is_shadower=*/!h.at_infinity());
      Check(h.safety_radius, Bound::kNonNegative, path + ".safety_radius");
      if (h.max_speed) Check(*h.max_speed, Bound::kPositive, path + ".max_speed");
    }
  }

  void CheckObstacles() const {
    for (std::size_t l = 0; l < s_.obstacles.size(); ++l) {
      const Obstacle& o = s_.obstacles[l];
      const std::string path = Indexed("obstacles", l);
      CheckId(o.id, path + ".id");
      CheckPoint(o.center, path + ".center");
      Check(o.radius, Bound::kNonNegative, path + ".radius");
    }
  }

  void CheckUniqueIds() const {
    std::map<std::string, std::string> robots;  // id → path of its first use
    auto claim = [&](const std::string& id, const std::string& path) {
      const auto [it, inserted] = robots.emplace(id, path);
      if (!inserted) {
        Fail(path + ".id", id,
             "duplicate robot id, already used by " + it->second +
                 "; ids must be unique over all shadowees and shadowers");
      }
    };
    for (std::size_t k = 0; k < s_.shadowees.size(); ++k) {
      claim(s_.shadowees[k].id, Indexed("shadowees", k));
    }
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      claim(s_.shadowers[j].id, Indexed("shadowers", j));
    }
    std::map<std::string, std::string> obstacles;
    for (std::size_t l = 0; l < s_.obstacles.size(); ++l) {
      const std::string path = Indexed("obstacles", l);
      const auto [it, inserted] = obstacles.emplace(s_.obstacles[l].id, path);
      if (!inserted) {
        Fail(path + ".id", s_.obstacles[l].id,
             "duplicate obstacle id, already used by " + it->second +
                 "; ids must be unique among obstacles");
      }
    }
  }

  // docs/MATH.md F: a unicycle's body lies within ℓ of its control point z, the point the law
  // keeps clear of obstacles and robots; its safety radius d must therefore cover ℓ.
  void CheckBody(Kinematics kinematics, const UnicycleBody& body, double safety_radius,
                 const std::string& path) const {
    if (kinematics == Kinematics::kHolonomic) return;
    if (kinematics != Kinematics::kUnicycle) {
      Fail(path + ".kinematics", std::to_string(static_cast<int>(kinematics)),
           "must be one of: holonomic, unicycle");
    }
    Check(body.look_ahead, Bound::kPositive, path + ".look_ahead");
    if (body.max_turn_rate) Check(*body.max_turn_rate, Bound::kPositive, path + ".max_turn_rate");
    if (body.heading) Check(*body.heading, Bound::kAny, path + ".heading");
    if (!(safety_radius >= body.look_ahead)) {
      Fail(path + ".safety_radius", FormatNumber(safety_radius),
           "must be >= look_ahead = " + FormatNumber(body.look_ahead) +
               " for a unicycle robot: its body lies within look_ahead of its control point, "
               "whose clearance the law keeps (docs/MATH.md F)");
    }
  }

  void CheckBodies() const {
    for (std::size_t k = 0; k < s_.shadowees.size(); ++k) {
      const Shadowee& e = s_.shadowees[k];
      CheckBody(e.kinematics, e.unicycle, e.safety_radius, Indexed("shadowees", k));
    }
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      const Shadower& h = s_.shadowers[j];
      CheckBody(h.kinematics, h.unicycle, h.safety_radius, Indexed("shadowers", j));
    }
  }

  const Shadowee& ChasedBy(const Shadower& h) const {
    return s_.shadowees[static_cast<std::size_t>(h.chases)];
  }

  void BuildRobots() {
    for (std::size_t k = 0; k < s_.shadowees.size(); ++k) {
      const Shadowee& e = s_.shadowees[k];
      const std::string path = Indexed("shadowees", k);
      robots_.push_back({path, e.id, path + ".position", FormatList(e.initial_position),
                         e.initial_position, k, e.safety_radius, false, ""});
    }
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      const Shadower& h = s_.shadowers[j];
      const std::string path = Indexed("shadowers", j);
      if (h.at_infinity()) {
        // G: q_j = p_σ(j) − s_j d_j.
        const Vec2 q = ChasedBy(h).initial_position - h.initial_distance * *h.focal_direction;
        robots_.push_back({path, h.id, path + ".distance", FormatNumber(h.initial_distance), q,
                           static_cast<std::size_t>(h.chases), h.safety_radius, true,
                           "p - distance d"});
        continue;
      }
      // q_j = f_j + r_j e(θ_j) (Section II of the paper): r places the shadower on its CCL.
      const Vec2 q = h.focal_point + h.initial_r * UnitVector(h.initial_theta);
      robots_.push_back({path, h.id, path + ".r", FormatNumber(h.initial_r), q,
                         static_cast<std::size_t>(h.chases), h.safety_radius, true,
                         "f + r e(theta)"});
    }
  }

  // (3) S_j = ½|p_σ(j) − f_j|² > 0 at the start, and θ_j(0) = bearing of p_σ(j) from f_j
  // (docs/MATH.md A, "Camouflage"): the shadower starts on its camouflage constraint line.
  // A shadower at infinity starts on its line by construction and has no S (docs/MATH.md G).
  void CheckFocalPointsAndCcl() const {
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      const Shadower& h = s_.shadowers[j];
      if (h.at_infinity()) continue;
      const std::string path = Indexed("shadowers", j);
      const Shadowee& e = ChasedBy(h);
      const std::string shadowee_path = Indexed("shadowees", static_cast<std::size_t>(h.chases));
      const Vec2 rel = e.initial_position - h.focal_point;
      const double S = 0.5 * rel.squaredNorm();
      if (!(S > 0.0)) {
        Fail(shadowee_path + ".position", FormatList(e.initial_position),
             "on the focal point of " + path + " '" + h.id +
                 "', which chases it: S = |p - f|^2 / 2 = " + FormatNumber(S) +
                 " must be > 0 (the singular point of (1), excluded from D by (3))");
      }
      const double bearing = std::atan2(rel.y(), rel.x());
      const double off = std::remainder(h.initial_theta - bearing, kTwoPi);
      if (!(std::abs(off) <= kCclBearingTolerance_rad)) {
        Fail(path + ".theta", FormatNumber(h.initial_theta),
             "not on its camouflage constraint line: must equal the bearing " +
                 FormatNumber(bearing) + " rad of its shadowee " + shadowee_path + " '" + e.id +
                 "' at " + FormatPoint(e.initial_position) + " seen from the focal point " +
                 FormatPoint(h.focal_point) +
                 " (mod 2*pi, within 1e-9 rad); omit theta to have it computed");
      }
    }
  }

  std::string ObstacleLabel(std::size_t l) const {
    const Obstacle& o = s_.obstacles[l];
    return Indexed("obstacles", l) + " '" + o.id + "' (centre " + FormatPoint(o.center) +
           ", radius " + FormatNumber(o.radius) + ")";
  }

  // (4a), (4b): W = ½(|z − o_l|² − (ro_l + d)²) > 0 at the start, z = p_k or q_j.
  void CheckInitialObstacles() const {
    for (const RobotRef& a : robots_) {
      for (std::size_t l = 0; l < s_.obstacles.size(); ++l) {
        const Obstacle& o = s_.obstacles[l];
        const double dist = (a.z0 - o.center).norm();
        if (dist <= o.radius + a.d) {
          const std::string where =
              a.is_shadower
                  ? "the shadower starts at q = " + a.start_rule + " = " + FormatPoint(a.z0)
                  : "the shadowee starts at p = " + FormatPoint(a.z0);
          Fail(a.position_key, a.position_text,
               where + " inside obstacle " + ObstacleLabel(l) + ": |z - o| = " +
                   FormatNumber(dist) + " must be > ro + d = " + FormatNumber(o.radius + a.d) +
                   " (W > 0 of " + (a.is_shadower ? "(4a)" : "(4b)") + ", domain D of (5))");
        }
      }
    }
  }

  // docs/MATH.md B: D_AB = ½(|z_A − z_B|² − (d_A + d_B)²) > 0 for every avoiding pair. A pair
  // avoids unless it is a shadower and its own shadowee or two shadowers of the same shadowee, i.e.
  // exactly when the two robots belong to different groups.
  void CheckInitialPairs() const {
    for (std::size_t b = 0; b < robots_.size(); ++b) {
      for (std::size_t a = 0; a < b; ++a) {
        const RobotRef& A = robots_[a];
        const RobotRef& B = robots_[b];
        if (A.group == B.group) continue;
        const double dist = (A.z0 - B.z0).norm();
        if (dist <= A.d + B.d) {
          Fail(B.position_key, B.position_text,
               "overlaps " + A.Label() + " at the start: |z_A - z_B| = " + FormatNumber(dist) +
                   " must be > d_A + d_B = " + FormatNumber(A.d + B.d) +
                   " (D_AB > 0, docs/MATH.md B; robots " + FormatPoint(A.z0) + " and " +
                   FormatPoint(B.z0) + ")");
        }
      }
    }
  }

  // The equilibrium (every robot of group k on τ_k) must lie in D too (docs/MATH.md B), otherwise L
  // cannot vanish there and the guarantee of Section VI says nothing.
  void CheckEquilibrium() const {
    for (const RobotRef& a : robots_) {
      const Shadowee& e = s_.shadowees[a.group];
      const std::string target_path = Indexed("shadowees", a.group) + ".target";
      for (std::size_t l = 0; l < s_.obstacles.size(); ++l) {
        const Obstacle& o = s_.obstacles[l];
        const double dist = (e.target - o.center).norm();
        if (dist <= o.radius + a.d) {
          const std::string who = a.is_shadower
                                      ? " for " + a.Label() + ", which ends on it (W of (4a))"
                                      : " (W of (4b))";
          Fail(target_path, FormatList(e.target),
               "target inside obstacle " + ObstacleLabel(l) + who +
                   ": at the equilibrium |tau - o| = " + FormatNumber(dist) +
                   " must be > ro + d = " + FormatNumber(o.radius + a.d) +
                   " (the equilibrium must lie in D of (5))");
        }
      }
    }
    for (std::size_t j = 0; j < s_.shadowers.size(); ++j) {
      const Shadower& h = s_.shadowers[j];
      if (h.at_infinity()) continue;  // no S_j (docs/MATH.md G)
      const Shadowee& e = ChasedBy(h);
      const double S = 0.5 * (e.target - h.focal_point).squaredNorm();
      if (!(S > 0.0)) {
        Fail(Indexed("shadowees", static_cast<std::size_t>(h.chases)) + ".target",
             FormatList(e.target),
             "target on the focal point of " + Indexed("shadowers", j) + " '" + h.id +
                 "', which chases it: at the equilibrium S = |tau - f|^2 / 2 = " + FormatNumber(S) +
                 " must be > 0 ((3); r* = |tau - f| would be 0)");
      }
    }
    for (std::size_t b = 0; b < robots_.size(); ++b) {
      for (std::size_t a = 0; a < b; ++a) {
        const RobotRef& A = robots_[a];
        const RobotRef& B = robots_[b];
        if (A.group == B.group) continue;
        const Vec2& tau_A = s_.shadowees[A.group].target;
        const Vec2& tau_B = s_.shadowees[B.group].target;
        const double dist = (tau_A - tau_B).norm();
        if (dist <= A.d + B.d) {
          const std::size_t later = std::max(A.group, B.group);
          Fail(Indexed("shadowees", later) + ".target", FormatList(s_.shadowees[later].target),
               "targets too close together: at the equilibrium " + A.Label() + " (on " +
                   FormatPoint(tau_A) + ") and " + B.Label() + " (on " + FormatPoint(tau_B) +
                   ") are " + FormatNumber(dist) + " apart, must be > d_A + d_B = " +
                   FormatNumber(A.d + B.d) + " (D_AB > 0, docs/MATH.md B)");
        }
      }
    }
  }

  const Scenario& s_;
  const SourceMap& where_;
  std::vector<RobotRef> robots_;
};

}  // namespace

void SourceMap::Add(const std::string& key_path, int line, int column) {
  marks_.emplace(key_path, std::make_pair(line, column));
}

SourceLocation SourceMap::Find(const std::string& key_path) const {
  // The top-level map is recorded under the empty path, so every key falls back to it at last.
  std::string path = key_path;
  while (true) {
    const auto it = marks_.find(path);
    if (it != marks_.end()) return {file_, it->second.first, it->second.second};
    if (path.empty()) return {file_, 0, 0};
    const std::size_t cut = path.find_last_of(".[");
    path.resize(cut == std::string::npos ? 0 : cut);
  }
}

void ValidateScenario(const Scenario& s) { ValidateScenario(s, SourceMap(s.source)); }

void ValidateScenario(const Scenario& s, const SourceMap& where) { Validator(s, where).Run(); }

bool SatisfiesBound(double value, Bound bound) {
  if (!std::isfinite(value)) return false;
  switch (bound) {
    case Bound::kAny:
      return true;
    case Bound::kPositive:
      return value > 0.0;
    case Bound::kNonNegative:
      return value >= 0.0;
  }
  return false;
}

std::string BoundRule(double value, Bound bound) {
  if (!std::isfinite(value)) return "must be finite";
  switch (bound) {
    case Bound::kAny:
      break;
    case Bound::kPositive:
      return "must be > 0";
    case Bound::kNonNegative:
      return "must be >= 0";
  }
  return "must be finite";
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  // Shortest text that reads back exactly, fixed or scientific whichever is shorter.
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) return "?";
  return std::string(buffer, end);
}

std::string FormatPoint(const Vec2& z) {
  return "(" + FormatNumber(z.x()) + ", " + FormatNumber(z.y()) + ")";
}

}  // namespace mocam::core
