#include "common/core/scenario_error.h"

#include <sstream>

namespace mocam::core {
namespace {

std::string Format(const SourceLocation& where, const std::string& key_path,
                   const std::string& value, const std::string& rule) {
  std::ostringstream out;
  if (!where.file.empty()) out << where.file;
  if (where.line > 0) out << ":" << where.line << ":" << where.column;
  if (!where.file.empty() || where.line > 0) out << ": ";
  if (!key_path.empty()) {
    out << key_path;
    if (!value.empty()) out << " = " << value;
    out << ": ";
  }
  out << rule;
  return out.str();
}

}  // namespace

ScenarioError::ScenarioError(SourceLocation where, std::string key_path, std::string value,
                             std::string rule)
    : std::runtime_error(Format(where, key_path, value, rule)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

}  // namespace mocam::core
