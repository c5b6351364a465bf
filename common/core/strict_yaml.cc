#include "common/core/strict_yaml.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/core/scenario_loader.h"

namespace mocam::core {
namespace {

constexpr int kMaxRenderedDepth = 3;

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

}  // namespace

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

std::string Printable(const std::string& text) { return PrintableText(text); }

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

SourceLocation StrictYamlReader::At(const YAML::Mark& mark) const {
  if (mark.is_null()) return {file_, 0, 0};
  return {file_, mark.line + 1, mark.column + 1};  // yaml-cpp marks are 0-based
}

YAML::Mark StrictYamlReader::FirstLine() {
  YAML::Mark mark;  // line 0, column 0: reported as 1:1
  return mark;
}

[[noreturn]] void StrictYamlReader::Fail(const YAML::Mark& mark, const std::string& path,
                                         const std::string& value, const std::string& rule) const {
  throw ScenarioError(At(mark), path, value, rule);
}

[[noreturn]] void StrictYamlReader::Fail(const std::string& path, const std::string& value,
                                         const std::string& rule) const {
  throw ScenarioError(where_->Find(path), path, value, rule);
}

bool StrictYamlReader::CheckDocuments(const std::string& text) const {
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
           "the file holds more than one YAML document; it must hold exactly one (remove the "
           "extra '---')");
    }
    const std::string token = pos < text.size() ? Printable(text.substr(pos, 1)) : "";
    Fail(second, "", "", "not valid YAML: unexpected '" + token + "' where a value should start");
  }
  return !starts.marks.empty();
}

void StrictYamlReader::Record(const std::string& path, const YAML::Mark& mark) {
  const SourceLocation at = At(mark);
  if (at.line > 0) where_->Add(path, at.line, at.column);
}

void StrictYamlReader::ExpectMap(const YAML::Node& n, const std::string& path, const Keys& allowed,
                                 const std::string& what, const std::string& forbidden,
                                 const std::string& forbidden_rule) {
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

YAML::Node StrictYamlReader::Get(const YAML::Node& n, const std::string& key) { return n[key]; }

YAML::Node StrictYamlReader::Require(const YAML::Node& n, const std::string& path,
                                     const std::string& key) const {
  YAML::Node value = n[key];
  if (!value.IsDefined()) Fail(Child(path, key), "", "required key is missing");
  return value;
}

double StrictYamlReader::Number(const YAML::Node& n, const std::string& path, Bound bound) const {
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

Vec2 StrictYamlReader::Pair(const YAML::Node& n, const std::string& path, Bound bound,
                            const std::string& form) {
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

std::string StrictYamlReader::Text(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) Fail(path, Render(n), std::string("must be a string, not ") + KindOf(n));
  return n.Scalar();
}

bool StrictYamlReader::Bool(const YAML::Node& n, const std::string& path) const {
  if (n.IsScalar() && n.Tag() == "?") {
    const std::string& t = n.Scalar();
    if (t == "true" || t == "True" || t == "TRUE") return true;
    if (t == "false" || t == "False" || t == "FALSE") return false;
  }
  Fail(path, Render(n), "must be true or false");
}

YAML::Node StrictYamlReader::LoadDocument(const std::string& text,
                                          const std::string& expected) const {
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
  if (!has_document) Fail(FirstLine(), "", "", "the file is empty: expected " + expected);
  if (root.IsNull()) {
    Fail(root.Mark(), "", "", "the document is empty (null): expected " + expected);
  }
  return root;
}

std::string ReadConfigFile(const std::string& path, const std::string& kind) {
  if (path.empty()) throw ScenarioError({}, "", "", "no " + kind + " file given (empty path)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError({path, 0, 0}, "", "", "is a directory, not a " + kind + " file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError({path, 0, 0}, "", "",
                        "cannot open the " + kind + " file: " + std::strerror(errno));
  }
  std::string text(kMaxScenarioFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError({path, 0, 0}, "", "", "cannot read the " + kind + " file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioFileBytes) {
    throw ScenarioError({path, 0, 0}, "", "",
                        "is larger than 1 MiB; a " + kind + " file is a few kB of YAML");
  }
  return text;
}

}  // namespace mocam::core
