// appendRoundTrip (common/validate.hpp): the shortest text that strtod reads back to the same
// double. The references are written by hand from the decimal
// expansions (0.00025 is 2.50000000000000005e-4 as a double; %.17g prints it with noise digits).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach {
namespace {

std::string roundTrip(double x) {
  std::string s;
  appendRoundTrip(s, x);
  return s;
}

TEST(RoundTripNumber, ShortestDecimalOfCommonValues) {
  EXPECT_EQ(roundTrip(0.00025), "0.00025");
  EXPECT_EQ(roundTrip(3 * 0.00025), "0.00075");
  EXPECT_EQ(roundTrip(0.1 + 0.2), "0.30000000000000004");  // not 0.3: that is another double
  EXPECT_EQ(roundTrip(130.0), "130");
  EXPECT_EQ(roundTrip(-2.0), "-2");
  EXPECT_EQ(roundTrip(0.0), "0");
  EXPECT_EQ(roundTrip(-0.0), "-0");
  EXPECT_EQ(roundTrip(1.5e-5), "1.5e-05");
  EXPECT_EQ(roundTrip(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(roundTrip(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(roundTrip(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(RoundTripNumber, EveryDoubleReadsBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t b = bits(rng);
    double x = 0.0;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = roundTrip(x);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    ASSERT_LE(s.size(), 24u) << s;
    ++checked;
  }
  EXPECT_GT(checked, 99000);
  for (double x : {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()}) {
    EXPECT_EQ(std::strtod(roundTrip(x).c_str(), nullptr), x);
  }
}

}  // namespace
}  // namespace flexteach
