#include "common/core/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "common/core/strict_yaml.h"

namespace mocam::core {
namespace {

const Keys kTopLevelKeys = {"version",        "name",      "description", "eta",
                            "capture_radius", "defaults",  "integration", "run",
                            "shadowees",      "shadowers", "obstacles"};
const Keys kRunKeys = {"mode", "control_rate_hz", "time_scale", "stale_timeout_ms"};
const Keys kDefaultsKeys = {"gains",      "safety_radius", "target_radius", "max_speed",
                            "kinematics", "look_ahead",    "max_turn_rate"};
const Keys kIntegrationKeys = {"method",
                               "step",
                               "t_max",
                               "record_interval",
                               "abs_tol",
                               "rel_tol",
                               "stop_when_converged",
                               "stall_time",
                               "stall_speed",
                               "stall_L_rate",
                               "stop_when_stalled"};
const Keys kShadoweeKeys = {"id",         "position",      "target",    "target_radius",
                            "gains",      "safety_radius", "max_speed", "kinematics",
                            "look_ahead", "max_turn_rate", "heading"};
const Keys kShadowerKeys = {
    "id",         "focal_point", "focal_direction", "distance",      "chases",
    "r",          "theta",       "gains",           "safety_radius", "max_speed",
    "kinematics", "look_ahead",  "max_turn_rate",   "heading"};
/// Keys of a shadower with a focal point that one at infinity must not have, and the other way
/// round (docs/MATH.md G).
const Keys kFocalPointKeys = {"r", "theta"};
/// Keys that only a unicycle robot may carry (docs/MATH.md F).
const Keys kUnicycleKeys = {"look_ahead", "max_turn_rate", "heading"};
const Keys kObstacleKeys = {"id", "center", "radius"};
const Keys kShadowerGainKeys = {"alpha", "beta", "gamma", "delta"};
const Keys kShadoweeGainKeys = {"alpha", "beta", "delta"};

/// Values of the `defaults` block, applied to every robot that does not set its own.
struct Defaults {
  Gains gains;
  double safety_radius = 0.0;  ///< m
  double target_radius = 0.5;  ///< m, shadowees only
  std::optional<double> max_speed;
  Kinematics kinematics = Kinematics::kHolonomic;
  std::optional<double> look_ahead;     ///< ℓ, m; read by unicycle robots only
  std::optional<double> max_turn_rate;  ///< ω_max, rad/s; read by unicycle robots only
};

class Parser : public StrictYamlReader {
 public:
  using StrictYamlReader::StrictYamlReader;

  Scenario Parse(const std::string& text) {
    const YAML::Node root =
        LoadDocument(text, "a map with at least the keys version, name and shadowees");
    try {
      return ParseRoot(root);
    } catch (const YAML::Exception& e) {
      // Not expected (every access is type-checked first); reported as bad input, never a crash.
      Fail(e.mark, "", "", "cannot read the scenario: " + e.msg);
    }
  }

 private:
  Vec2 Point(const YAML::Node& n, const std::string& path) {
    return Pair(n, path, Bound::kAny, "[x, y]");
  }

  /// δ: one number for both components, or [dx, dy].
  Vec2 Delta(const YAML::Node& n, const std::string& path) {
    if (n.IsScalar()) {
      const double delta = Number(n, path, Bound::kPositive);
      return {delta, delta};
    }
    if (!n.IsSequence()) {
      Fail(path, Render(n),
           std::string("must be a number or a list [dx, dy] of 2 numbers, not ") + KindOf(n));
    }
    return Pair(n, path, Bound::kPositive, "[dx, dy]");
  }

  Scenario ParseRoot(const YAML::Node& root) {
    if (!root.IsMap()) {
      Fail(root.Mark(), "", "",
           std::string("the top level must be a map with the keys version, name, shadowees, ...; "
                       "found ") +
               KindOf(root) + " (" + Render(root) + ")");
    }
    Record("", root.Mark());
    Scenario s;
    ReadVersion(root);
    ExpectMap(root, "", kTopLevelKeys, "the scenario");

    s.version = kScenarioFormatVersion;
    s.name = Text(Require(root, "", "name"), "name");
    if (const YAML::Node n = Get(root, "description"); n.IsDefined()) {
      s.description = Text(n, "description");
    }
    if (const YAML::Node n = Get(root, "eta"); n.IsDefined()) {
      s.eta = Number(n, "eta", Bound::kNonNegative);
    }
    if (const YAML::Node n = Get(root, "capture_radius"); n.IsDefined()) {
      s.capture_radius = Number(n, "capture_radius", Bound::kPositive);
    }
    Defaults defaults;
    if (const YAML::Node n = Get(root, "defaults"); n.IsDefined()) defaults = ReadDefaults(n);
    if (const YAML::Node n = Get(root, "integration"); n.IsDefined()) {
      ReadIntegration(n, &s.integration);
    }
    if (const YAML::Node n = Get(root, "run"); n.IsDefined()) ReadRun(n, &s.run);

    // Shadowees first whatever the order in the file: shadowers refer to them by id.
    const YAML::Node shadowees = Require(root, "", "shadowees");
    ForEachItem(shadowees, "shadowees", "shadowee", [&](const YAML::Node& n, const std::string& p) {
      s.shadowees.push_back(ReadShadowee(n, p, defaults));
    });
    if (s.shadowees.empty()) Fail("shadowees", "[]", "must list at least one shadowee");
    if (const YAML::Node n = Get(root, "obstacles"); n.IsDefined()) {
      ForEachItem(n, "obstacles", "obstacle", [&](const YAML::Node& item, const std::string& p) {
        s.obstacles.push_back(ReadObstacle(item, p));
      });
    }
    if (const YAML::Node n = Get(root, "shadowers"); n.IsDefined()) {
      ForEachItem(n, "shadowers", "shadower", [&](const YAML::Node& item, const std::string& p) {
        s.shadowers.push_back(ReadShadower(item, p, defaults, s));
      });
    }
    return s;
  }

  void ReadVersion(const YAML::Node& root) {
    const YAML::Node n = Get(root, "version");
    if (!n.IsDefined()) {
      Fail(root.Mark(), "version", "", "required key is missing; the format version must be 1");
    }
    Record("version", n.IsNull() ? root.Mark() : n.Mark());
    static const std::regex kInteger("[-+]?[0-9]+");
    if (!n.IsScalar() || n.Tag() != "?" || !std::regex_match(n.Scalar(), kInteger)) {
      Fail("version", Render(n), "must be the integer 1 (the format version)");
    }
    if (n.Scalar() != "1" && n.Scalar() != "+1") {
      Fail("version", n.Scalar(), "unsupported format version; must be 1");
    }
  }

  void ReadGains(const YAML::Node& n, const std::string& path, Gains* g, bool is_shadower,
                 bool is_defaults) {
    if (is_defaults || is_shadower) {
      ExpectMap(n, path, kShadowerGainKeys, "gains");
    } else {
      ExpectMap(n, path, kShadoweeGainKeys, "gains", "gamma",
                "not allowed for a shadowee: gamma weighs a shadower's singularity term "
                "gamma V/S of (5); a shadowee's gains are alpha, beta, delta");
    }
    if (const YAML::Node v = Get(n, "alpha"); v.IsDefined()) {
      g->alpha = Number(v, Child(path, "alpha"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "beta"); v.IsDefined()) {
      g->beta = Number(v, Child(path, "beta"), Bound::kNonNegative);
    }
    if (const YAML::Node v = Get(n, "gamma"); v.IsDefined()) {
      g->gamma = Number(v, Child(path, "gamma"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "delta"); v.IsDefined()) {
      g->delta = Delta(v, Child(path, "delta"));
    }
  }

  Defaults ReadDefaults(const YAML::Node& n) {
    ExpectMap(n, "defaults", kDefaultsKeys, "values applied to every robot");
    Defaults d;
    if (const YAML::Node v = Get(n, "gains"); v.IsDefined()) {
      ReadGains(v, "defaults.gains", &d.gains, /*is_shadower=*/false, /*is_defaults=*/true);
    }
    if (const YAML::Node v = Get(n, "safety_radius"); v.IsDefined()) {
      d.safety_radius = Number(v, "defaults.safety_radius", Bound::kNonNegative);
    }
    if (const YAML::Node v = Get(n, "target_radius"); v.IsDefined()) {
      d.target_radius = Number(v, "defaults.target_radius", Bound::kNonNegative);
    }
    if (const YAML::Node v = Get(n, "max_speed"); v.IsDefined()) {
      d.max_speed = Number(v, "defaults.max_speed", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "kinematics"); v.IsDefined()) {
      d.kinematics = ReadKinematics(v, "defaults.kinematics");
    }
    // Unicycle values in defaults are the team's body; holonomic robots do not read them, so a
    // mixed team can name its unicycles' look-ahead once.
    if (const YAML::Node v = Get(n, "look_ahead"); v.IsDefined()) {
      d.look_ahead = Number(v, "defaults.look_ahead", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "max_turn_rate"); v.IsDefined()) {
      d.max_turn_rate = Number(v, "defaults.max_turn_rate", Bound::kPositive);
    }
    return d;
  }

  void ReadIntegration(const YAML::Node& n, IntegrationOptions* o) {
    ExpectMap(n, "integration", kIntegrationKeys, "integration options");
    if (const YAML::Node v = Get(n, "method"); v.IsDefined()) {
      const std::string method = Text(v, "integration.method");
      if (method == "rk4") {
        o->method = IntegratorKind::kRk4;
      } else if (method == "dopri5") {
        o->method = IntegratorKind::kDopri5;
      } else {
        Fail("integration.method", Printable(method), "must be one of: rk4, dopri5");
      }
    }
    if (const YAML::Node v = Get(n, "step"); v.IsDefined()) {
      o->step_s = Number(v, "integration.step", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "t_max"); v.IsDefined()) {
      o->t_max_s = Number(v, "integration.t_max", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "record_interval"); v.IsDefined()) {
      o->record_interval_s = Number(v, "integration.record_interval", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "abs_tol"); v.IsDefined()) {
      o->abs_tol = Number(v, "integration.abs_tol", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "rel_tol"); v.IsDefined()) {
      o->rel_tol = Number(v, "integration.rel_tol", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "stop_when_converged"); v.IsDefined()) {
      o->stop_when_converged = Bool(v, "integration.stop_when_converged");
    }
    if (const YAML::Node v = Get(n, "stall_time"); v.IsDefined()) {
      o->stall_time_s = Number(v, "integration.stall_time", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "stall_speed"); v.IsDefined()) {
      o->stall_speed = Number(v, "integration.stall_speed", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "stall_L_rate"); v.IsDefined()) {
      o->stall_L_rate = Number(v, "integration.stall_L_rate", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "stop_when_stalled"); v.IsDefined()) {
      o->stop_when_stalled = Bool(v, "integration.stop_when_stalled");
    }
  }

  void ReadRun(const YAML::Node& n, RunOptions* o) {
    ExpectMap(n, "run", kRunKeys, "distributed run options");
    if (const YAML::Node v = Get(n, "mode"); v.IsDefined()) {
      const std::string mode = Text(v, "run.mode");
      if (mode == "lockstep") {
        o->mode = RunMode::kLockstep;
      } else if (mode == "realtime") {
        o->mode = RunMode::kRealtime;
      } else {
        Fail("run.mode", Printable(mode), "must be one of: lockstep, realtime");
      }
    }
    if (const YAML::Node v = Get(n, "control_rate_hz"); v.IsDefined()) {
      o->control_rate_hz = Number(v, "run.control_rate_hz", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "time_scale"); v.IsDefined()) {
      o->time_scale = Number(v, "run.time_scale", Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "stale_timeout_ms"); v.IsDefined()) {
      const double ms = Number(v, "run.stale_timeout_ms", Bound::kPositive);
      if (ms != std::floor(ms) || ms > 600000.0) {
        Fail("run.stale_timeout_ms", FormatNumber(ms), "must be a whole number of ms, 1..600000");
      }
      o->stale_timeout_ms = static_cast<int>(ms);
    }
  }

  /// safety_radius and max_speed, common to both kinds of robot.
  void ReadRobotCommon(const YAML::Node& n, const std::string& path, const Defaults& defaults,
                       double* safety_radius, std::optional<double>* max_speed) {
    *safety_radius = defaults.safety_radius;
    if (const YAML::Node v = Get(n, "safety_radius"); v.IsDefined()) {
      *safety_radius = Number(v, Child(path, "safety_radius"), Bound::kNonNegative);
    }
    *max_speed = defaults.max_speed;
    if (const YAML::Node v = Get(n, "max_speed"); v.IsDefined()) {
      *max_speed = Number(v, Child(path, "max_speed"), Bound::kPositive);
    }
  }

  Kinematics ReadKinematics(const YAML::Node& n, const std::string& path) const {
    const std::string kinematics = Text(n, path);
    if (kinematics == "holonomic") return Kinematics::kHolonomic;
    if (kinematics == "unicycle") return Kinematics::kUnicycle;
    Fail(path, Printable(kinematics), "must be one of: holonomic, unicycle");
  }

  /// kinematics and the unicycle body (docs/MATH.md F), common to both kinds of robot.
  void ReadBody(const YAML::Node& n, const std::string& path, const Defaults& defaults,
                Kinematics* kinematics, UnicycleBody* body) const {
    *kinematics = defaults.kinematics;
    if (const YAML::Node v = Get(n, "kinematics"); v.IsDefined()) {
      *kinematics = ReadKinematics(v, Child(path, "kinematics"));
    }
    if (*kinematics == Kinematics::kHolonomic) {
      for (const std::string& key : kUnicycleKeys) {
        if (const YAML::Node v = Get(n, key); v.IsDefined()) {
          Fail(Child(path, key), Render(v),
               "only a unicycle robot has it (kinematics: unicycle); this robot is holonomic");
        }
      }
      return;
    }
    if (const YAML::Node v = Get(n, "look_ahead"); v.IsDefined()) {
      body->look_ahead = Number(v, Child(path, "look_ahead"), Bound::kPositive);
    } else if (defaults.look_ahead) {
      body->look_ahead = *defaults.look_ahead;
    } else {
      Fail(Child(path, "look_ahead"), "",
           "required key is missing for a unicycle robot: the distance l > 0 (m) of its control "
           "point ahead of its wheel axle (docs/MATH.md F); or set defaults.look_ahead");
    }
    body->max_turn_rate = defaults.max_turn_rate;
    if (const YAML::Node v = Get(n, "max_turn_rate"); v.IsDefined()) {
      body->max_turn_rate = Number(v, Child(path, "max_turn_rate"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "heading"); v.IsDefined()) {
      body->heading = Number(v, Child(path, "heading"), Bound::kAny);
    }
  }

  Shadowee ReadShadowee(const YAML::Node& n, const std::string& path, const Defaults& defaults) {
    ExpectMap(n, path, kShadoweeKeys, "a shadowee");
    Shadowee e;
    e.id = Text(Require(n, path, "id"), Child(path, "id"));
    e.initial_position = Point(Require(n, path, "position"), Child(path, "position"));
    e.target = Point(Require(n, path, "target"), Child(path, "target"));
    e.target_radius = defaults.target_radius;
    if (const YAML::Node v = Get(n, "target_radius"); v.IsDefined()) {
      e.target_radius = Number(v, Child(path, "target_radius"), Bound::kNonNegative);
    }
    e.gains = defaults.gains;
    if (const YAML::Node v = Get(n, "gains"); v.IsDefined()) {
      ReadGains(v, Child(path, "gains"), &e.gains, /*is_shadower=*/false, /*is_defaults=*/false);
    }
    ReadRobotCommon(n, path, defaults, &e.safety_radius, &e.max_speed);
    ReadBody(n, path, defaults, &e.kinematics, &e.unicycle);
    return e;
  }

  Shadower ReadShadower(const YAML::Node& n, const std::string& path, const Defaults& defaults,
                        const Scenario& s) {
    ExpectMap(n, path, kShadowerKeys, "a shadower");
    Shadower h;
    h.id = Text(Require(n, path, "id"), Child(path, "id"));
    const YAML::Node direction = Get(n, "focal_direction");
    if (direction.IsDefined()) {
      ReadFocalDirection(n, direction, path, &h);
    } else {
      if (const YAML::Node v = Get(n, "distance"); v.IsDefined()) {
        Fail(Child(path, "distance"), Render(v),
             "only a shadower at infinity has it (with focal_direction, docs/MATH.md G); a "
             "shadower with a focal point starts at r from it");
      }
      if (!Get(n, "focal_point").IsDefined()) {
        Fail(Child(path, "focal_point"), "",
             "required key is missing: a shadower has a focal_point, or a focal_direction for a "
             "focal point at infinity (docs/MATH.md G)");
      }
      h.focal_point = Point(Require(n, path, "focal_point"), Child(path, "focal_point"));
    }
    const std::string chases = Text(Require(n, path, "chases"), Child(path, "chases"));
    for (std::size_t k = 0; k < s.shadowees.size() && h.chases < 0; ++k) {
      if (s.shadowees[k].id == chases) h.chases = static_cast<int>(k);
    }
    if (h.chases < 0) {
      std::string ids;
      for (const Shadowee& e : s.shadowees) ids += (ids.empty() ? "" : ", ") + e.id;
      Fail(Child(path, "chases"), Printable(chases),
           "no shadowee has this id; a shadower chases one of the shadowees: " + ids);
    }
    if (h.at_infinity()) {
      h.initial_distance =
          Number(Require(n, path, "distance"), Child(path, "distance"), Bound::kPositive);
    } else {
      ReadFocalPointStart(n, path, s, &h);
    }
    h.gains = defaults.gains;
    if (const YAML::Node v = Get(n, "gains"); v.IsDefined()) {
      ReadGains(v, Child(path, "gains"), &h.gains, /*is_shadower=*/true, /*is_defaults=*/false);
      if (const YAML::Node g = Get(v, "gamma"); h.at_infinity() && g.IsDefined()) {
        Fail(Child(Child(path, "gains"), "gamma"), Render(g),
             "not allowed for a shadower at infinity: gamma weighs the singularity term "
             "gamma V/S of (5), which has no focal point to avoid (docs/MATH.md G)");
      }
    }
    ReadRobotCommon(n, path, defaults, &h.safety_radius, &h.max_speed);
    ReadBody(n, path, defaults, &h.kinematics, &h.unicycle);
    return h;
  }

  /// d_j of a shadower at infinity, normalised (docs/MATH.md G), and the keys it excludes.
  void ReadFocalDirection(const YAML::Node& n, const YAML::Node& direction, const std::string& path,
                          Shadower* h) {
    if (const YAML::Node v = Get(n, "focal_point"); v.IsDefined()) {
      Fail(Child(path, "focal_point"), Render(v),
           "not allowed with focal_direction: a shadower has a focal point or a focal point at "
           "infinity in the direction focal_direction, not both (docs/MATH.md G)");
    }
    for (const std::string& key : kFocalPointKeys) {
      if (const YAML::Node v = Get(n, key); v.IsDefined()) {
        Fail(Child(path, key), Render(v),
             "not allowed for a shadower at infinity (focal_direction): its state is its "
             "distance from its shadowee along that direction, the key distance "
             "(docs/MATH.md G)");
      }
    }
    const std::string key = Child(path, "focal_direction");
    const Vec2 d = Pair(direction, key, Bound::kAny, "[dx, dy]");
    const double length = d.norm();
    if (!(length > 0.0) || !std::isfinite(length)) {
      Fail(key, Render(direction),
           "must be a non-zero direction [dx, dy] (from the shadower towards its shadowee; "
           "it is normalised)");
    }
    // A direction already unit to rounding, as the writer writes one, is kept bit for bit so that
    // a written scenario reads back identical.
    h->focal_direction =
        std::abs(length - 1.0) <= 4 * std::numeric_limits<double>::epsilon() ? d : Vec2(d / length);
  }

  /// r_j(0) and θ_j(0) of a shadower with a focal point.
  void ReadFocalPointStart(const YAML::Node& n, const std::string& path, const Scenario& s,
                           Shadower* h) {
    h->initial_r = Number(Require(n, path, "r"), Child(path, "r"), Bound::kPositive);
    const Vec2 p = s.shadowees[static_cast<std::size_t>(h->chases)].initial_position;
    if (const YAML::Node v = Get(n, "theta"); v.IsDefined()) {
      h->initial_theta = Number(v, Child(path, "theta"), Bound::kAny);
    } else if (p != h->focal_point) {
      // Start on the CCL (docs/MATH.md A): θ(0) is the bearing of the chased shadowee from f.
      // On the focal point the bearing is undefined; ValidateScenario rejects that (S = 0, (3)).
      h->initial_theta = std::atan2(p.y() - h->focal_point.y(), p.x() - h->focal_point.x());
    }
  }

  Obstacle ReadObstacle(const YAML::Node& n, const std::string& path) {
    ExpectMap(n, path, kObstacleKeys, "an obstacle");
    Obstacle o;
    o.id = Text(Require(n, path, "id"), Child(path, "id"));
    o.center = Point(Require(n, path, "center"), Child(path, "center"));
    o.radius = Number(Require(n, path, "radius"), Child(path, "radius"), Bound::kNonNegative);
    return o;
  }
};

std::string Plural(int count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

}  // namespace

Scenario LoadScenarioString(const std::string& yaml_text, const std::string& source_name) {
  const std::string source = source_name.empty() ? "<string>" : source_name;
  SourceMap where(source);
  Scenario s = Parser(source, &where).Parse(yaml_text);
  s.source = source;
  ValidateScenario(s, where);
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  return LoadScenarioString(ReadConfigFile(path, "scenario"), path);
}

std::string DescribeScenario(const Scenario& s) {
  std::ostringstream out;
  out << s.name << ": " << Plural(s.num_shadowees(), "shadowee") << ", "
      << Plural(s.num_shadowers(), "shadower") << ", "
      << Plural(static_cast<int>(s.obstacles.size()), "obstacle") << "; ";
  const IntegrationOptions& o = s.integration;
  if (o.method == IntegratorKind::kDopri5) {
    out << "dopri5 h0=" << FormatNumber(o.step_s) << " s, abs_tol=" << FormatNumber(o.abs_tol)
        << ", rel_tol=" << FormatNumber(o.rel_tol);
  } else {
    out << "rk4 h=" << FormatNumber(o.step_s) << " s";
  }
  out << ", t_max=" << FormatNumber(o.t_max_s) << " s";
  return out.str();
}

}  // namespace mocam::core
