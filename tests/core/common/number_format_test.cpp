// The number formatting of common/validate.hpp: appendRoundTrip (the shortest text that strtod
// reads back to the same double), roundSignificant and roundToUncertainty (what the GUI applies
// from a fit or a study: the digits that are known, not 10 digits of noise). The references are
// written by hand from the decimal expansions (0.00025 is 2.50000000000000005e-4 as a double; %.17g
// prints it with noise digits).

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
  EXPECT_EQ(roundTrip(0.0005), "0.0005");  // plain, though "5e-04" is shorter
  EXPECT_EQ(roundTrip(1e20), "1e+20");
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

TEST(RoundSignificant, IsTheDoubleOfTheRoundedDecimal) {
  EXPECT_EQ(roundSignificant(304.9886909, 4), 305.0);
  EXPECT_EQ(roundSignificant(304.9886909, 3), 305.0);
  EXPECT_EQ(roundSignificant(304.9886909, 5), std::strtod("304.99", nullptr));
  EXPECT_EQ(roundSignificant(1.816518004e-5, 4), std::strtod("1.817e-5", nullptr));
  EXPECT_EQ(roundSignificant(-0.0123449, 3), std::strtod("-0.0123", nullptr));
  EXPECT_EQ(roundSignificant(0.1 + 0.2, 17), 0.1 + 0.2);
  EXPECT_EQ(roundSignificant(0.0, 3), 0.0);
  EXPECT_TRUE(std::isnan(roundSignificant(std::nan(""), 3)));
  EXPECT_EQ(roundSignificant(std::numeric_limits<double>::infinity(), 3),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(roundSignificant(123.456, 0), 100.0);  // clamped to 1 digit
}

TEST(RoundSignificant, TowardZeroNeverGrowsTheMagnitude) {
  using R = Rounding;
  EXPECT_EQ(roundSignificant(304.9886909, 4, R::kTowardZero), std::strtod("304.9", nullptr));
  EXPECT_EQ(roundSignificant(-304.9886909, 4, R::kTowardZero), std::strtod("-304.9", nullptr));
  EXPECT_EQ(roundSignificant(999.96, 4, R::kTowardZero), std::strtod("999.9", nullptr));
  EXPECT_EQ(roundSignificant(305.0, 4, R::kTowardZero), 305.0);
  EXPECT_EQ(roundSignificant(1.00004, 4, R::kTowardZero), 1.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-10.0, 10.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::pow(10.0, exponent(rng));
    const int digits = 1 + i % 6;
    const double r = roundSignificant(v, digits, R::kTowardZero);
    ASSERT_LE(r, v) << v;
    ASSERT_GT(r, v * (1.0 - 2.0 * std::pow(10.0, 1 - digits))) << v << " " << digits;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, r);
    ASSERT_EQ(std::strtod(buf, nullptr), r) << v;  // r has `digits` significant digits
  }
}

TEST(RoundToUncertainty, KeepsTheDigitsTheStandardErrorAllows) {
  // se 3.1e-4: its tenth is in the 1e-5 decade.
  EXPECT_EQ(roundToUncertainty(0.600124, 0.00031), std::strtod("0.60012", nullptr));
  EXPECT_EQ(roundToUncertainty(1.70474e-5, 1.77e-8), std::strtod("1.7047e-5", nullptr));
  EXPECT_EQ(roundToUncertainty(42.312937, 0.0083), std::strtod("42.3129", nullptr));
  EXPECT_EQ(roundToUncertainty(2.0e-6, 3.0e-5), std::strtod("2e-6", nullptr));  // se > value
  EXPECT_EQ(roundToUncertainty(1.234567891, std::nan("")), std::strtod("1.23457", nullptr));
  EXPECT_EQ(roundToUncertainty(1.234567891, 0.0), std::strtod("1.23457", nullptr));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-12.0, 6.0), ratio(-8.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * (i % 2 ? 1.0 : -1.0);
    const double se = std::abs(v) * std::pow(10.0, ratio(rng));
    const double r = roundToUncertainty(v, se);
    ASSERT_LE(std::abs(r - v), se / 20.0 * (1.0 + 1e-12)) << v << " ± " << se;
  }
}

}  // namespace
}  // namespace flexteach
