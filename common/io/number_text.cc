#include "common/io/number_text.h"

#include <array>
#include <charconv>
#include <system_error>

namespace mocam::io {

void AppendNumber(double value, std::string* out) {
  // 24 characters hold the longest shortest-round-trip double ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const std::to_chars_result r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out->append(buffer.data(), r.ptr);
}

std::string FormatNumber(double value) {
  std::string text;
  AppendNumber(value, &text);
  return text;
}

bool ParseNumber(std::string_view text, double* value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  double parsed = 0.0;
  const std::from_chars_result r = std::from_chars(first, last, parsed);
  if (r.ec != std::errc() || r.ptr != last) return false;
  *value = parsed;
  return true;
}

}  // namespace mocam::io
