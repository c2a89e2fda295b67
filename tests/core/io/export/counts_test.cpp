// Integer bookkeeping: rounding with carried remainder, INT32 limits, CiA 402 cycle encoding,
// Galil segment timing.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "flexteach/io/export/counts.hpp"

namespace flexteach::io::exporting {
namespace {

TEST(RoundCounts, IncrementsSumExactlyToTheFinalCountForRandomSignals) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> scale(0.1, 5e4);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Index n = 2 + static_cast<Eigen::Index>(rng() % 3000);
    const double s = scale(rng);
    Eigen::VectorXd x(n);
    x[0] = s * g(rng);
    for (Eigen::Index k = 1; k < n; ++k) x[k] = x[k - 1] + s * 1e-2 * g(rng);
    for (bool relative : {false, true}) {
      auto c = roundCounts(x, relative, 0.001);
      ASSERT_TRUE(c) << c.error().message;
      const std::int64_t sum =
          std::accumulate(c->increments.begin(), c->increments.end(), std::int64_t{0});
      EXPECT_EQ(c->positions.front() + sum, c->finalCount());
      const double ref = relative ? x[0] : 0.0;
      EXPECT_EQ(c->finalCount(), std::llround(x[n - 1] - ref));
      // The carry: every position stays within half a count of the exact value (no drift).
      for (Eigen::Index k = 0; k < n; ++k) {
        ASSERT_LE(std::abs(x[k] - ref - c->positions[static_cast<std::size_t>(k)]), 0.5);
      }
      EXPECT_LE(c->max_remainder, 0.5);
    }
  }
}

TEST(RoundCounts, ManySmallStepsDoNotDrift) {
  // 0.3 count per cycle for 100000 cycles: naive per-increment rounding would give 0.
  const Eigen::Index n = 100001;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x[k] = 0.3 * static_cast<double>(k);
  auto c = roundCounts(x, true, 0.001);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->finalCount(), 30000);
  EXPECT_EQ(std::accumulate(c->increments.begin(), c->increments.end(), std::int64_t{0}), 30000);
  EXPECT_EQ(c->peak_increment, 1);
}

TEST(RoundCounts, HalfAwayFromZeroSoThatInvertingNegatesExactly) {
  Eigen::VectorXd x(5);
  x << 0.5, 1.5, -2.5, 2.4999, 7.0;
  auto a = roundCounts(x, false, 1.0);
  auto b = roundCounts(-x, false, 1.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->positions, (std::vector<std::int32_t>{1, 2, -3, 2, 7}));
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(a->positions[k], -b->positions[k]);
}

TEST(RoundCounts, Int32OverflowIsRejectedNamingTheSample) {
  Eigen::VectorXd x(3);
  x << 0.0, 2147483647.0, 2147483648.0;
  auto c = roundCounts(x, false, 0.001);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(c.error().message.find("sample 2 (t = 0.002 s)"), std::string::npos)
      << c.error().message;
  EXPECT_NE(c.error().message.find("INT32"), std::string::npos);
  x[2] = -2147483648.0;  // INT32_MIN itself fits
  EXPECT_TRUE(roundCounts(x, false, 0.001));
  x[1] = std::nan("");
  EXPECT_FALSE(roundCounts(x, false, 0.001));
}

TEST(CiaCycle, MantissaExponentRoundTrips) {
  struct Case {
    double cycle;
    int mantissa, exponent;
  };
  for (const Case& c :
       {Case{0.001, 1, -3}, Case{0.00025, 25, -5}, Case{0.000125, 125, -6}, Case{0.002, 2, -3},
        Case{0.0005, 5, -4}, Case{0.00005, 5, -5}, Case{0.0002, 2, -4}, Case{0.1, 1, -1},
        Case{2.0, 2, 0}, Case{0.000031, 31, -6}}) {
    auto e = encodeCiaCycle(c.cycle);
    ASSERT_TRUE(e) << c.cycle << ": " << e.error().message;
    EXPECT_EQ(e->mantissa, c.mantissa) << c.cycle;
    EXPECT_EQ(e->exponent, c.exponent) << c.cycle;
    EXPECT_NEAR(e->seconds(), c.cycle, 1e-15 * c.cycle);
  }
  // Every encodable pair decodes and re-encodes to the same cycle.
  for (int e = -9; e <= 0; ++e) {
    for (int m = 1; m <= 255; ++m) {
      const double s = CiaCycle{m, e}.seconds();
      auto back = encodeCiaCycle(s);
      ASSERT_TRUE(back) << m << "e" << e;
      EXPECT_NEAR(back->seconds(), s, 1e-15 * s);
      auto forced = encodeCiaCycle(s, e);
      ASSERT_TRUE(forced) << m << "e" << e;
      EXPECT_EQ(forced->mantissa, m);
      EXPECT_EQ(forced->exponent, e);
    }
  }
}

TEST(CiaCycle, CyclesWithoutAnEncodingAreRejected) {
  auto e = encodeCiaCycle(62.5e-6);  // needs mantissa 625
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("0x60C2:01"), std::string::npos) << e.error().message;
  EXPECT_NE(e.error().message.find("nearest"), std::string::npos) << e.error().message;
  EXPECT_FALSE(encodeCiaCycle(0.00025, -3));  // 0.25 × 10^-3 is not an integer mantissa
  EXPECT_TRUE(encodeCiaCycle(0.00025, -6));   // 250 × 10^-6
  EXPECT_FALSE(encodeCiaCycle(0.0));
  EXPECT_FALSE(encodeCiaCycle(-0.001));
  EXPECT_FALSE(encodeCiaCycle(1.0 / 3.0));
}

TEST(GalilTiming, ChoosesDtFromTAndTm) {
  auto a = chooseGalilTiming(0.002, std::nullopt, 1000.0);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->dt, 1);
  EXPECT_FALSE(a->resampled);
  auto b = chooseGalilTiming(0.00025, std::nullopt, 125.0);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->dt, 1);
  EXPECT_DOUBLE_EQ(b->segment_time, 0.00025);
  auto c = chooseGalilTiming(0.00025, std::nullopt, 1000.0);  // T below 2·TM: resampled
  ASSERT_TRUE(c);
  EXPECT_EQ(c->dt, 1);
  EXPECT_TRUE(c->resampled);
  auto d = chooseGalilTiming(0.00025, 0.016, 1000.0);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->dt, 4);
  auto bad = chooseGalilTiming(0.00025, 0.003, 1000.0);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("allowed 0.002, 0.004"), std::string::npos)
      << bad.error().message;
  EXPECT_FALSE(chooseGalilTiming(1.0, std::nullopt, 1000.0));  // longer than 256·TM
}

}  // namespace
}  // namespace flexteach::io::exporting
