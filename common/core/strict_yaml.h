#pragma once

/// @file
/// Strict reading of a YAML document, independent of what it describes: exactly one document,
/// maps with known, distinct plain-string keys, numbers that are plain finite decimals within a
/// bound, booleans spelled true/false, and every error a ScenarioError naming the file, line,
/// column, key path, value and rule. Every value's location is recorded in a SourceMap so that
/// later checks (the scenario's validation) can point at it. The scenario schema on top of it:
/// scenario_loader.cc.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/core/scenario_error.h"
#include "common/core/scenario_validation.h"

namespace mocam::core {

using Keys = std::vector<std::string>;

/// "a, b, c".
std::string Join(const Keys& keys);
/// The key path of `key` in the map at `path` ("a.b").
std::string Child(const std::string& path, const std::string& key);
/// The key path of item `i` of the list at `path` ("a[2]").
std::string Item(const std::string& path, std::size_t i);
/// Text from the file as it may appear in a message: non-printable bytes and invalid UTF-8
/// escaped as \xNN, cut after kMaxQuotedChars characters with "…" (PrintableText).
std::string Printable(const std::string& text);
/// A node as a short one-line text for messages: the scalar as written (escaped by
/// PrintableText), lists and maps in flow style, cut after kMaxQuotedChars characters with "…".
std::string Render(const YAML::Node& n);
/// "a map", "a list", "a quoted string", ... for messages.
const char* KindOf(const YAML::Node& n);

/// The text of the `kind` file ("scenario", "fleet") at `path`, at most kMaxScenarioFileBytes;
/// throws ScenarioError naming the path for an empty path, a directory, a file that cannot be
/// opened or read, or one that is larger.
std::string ReadConfigFile(const std::string& path, const std::string& kind);

/// Reads the nodes of one file strictly; each reader throws ScenarioError on the first fault.
class StrictYamlReader {
 public:
  /// `file` names the source in messages; `where` receives the location of every value read.
  StrictYamlReader(const std::string& file, SourceMap* where) : file_(file), where_(where) {}

  /// The file position of a yaml-cpp mark (1-based; line 0 when the mark is null).
  SourceLocation At(const YAML::Mark& mark) const;

  /// Line 1, column 1.
  static YAML::Mark FirstLine();

  /// Throws ScenarioError at `mark`.
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path, const std::string& value,
                         const std::string& rule) const;

  /// Fails at the recorded location of `path` (or of its nearest enclosing key).
  [[noreturn]] void Fail(const std::string& path, const std::string& value,
                         const std::string& rule) const;

  /// Walks the documents of `text` with yaml-cpp's event parser, fails unless there is at most one,
  /// and returns whether there is one. yaml-cpp 0.7 stalls on a stray token such as ',' where a
  /// node should start: it reports a null document again and again without consuming the token, so
  /// YAML::LoadAll never returns (jbeder/yaml-cpp#1040, fixed upstream in 2024). Hence at most two
  /// documents are read, and a second one that does not start with '---' or a directive is that
  /// stall, i.e. a syntax error.
  bool CheckDocuments(const std::string& text) const;

  /// The one document of `text` (CheckDocuments, then YAML::Load), failing on a YAML error, an
  /// empty file or a null document; `expected` completes the message ("a map with at least the
  /// key robots").
  YAML::Node LoadDocument(const std::string& text, const std::string& expected) const;

  /// Records that the value at `path` is at `mark`.
  void Record(const std::string& path, const YAML::Mark& mark);

  /// `n` must be a map whose keys are distinct plain strings out of `allowed`; records the
  /// location of every value. `forbidden`/`forbidden_rule`: a key that is known elsewhere and gets
  /// its own message here.
  void ExpectMap(const YAML::Node& n, const std::string& path, const Keys& allowed,
                 const std::string& what, const std::string& forbidden = "",
                 const std::string& forbidden_rule = "");

  /// The value of `key` in the map `n`, undefined if absent.
  static YAML::Node Get(const YAML::Node& n, const std::string& key);

  /// The value of the required `key` of the map `n` at `path`.
  YAML::Node Require(const YAML::Node& n, const std::string& path, const std::string& key) const;

  /// A plain, finite decimal number within `bound` (not quoted, not tagged, not nan/inf).
  double Number(const YAML::Node& n, const std::string& path, Bound bound) const;

  /// A list [x, y] of two numbers; each element's location is recorded.
  Vec2 Pair(const YAML::Node& n, const std::string& path, Bound bound, const std::string& form);

  /// A scalar as text.
  std::string Text(const YAML::Node& n, const std::string& path) const;

  /// true/True/TRUE or false/False/FALSE, unquoted.
  bool Bool(const YAML::Node& n, const std::string& path) const;

  /// Calls `read(item, path)` for every item of the list `list` (of `what` maps), recording
  /// each item's location.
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

 private:
  std::string file_;
  SourceMap* where_;
};

}  // namespace mocam::core
