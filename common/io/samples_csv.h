#pragma once

/// @file
/// samples.csv of a real-time recording: every state sample the recorder admitted, as it came,
/// one row per sample (docs/OUTPUTS.md). trace.csv holds rows at common instants interpolated
/// from these; this file is the raw record, and the sequence numbers of each source
/// (robot, incarnation) show whether any sample was lost: they are consecutive when none was.
///
/// Columns: robot,incarnation,sequence,step,t,x,y,vx,vy,ux,uy,r,theta — the RobotState fields
/// (idl/mocam.idl; r and θ are 0 for a shadowee), numbers as in trace.csv (shortest text that
/// reads back bit for bit).

#include <cstdint>
#include <fstream>
#include <string>

#include "common/core/scenario.h"

namespace mocam::io {

inline constexpr const char* kSamplesFileName = "samples.csv";

struct SampleRow {
  std::string robot;
  std::uint64_t incarnation = 0;
  std::uint64_t sequence = 0;
  std::uint64_t step = 0;
  double t = 0.0;             ///< scenario time, s
  core::Vec2 position{0, 0};  ///< m, world
  core::Vec2 velocity{0, 0};  ///< m/s, world
  core::Vec2 input{0, 0};     ///< u of (6), m/s
  double r = 0.0;             ///< shadower: r_j, m
  double theta = 0.0;         ///< shadower: θ_j, rad
};

class SamplesCsvWriter {
 public:
  /// Creates (or truncates) the file and writes the header; throws IoError if it cannot.
  explicit SamplesCsvWriter(const std::string& path);
  SamplesCsvWriter(const SamplesCsvWriter&) = delete;
  SamplesCsvWriter& operator=(const SamplesCsvWriter&) = delete;

  /// Throws IoError when the stream fails.
  void Append(const SampleRow& row);
  /// Throws IoError when the stream has failed.
  void Flush();
  std::size_t rows_written() const { return rows_written_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::string line_;
  std::size_t rows_written_ = 0;
};

}  // namespace mocam::io
