// samples.csv: one row per admitted sample, the header of docs/OUTPUTS.md, numbers that read
// back bit for bit.

#include "common/io/samples_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/io/io_error.h"
#include "common/io/number_text.h"

namespace mocam::io {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(SamplesCsv, WritesOneExactRowPerSample) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "mocam_samples_csv_test.csv").string();
  {
    SamplesCsvWriter w(path);
    w.Append({"prey",
              12345678901234567890ull,
              1,
              0,
              0.1,
              {25.0, -1.9993279999999998},
              {0.5, 1e-300},
              {0.5, -0.0},
              0.0,
              0.0});
    w.Append({"hunter", 7, 2, 3, 0.30000000000000004, {1, 2}, {3, 4}, {5, 6}, 10.0 / 3.0, -3.1});
    EXPECT_EQ(w.rows_written(), 2u);
    w.Flush();
  }
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "robot,incarnation,sequence,step,t,x,y,vx,vy,ux,uy,r,theta");
  ASSERT_TRUE(std::getline(in, line));
  std::vector<std::string> c = Split(line);
  ASSERT_EQ(c.size(), 13u);
  EXPECT_EQ(c[0], "prey");
  EXPECT_EQ(c[1], "12345678901234567890");
  EXPECT_EQ(c[2], "1");
  double v = 0;
  ASSERT_TRUE(ParseNumber(c[6], &v));
  EXPECT_EQ(v, -1.9993279999999998);
  ASSERT_TRUE(ParseNumber(c[8], &v));
  EXPECT_EQ(v, 1e-300);
  EXPECT_EQ(c[10], "-0");
  ASSERT_TRUE(std::getline(in, line));
  c = Split(line);
  ASSERT_EQ(c.size(), 13u);
  ASSERT_TRUE(ParseNumber(c[4], &v));
  EXPECT_EQ(v, 0.30000000000000004);
  ASSERT_TRUE(ParseNumber(c[11], &v));
  EXPECT_EQ(v, 10.0 / 3.0);
  EXPECT_FALSE(std::getline(in, line));
  std::filesystem::remove(path);
}

TEST(SamplesCsv, AnUnwritablePathIsAnIoError) {
  EXPECT_THROW(SamplesCsvWriter("/nonexistent-dir/samples.csv"), IoError);
}

}  // namespace
}  // namespace mocam::io
