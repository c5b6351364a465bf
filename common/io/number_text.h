#pragma once

/// @file
/// Decimal text of doubles that reads back bit-exactly: what trace.csv is written with, so that
/// runs can be compared from their files to far below 1e-9.

#include <string>
#include <string_view>

namespace mocam::io {

/// Appends the shortest decimal text of `value` that parses back to exactly `value`
/// (std::to_chars, e.g. "0.1", "25", "-1.5e-300", "-0"); non-finite values as "inf", "-inf",
/// "nan".
void AppendNumber(double value, std::string* out);

/// As AppendNumber, returned as a string.
std::string FormatNumber(double value);

/// Parses the whole of `text` as a double (the inverse of AppendNumber; also "inf", "nan").
/// Returns false, leaving `value` unchanged, if `text` is empty or is not entirely a number.
bool ParseNumber(std::string_view text, double* value);

}  // namespace mocam::io
