#pragma once

/// @file
/// The one exception type for bad user input: a scenario file, a scenario value, a command-line
/// value. Thrown at load and configuration time only, never inside the control loop.

#include <stdexcept>
#include <string>

namespace mocam::core {

/// Where a bad value sits in its file. Line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A rejected input. what() reads
///   "FILE:LINE:COLUMN: KEY.PATH = VALUE: RULE"
/// with the parts that are unknown left out.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, std::string key_path, std::string value, std::string rule);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string value_;
  std::string rule_;
};

}  // namespace mocam::core
