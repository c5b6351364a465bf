#include "common/core/scenario_loader.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

namespace mocam::core {
namespace {

using Keys = std::vector<std::string>;

const Keys kTopLevelKeys = {"version",  "name",        "description", "eta",       "capture_radius",
                            "defaults", "integration", "run",         "shadowees",   "shadowers",
                            "obstacles"};
const Keys kRunKeys = {"mode", "control_rate_hz", "time_scale", "stale_timeout_ms"};
const Keys kDefaultsKeys = {"gains", "safety_radius", "target_radius", "max_speed"};
const Keys kIntegrationKeys = {
    "method", "step", "t_max", "record_interval", "abs_tol", "rel_tol", "stop_when_converged"};
const Keys kShadoweeKeys = {"id",    "position",      "target",   "target_radius",
                            "gains", "safety_radius", "max_speed"};
const Keys kShadowerKeys = {"id",    "focal_point", "chases",        "r",
                            "theta", "gains",       "safety_radius", "max_speed"};
const Keys kObstacleKeys = {"id", "center", "radius"};
const Keys kShadowerGainKeys = {"alpha", "beta", "gamma", "delta"};
const Keys kShadoweeGainKeys = {"alpha", "beta", "delta"};

constexpr int kMaxRenderedDepth = 3;

std::string Join(const Keys& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Text from the file as it may appear in a message: non-printable bytes and invalid UTF-8
/// escaped as \xNN, cut after kMaxQuotedChars characters with "…" (PrintableText).
std::string Printable(const std::string& text) { return PrintableText(text); }

/// Whether `text` (valid UTF-8, as PrintableText makes it) is longer than a quoted value may be.
bool TooLong(const std::string& text) {
  std::size_t chars = 0;
  for (const char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++chars;  // not a continuation byte
  }
  return chars > kMaxQuotedChars;
}

void RenderInto(const YAML::Node& n, int depth, std::string* out) {
  if (TooLong(*out)) return;
  switch (n.Type()) {
    case YAML::NodeType::Null:
      *out += "null";
      return;
    case YAML::NodeType::Scalar:
      // Cut at one character more than shown, so that Render still sees that it is too long.
      *out += n.Tag() == "!" ? "\"" + PrintableText(n.Scalar(), kMaxQuotedChars + 1) + "\""
                             : PrintableText(n.Scalar(), kMaxQuotedChars + 1);
      return;
    case YAML::NodeType::Sequence: {
      if (depth >= kMaxRenderedDepth) {
        *out += "[...]";
        return;
      }
      *out += "[";
      bool first = true;
      for (const YAML::Node& item : n) {
        if (!first) *out += ", ";
        first = false;
        RenderInto(item, depth + 1, out);
        if (TooLong(*out)) return;
      }
      *out += "]";
      return;
    }
    case YAML::NodeType::Map: {
      if (depth >= kMaxRenderedDepth) {
        *out += "{...}";
        return;
      }
      *out += "{";
      bool first = true;
      for (const auto& kv : n) {
        if (!first) *out += ", ";
        first = false;
        RenderInto(kv.first, depth + 1, out);
        *out += ": ";
        RenderInto(kv.second, depth + 1, out);
        if (TooLong(*out)) return;
      }
      *out += "}";
      return;
    }
    case YAML::NodeType::Undefined:
      *out += "(undefined)";
      return;
  }
}

/// A node as a short one-line text for messages: the scalar as written (escaped by
/// PrintableText), lists and maps in flow style, cut after kMaxQuotedChars characters with "…".
std::string Render(const YAML::Node& n) {
  std::string out;
  RenderInto(n, 0, &out);
  return PrintableText(out);
}

const char* KindOf(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return n.Tag() == "!" ? "a quoted string" : "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

/// Values of the `defaults` block, applied to every robot that does not set its own.
struct Defaults {
  Gains gains;
  double safety_radius = 0.0;  ///< m
  double target_radius = 0.5;  ///< m, shadowees only
  std::optional<double> max_speed;
};

/// Records where each document starts and ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

class Parser {
 public:
  Parser(const std::string& file, SourceMap* where) : file_(file), where_(where) {}

  Scenario Parse(const std::string& text) {
    bool has_document = false;
    try {
      has_document = CheckDocuments(text);
    } catch (const YAML::Exception& e) {
      Fail(e.mark, "", "", "not valid YAML: " + e.msg);
    }
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      Fail(e.mark, "", "", "not valid YAML: " + e.msg);
    }
    if (!has_document) {
      Fail(FirstLine(), "", "",
           "the file is empty: expected a map with at least the keys version, name and shadowees");
    }
    if (root.IsNull()) {
      Fail(root.Mark(), "", "",
           "the document is empty (null): expected a map with at least the keys version, name "
           "and shadowees");
    }
    try {
      return ParseRoot(root);
    } catch (const YAML::Exception& e) {
      // Not expected (every access is type-checked first); reported as bad input, never a crash.
      Fail(e.mark, "", "", "cannot read the scenario: " + e.msg);
    }
  }

 private:
  SourceLocation At(const YAML::Mark& mark) const {
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};  // yaml-cpp marks are 0-based
  }

  static YAML::Mark FirstLine() {
    YAML::Mark mark;  // line 0, column 0: reported as 1:1
    return mark;
  }

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path, const std::string& value,
                         const std::string& rule) const {
    throw ScenarioError(At(mark), path, value, rule);
  }

  /// Fails at the recorded location of `path` (or of its nearest enclosing key).
  [[noreturn]] void Fail(const std::string& path, const std::string& value,
                         const std::string& rule) const {
    throw ScenarioError(where_->Find(path), path, value, rule);
  }

  /// Walks the documents of `text` with yaml-cpp's event parser, fails unless there is at most one,
  /// and returns whether there is one. yaml-cpp 0.7 stalls on a stray token such as ',' where a
  /// node should start: it reports a null document again and again without consuming the token, so
  /// YAML::LoadAll never returns (jbeder/yaml-cpp#1040, fixed upstream in 2024). Hence at most two
  /// documents are read, and a second one that does not start with '---' or a directive is that
  /// stall, i.e. a syntax error.
  bool CheckDocuments(const std::string& text) const {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
    }
    if (starts.marks.size() >= 2) {
      const YAML::Mark& second = starts.marks[1];
      const auto pos = static_cast<std::size_t>(second.pos);
      if (text.compare(pos, 3, "---") == 0 || text.compare(pos, 1, "%") == 0) {
        Fail(second, "", "",
             "the file holds more than one YAML document; a scenario file holds exactly one "
             "(remove the extra '---')");
      }
      const std::string token = pos < text.size() ? Printable(text.substr(pos, 1)) : "";
      Fail(second, "", "", "not valid YAML: unexpected '" + token + "' where a value should start");
    }
    return !starts.marks.empty();
  }

  void Record(const std::string& path, const YAML::Mark& mark) {
    const SourceLocation at = At(mark);
    if (at.line > 0) where_->Add(path, at.line, at.column);
  }

  /// `n` must be a map whose keys are distinct plain strings out of `allowed`; records the
  /// location of every value. `forbidden`/`forbidden_rule`: a key that is known elsewhere and gets
  /// its own message here.
  void ExpectMap(const YAML::Node& n, const std::string& path, const Keys& allowed,
                 const std::string& what, const std::string& forbidden = "",
                 const std::string& forbidden_rule = "") {
    if (!n.IsMap()) {
      Fail(path, Render(n),
           std::string("must be a map (") + what + "), not " + KindOf(n) +
               "; allowed keys: " + Join(allowed));
    }
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const YAML::Node& key = kv.first;
      const YAML::Node& value = kv.second;
      if (!key.IsScalar()) {
        Fail(key.Mark(), Child(path, Render(key)), "",
             "a key must be a plain string; allowed keys: " + Join(allowed));
      }
      const std::string name = key.Scalar();
      const std::string child = Child(path, Printable(name));
      if (!forbidden.empty() && name == forbidden) {
        Fail(key.Mark(), child, Render(value), forbidden_rule);
      }
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        Fail(key.Mark(), child, "", "unknown key; allowed keys here: " + Join(allowed));
      }
      if (!seen.insert(name).second) {
        Fail(key.Mark(), child, "", "duplicate key; each key may appear once");
      }
      // An empty value has no useful mark of its own (yaml-cpp puts it on the next token).
      Record(child, value.IsNull() || value.Mark().is_null() ? key.Mark() : value.Mark());
    }
  }

  /// The value of `key` in the map `n`, undefined if absent.
  static YAML::Node Get(const YAML::Node& n, const std::string& key) { return n[key]; }

  YAML::Node Require(const YAML::Node& n, const std::string& path, const std::string& key) const {
    YAML::Node value = n[key];
    if (!value.IsDefined()) Fail(Child(path, key), "", "required key is missing");
    return value;
  }

  double Number(const YAML::Node& n, const std::string& path, Bound bound) const {
    static const std::regex kDecimal(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
    static const std::regex kNonFinite(R"([-+]?\.?(nan|inf|infinity))", std::regex::icase);
    if (!n.IsScalar()) Fail(path, Render(n), std::string("must be a number, not ") + KindOf(n));
    if (n.Tag() == "!") Fail(path, Render(n), "must be a number, not a quoted string");
    if (n.Tag() != "?") {
      Fail(path, Render(n),
           "must be a plain number; YAML tags such as " + n.Tag() + " are not supported");
    }
    const std::string& text = n.Scalar();
    if (std::regex_match(text, kNonFinite)) Fail(path, Printable(text), "must be finite");
    if (!std::regex_match(text, kDecimal)) Fail(path, Printable(text), "must be a number");
    // from_chars is locale-independent; it does not take a leading '+'.
    const char* begin = text.data() + (text.front() == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) {
      Fail(path, text, "is out of the range of a double (must be finite and representable)");
    }
    if (ec != std::errc() || ptr != end) Fail(path, text, "must be a number");
    if (!SatisfiesBound(value, bound)) Fail(path, text, BoundRule(value, bound));
    return value;
  }

  /// A list [x, y] of two numbers; each element's location is recorded.
  Vec2 Pair(const YAML::Node& n, const std::string& path, Bound bound, const std::string& form) {
    if (!n.IsSequence()) {
      Fail(path, Render(n), "must be a list " + form + " of 2 numbers, not " + KindOf(n));
    }
    if (n.size() != 2) {
      Fail(path, Render(n),
           "must be a list " + form + " of 2 numbers, not of " + std::to_string(n.size()));
    }
    Vec2 z;
    for (std::size_t i = 0; i < 2; ++i) {
      const YAML::Node element = n[i];
      Record(Item(path, i), element.Mark());
      z[static_cast<Eigen::Index>(i)] = Number(element, Item(path, i), bound);
    }
    return z;
  }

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

  std::string Text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, Render(n), std::string("must be a string, not ") + KindOf(n));
    return n.Scalar();
  }

  bool Bool(const YAML::Node& n, const std::string& path) const {
    if (n.IsScalar() && n.Tag() == "?") {
      const std::string& t = n.Scalar();
      if (t == "true" || t == "True" || t == "TRUE") return true;
      if (t == "false" || t == "False" || t == "FALSE") return false;
    }
    Fail(path, Render(n), "must be true or false");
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

  template <typename Fn>
  void ForEachItem(const YAML::Node& list, const std::string& path, const std::string& what,
                   Fn&& read) {
    if (!list.IsSequence()) {
      Fail(path, Render(list),
           "must be a list of " + what + " maps (use [] for none), not " + KindOf(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      Record(Item(path, i), item.Mark());
      read(item, Item(path, i));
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
    return e;
  }

  Shadower ReadShadower(const YAML::Node& n, const std::string& path, const Defaults& defaults,
                        const Scenario& s) {
    ExpectMap(n, path, kShadowerKeys, "a shadower");
    Shadower h;
    h.id = Text(Require(n, path, "id"), Child(path, "id"));
    h.focal_point = Point(Require(n, path, "focal_point"), Child(path, "focal_point"));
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
    h.initial_r = Number(Require(n, path, "r"), Child(path, "r"), Bound::kPositive);
    const Vec2 p = s.shadowees[static_cast<std::size_t>(h.chases)].initial_position;
    if (const YAML::Node v = Get(n, "theta"); v.IsDefined()) {
      h.initial_theta = Number(v, Child(path, "theta"), Bound::kAny);
    } else if (p != h.focal_point) {
      // Start on the CCL (MATH.md A): θ(0) is the bearing of the chased shadowee from f.
      // On the focal point the bearing is undefined; ValidateScenario rejects that (S = 0, (3)).
      h.initial_theta = std::atan2(p.y() - h.focal_point.y(), p.x() - h.focal_point.x());
    }
    h.gains = defaults.gains;
    if (const YAML::Node v = Get(n, "gains"); v.IsDefined()) {
      ReadGains(v, Child(path, "gains"), &h.gains, /*is_shadower=*/true, /*is_defaults=*/false);
    }
    ReadRobotCommon(n, path, defaults, &h.safety_radius, &h.max_speed);
    return h;
  }

  Obstacle ReadObstacle(const YAML::Node& n, const std::string& path) {
    ExpectMap(n, path, kObstacleKeys, "an obstacle");
    Obstacle o;
    o.id = Text(Require(n, path, "id"), Child(path, "id"));
    o.center = Point(Require(n, path, "center"), Child(path, "center"));
    o.radius = Number(Require(n, path, "radius"), Child(path, "radius"), Bound::kNonNegative);
    return o;
  }

  std::string file_;
  SourceMap* where_;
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
  if (path.empty()) throw ScenarioError({}, "", "", "no scenario file given (empty path)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError({path, 0, 0}, "", "", "is a directory, not a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError({path, 0, 0}, "", "",
                        std::string("cannot open the scenario file: ") + std::strerror(errno));
  }
  std::string text(kMaxScenarioFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError({path, 0, 0}, "", "", "cannot read the scenario file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioFileBytes) {
    throw ScenarioError({path, 0, 0}, "", "",
                        "is larger than 1 MiB; a scenario file is a few kB of YAML");
  }
  return LoadScenarioString(text, path);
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
