#pragma once

/// @file
/// The exception type of the output library: a file that cannot be created, written or read, or
/// a trace file that is malformed.

#include <stdexcept>
#include <string>

namespace mocam::io {

/// A failed file operation or a malformed input file. what() names the file and, for a
/// malformed file, the line.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mocam::io
