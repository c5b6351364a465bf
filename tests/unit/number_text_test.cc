// The number text of trace.csv: shortest round-trip decimal, parsed back bit-exactly, strict
// about what is a number.

#include "common/io/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace mocam::io {
namespace {

std::uint64_t Bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(NumberText, ShortestText) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(25.0), "25");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  EXPECT_EQ(FormatNumber(1e-300), "1e-300");
  EXPECT_EQ(FormatNumber(M_PI), "3.141592653589793");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
}

TEST(NumberText, RoundTripIsBitExact) {
  const double specials[] = {0.0,
                             -0.0,
                             5e-324,
                             2.2250738585072014e-308,
                             2.2250738585072009e-308,
                             1.7976931348623157e308,
                             1.0 / 3.0,
                             0.1 + 0.2,
                             -437.60400000000004,
                             std::numeric_limits<double>::infinity()};
  for (double v : specials) {
    double back = 0.0;
    ASSERT_TRUE(ParseNumber(FormatNumber(v), &back)) << FormatNumber(v);
    EXPECT_EQ(Bits(back), Bits(v)) << FormatNumber(v);
  }
  // Random bit patterns (fixed seed): every finite double must survive.
  std::mt19937_64 rng(20240611);
  for (int n = 0; n < 100000; ++n) {
    const std::uint64_t b = rng();
    double v = 0.0;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    double back = 0.0;
    ASSERT_TRUE(ParseNumber(FormatNumber(v), &back)) << FormatNumber(v);
    ASSERT_EQ(Bits(back), Bits(v)) << FormatNumber(v);
  }
}

TEST(NumberText, ParseIsStrict) {
  double v = 7.0;
  for (const char* bad : {"", " 1", "1 ", "1,5", "abc", "1e", "--1", "+1", "0x10", "1e400"}) {
    EXPECT_FALSE(ParseNumber(bad, &v)) << "'" << bad << "'";
    EXPECT_EQ(v, 7.0);
  }
  ASSERT_TRUE(ParseNumber("nan", &v));
  EXPECT_TRUE(std::isnan(v));
  ASSERT_TRUE(ParseNumber("-1.5e-3", &v));
  EXPECT_EQ(v, -1.5e-3);
}

}  // namespace
}  // namespace mocam::io
