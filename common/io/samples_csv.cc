#include "common/io/samples_csv.h"

#include "common/io/io_error.h"
#include "common/io/number_text.h"

namespace mocam::io {

SamplesCsvWriter::SamplesCsvWriter(const std::string& path)
    : path_(path), out_(path, std::ios::out | std::ios::trunc | std::ios::binary) {
  if (!out_.is_open()) throw IoError(path + ": cannot create the samples file");
  out_ << "robot,incarnation,sequence,step,t,x,y,vx,vy,ux,uy,r,theta\n";
}

void SamplesCsvWriter::Append(const SampleRow& row) {
  line_ = row.robot;
  for (const std::uint64_t n : {row.incarnation, row.sequence, row.step}) {
    line_ += ',';
    line_ += std::to_string(n);
  }
  for (const double v : {row.t, row.position.x(), row.position.y(), row.velocity.x(),
                         row.velocity.y(), row.input.x(), row.input.y(), row.r, row.theta}) {
    line_ += ',';
    AppendNumber(v, &line_);
  }
  line_ += '\n';
  out_ << line_;
  if (!out_) throw IoError(path_ + ": write failed");
  ++rows_written_;
}

void SamplesCsvWriter::Flush() {
  out_.flush();
  if (!out_) throw IoError(path_ + ": write failed");
}

}  // namespace mocam::io
