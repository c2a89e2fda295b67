// Hosono's FT and the fixed Talbot method against the known pairs of docs/design.md §8, each at 60
// time points, with the error bound of each pair asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/talbot.hpp"

namespace {

using flexteach::laplace::Complex;
using flexteach::laplace::hosonoInvert;
using flexteach::laplace::HosonoOptions;
using flexteach::laplace::talbotInvert;
using flexteach::laplace::TalbotOptions;
using flexteach::laplace::Transform;
constexpr double kPi = std::numbers::pi;

struct Pair {
  std::string name;
  Transform F;
  std::function<double(double)> f;
};

double pos(double x) { return x > 0 ? x : 0.0; }

// The smooth set: analytic time functions (t > 0), transforms without delays.
std::vector<Pair> smoothPairs() {
  return {
      {"1/s", [](Complex s) { return 1.0 / s; }, [](double) { return 1.0; }},
      {"1/s^2", [](Complex s) { return 1.0 / (s * s); }, [](double t) { return t; }},
      {"1/(s+1)", [](Complex s) { return 1.0 / (s + 1.0); }, [](double t) { return std::exp(-t); }},
      {"w/(s^2+w^2)", [](Complex s) { return 3.0 / (s * s + 9.0); },
       [](double t) { return std::sin(3.0 * t); }},
      {"1/sqrt(s)", [](Complex s) { return 1.0 / std::sqrt(s); },
       [](double t) { return 1.0 / std::sqrt(kPi * t); }},
      {"exp(-sqrt(s))", [](Complex s) { return std::exp(-std::sqrt(s)); },
       [](double t) { return std::exp(-0.25 / t) / (2.0 * std::sqrt(kPi * t * t * t)); }},
  };
}

// The delayed and kinked set.
std::vector<Pair> kinkedPairs() {
  return {
      {"exp(-s)/s^2", [](Complex s) { return std::exp(-s) / (s * s); },
       [](double t) { return pos(t - 1.0); }},
      {"bang-bang",
       [](Complex s) {
         const Complex e = std::exp(-0.5 * s);
         return e * (1.0 - e) * (1.0 - e) / (0.25 * s * s * s);
       },
       [](double t) {
         return 2 * pos(t - 0.5) * pos(t - 0.5) - 4 * pos(t - 1) * pos(t - 1) +
                2 * pos(t - 1.5) * pos(t - 1.5);
       }},
  };
}

// 60 points in [0.05, 4.5], none on the kinks 0.5, 1, 1.5 (the step is 0.0754…).
std::vector<double> pairTimes() {
  std::vector<double> t(60);
  for (int i = 0; i < 60; ++i) t[static_cast<std::size_t>(i)] = 0.05 + 4.45 * i / 59.0;
  return t;
}

TEST(HosonoKnownPairs, SmoothSetMeetsTheDiscretisationAndRoundOffBound) {
  // Theory (hosono.hpp): |error| <= e^(−2a)|f(3t)| + round-off ~1e−10; asserted as
  // 2e^(−2a)|f(3t)| + 2e−10 at the defaults a = 12, k = 20, m = 15.
  const auto t = pairTimes();
  for (const Pair& p : smoothPairs()) {
    auto r = hosonoInvert(p.F, t);
    ASSERT_TRUE(r) << r.error().message;
    double worst = 0.0;
    for (const auto& pt : r->points) {
      const double err = std::abs(pt.f - p.f(pt.t));
      const double bound = 2.0 * std::exp(-24.0) * std::abs(p.f(3.0 * pt.t)) + 2e-10;
      EXPECT_LE(err, bound) << p.name << " t=" << pt.t;
      worst = std::max(worst, err);
    }
    RecordProperty(p.name, std::to_string(worst));
  }
}

// The estimate bounds the error within a factor 2 (the round-off part is statistical).
TEST(HosonoKnownPairs, ErrorEstimateBracketsTheActualErrorOnTheSmoothSet) {
  const auto t = pairTimes();
  for (const Pair& p : smoothPairs()) {
    auto r = hosonoInvert(p.F, t);
    ASSERT_TRUE(r);
    for (const auto& pt : r->points) {
      const double err = std::abs(pt.f - p.f(pt.t));
      EXPECT_LE(err, 2.0 * pt.error_estimate) << p.name << " t=" << pt.t;
      // Not vacuous: the estimate stays within the documented accuracy, and the discretisation
      // estimate is −e^(−2a) f(3t) to its own accuracy.
      EXPECT_LE(pt.error_estimate, 2.0 * std::exp(-24.0) * std::abs(p.f(3 * pt.t)) + 1e-8)
          << p.name;
      EXPECT_NEAR(pt.discretisation_error, -std::exp(-24.0) * p.f(3.0 * pt.t), 1e-14) << p.name;
    }
  }
}

TEST(HosonoKnownPairs, CorrectedValueRemovesTheDiscretisationError) {
  // f + e^(−2a) f(3t) is a corrected value: with a = 6 the raw error is e^(−12) f(3t) ≈ 6e−6·3t
  // for 1/s², the corrected one is e^(−24)·5t.
  const auto t = pairTimes();
  HosonoOptions o;
  o.a = 6.0;
  auto r = hosonoInvert([](Complex s) { return 1.0 / (s * s); }, t, o);
  ASSERT_TRUE(r);
  for (const auto& pt : r->points) {
    EXPECT_NEAR(pt.f, pt.t - std::exp(-12.0) * 3.0 * pt.t, 1e-9 * pt.t);
    EXPECT_NEAR(pt.f - pt.discretisation_error, pt.t, 1e-9 * pt.t);
  }
}

TEST(HosonoKnownPairs, KinkedSetConvergesAlgebraicallyAndAdaptivelyToItsRate) {
  // Delays and kinks: the default k = 20 reaches ~1e−4…1e−6 only; the adaptive mode reaches
  // the 1e−7 level with k in the thousands (docs/design.md §8).
  const auto t = pairTimes();
  for (const Pair& p : kinkedPairs()) {
    auto fixed = hosonoInvert(p.F, t);
    ASSERT_TRUE(fixed);
    double worst_fixed = 0.0;
    for (const auto& pt : fixed->points) {
      worst_fixed = std::max(worst_fixed, std::abs(pt.f - p.f(pt.t)));
    }
    // Rates (hosono.hpp): a jump of f' (e^(−s)/s²) ≈ k^−1.7, of f'' (bang-bang) ≈ k^−3.
    const bool first_derivative_jump = p.name == "exp(-s)/s^2";
    EXPECT_LT(worst_fixed, first_derivative_jump ? 3e-3 : 5e-4) << p.name;
    HosonoOptions o;
    o.adaptive = true;
    o.tolerance = 1e-9;
    o.k_max = 8192;
    auto r = hosonoInvert(p.F, t, o);
    ASSERT_TRUE(r) << r.error().message;
    double worst = 0.0;
    for (const auto& pt : r->points) worst = std::max(worst, std::abs(pt.f - p.f(pt.t)));
    EXPECT_LT(worst, first_derivative_jump ? 2e-7 : 1e-8) << p.name;
    EXPECT_LT(worst, 1e-3 * worst_fixed) << p.name;
    // The estimate is not a bound here: near a kink the truncation estimate reads 2–4 times low.
    EXPECT_GT(r->k_reached, 20) << p.name;
  }
}

TEST(TalbotKnownPairs, SmoothSetToTenDigits) {
  const auto t = pairTimes();
  for (const Pair& p : smoothPairs()) {
    auto r = talbotInvert(p.F, t);
    ASSERT_TRUE(r) << r.error().message;
    for (const auto& pt : r->points) {
      if (p.name == "w/(s^2+w^2)" && 3.0 * pt.t > 24.0 / 3.0) continue;  // t·|Im p| <= M/3
      const double f = p.f(pt.t);
      EXPECT_NEAR(pt.f, f, 1e-9 * std::max(1.0, std::abs(f))) << p.name << " t=" << pt.t;
    }
  }
}

TEST(HosonoKnownPairs, EulerWeightsFollowTheRecursion) {
  const auto w = flexteach::laplace::eulerWeights(2);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], 7.0);
  EXPECT_EQ(w[1], 4.0);
  EXPECT_EQ(w[2], 1.0);
  const auto w15 = flexteach::laplace::eulerWeights(15);
  EXPECT_EQ(w15[0], std::ldexp(1.0, 16) - 1.0);  // A_{m,0} = 2^(m+1) − 1
}

}  // namespace
