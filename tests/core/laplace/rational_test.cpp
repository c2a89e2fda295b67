// Random stable rational functions against their partial-fraction inverse (computed here from
// the chosen poles and residues, independently of the library), principal-part removal,
// the adaptive cap, threads and bad input.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <vector>

#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/principal_parts.hpp"
#include "flexteach/laplace/rational.hpp"
#include "flexteach/laplace/talbot.hpp"

namespace {

using namespace flexteach::laplace;
using flexteach::ErrorCode;
using CPoly = std::vector<Complex>;  // highest power first

CPoly mul(const CPoly& a, const CPoly& b) {
  CPoly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

// A random strictly proper real rational function with simple, distinct, stable poles.
struct Random {
  std::vector<Complex> poles, residues;
  RationalParams params;
  double f(double t) const {
    Complex s = 0.0;
    for (std::size_t i = 0; i < poles.size(); ++i) s += residues[i] * std::exp(poles[i] * t);
    return s.real();
  }
};

Random makeRandom(std::mt19937& gen) {
  std::uniform_real_distribution<double> re(-3.0, -0.2), im(0.3, 4.0), r(-2.0, 2.0);
  Random x;
  const int n_real = std::uniform_int_distribution<int>(1, 3)(gen);
  const int n_pairs = std::uniform_int_distribution<int>(0, 2)(gen);
  for (int i = 0; i < n_real; ++i) {
    x.poles.push_back(re(gen) - 0.7 * i);  // distinct
    x.residues.push_back(r(gen));
  }
  for (int i = 0; i < n_pairs; ++i) {
    const Complex p(re(gen), im(gen) + 1.5 * i), c(r(gen), r(gen));
    x.poles.push_back(p);
    x.residues.push_back(c);
    x.poles.push_back(std::conj(p));
    x.residues.push_back(std::conj(c));
  }
  CPoly den{1.0};
  for (Complex p : x.poles) den = mul(den, CPoly{1.0, -p});
  CPoly num(x.poles.size(), 0.0);
  for (std::size_t i = 0; i < x.poles.size(); ++i) {
    CPoly term{x.residues[i]};
    for (std::size_t j = 0; j < x.poles.size(); ++j)
      if (j != i) term = mul(term, CPoly{1.0, -x.poles[j]});
    for (std::size_t q = 0; q < term.size(); ++q) num[q] += term[q];
  }
  for (Complex c : num) x.params.num.push_back(c.real());
  for (Complex c : den) x.params.den.push_back(c.real());
  return x;
}

std::vector<double> rationalTimes() {
  std::vector<double> t(60);
  for (int i = 0; i < 60; ++i) t[static_cast<std::size_t>(i)] = 0.02 + 8.0 * i / 59.0;
  return t;
}

TEST(HosonoRational, RandomStableFunctionsMatchTheirPartialFractions) {
  std::mt19937 gen(20261214);
  const auto t = rationalTimes();
  for (int trial = 0; trial < 30; ++trial) {
    const Random x = makeRandom(gen);
    ASSERT_TRUE(x.params.validate());
    double scale = 0.0;  // Σ|R_i|: the size of f and of f(3t)
    for (Complex c : x.residues) scale += std::abs(c);
    // The nodes (n − ½)π/t must pass the poles before the Euler tail: k > t·max|Im p|/π + 20
    // (hosono.hpp); here t·|Im p| <= 8·5.5.
    HosonoOptions o;
    o.k = 40;
    auto r = hosonoInvert(rationalTransform(x.params), t, o);
    ASSERT_TRUE(r) << r.error().message;
    auto tb = talbotInvert(rationalTransform(x.params), t);
    ASSERT_TRUE(tb);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double exact = x.f(t[i]);
      EXPECT_NEAR(r->points[i].f, exact, 1e-9 * scale) << "trial " << trial << " t=" << t[i];
      EXPECT_LE(std::abs(r->points[i].f - exact),
                2.0 * r->points[i].error_estimate + 1e-12 * scale);
      double max_im = 0.0;
      for (Complex q : x.poles) max_im = std::max(max_im, std::abs(q.imag()));
      if (t[i] * max_im <= 24.0 / 3.0) {  // Talbot's contour encloses the poles (talbot.hpp)
        EXPECT_NEAR(tb->points[i].f, exact, 1e-9 * scale) << "trial " << trial;
      }
    }
  }
}

TEST(HosonoRational, DelayShiftsTheInverse) {
  RationalParams p{{1.0}, {1.0, 1.0}, 0.5};  // e^(−s/2)/(s + 1)
  ASSERT_TRUE(p.validate());
  HosonoOptions o;
  o.adaptive = true;
  o.tolerance = 1e-10;
  auto r = hosonoInvert(rationalTransform(p), {0.25, 1.0, 2.0, 3.0}, o);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->points[0].f, 0.0, 1e-7);
  EXPECT_NEAR(r->points[1].f, std::exp(-0.5), 1e-7);
  EXPECT_NEAR(r->points[3].f, std::exp(-2.5), 1e-7);
}

TEST(PrincipalParts, RightHalfPlanePoleRemovedGivesCausalAndAntiCausalInverses) {
  // F = 1/((s − 2)(s + 1)): R = 1/3 at p = 2, −1/3 at −1.
  const Transform F = [](Complex s) { return 1.0 / ((s - 2.0) * (s + 1.0)); };
  const std::vector<PrincipalPart> parts{{Complex(2.0, 0.0), Complex(1.0 / 3.0, 0.0)}};
  std::vector<double> t;
  for (int i = 1; i <= 60; ++i) t.push_back(0.05 * i);
  auto causal = hosonoInvertRemoving(F, parts, PoleInverse::kCausal, t);
  auto anti = hosonoInvertRemoving(F, parts, PoleInverse::kAntiCausal, t);
  auto plain = hosonoInvert(F, t);
  ASSERT_TRUE(causal && anti && plain);
  double plain_worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double c = (std::exp(2 * t[i]) - std::exp(-t[i])) / 3.0;
    const double a = -std::exp(-t[i]) / 3.0;
    EXPECT_NEAR(causal->points[i].f, c, 1e-10 * std::max(1.0, c));
    EXPECT_NEAR(anti->points[i].f, a, 1e-10);
    // The plain FT is right only while the pole is left of Re s = a/t (t < 6 s here) and
    // e^(2a − 2t)/3 is negligible: it is neither inverse near t = a/2.
    plain_worst = std::max(plain_worst, std::abs(plain->points[i].f - c) / std::max(1.0, c));
  }
  EXPECT_GT(plain_worst, 1e-6);
  EXPECT_NEAR(principalPartsTime(parts, -1.0, PoleInverse::kAntiCausal), -std::exp(-2.0) / 3,
              1e-15);
  EXPECT_EQ(principalPartsTime(parts, 1.0, PoleInverse::kAntiCausal), 0.0);
}

TEST(HosonoOptionsTest, AdaptiveCapIsReportedAndThreadsAgree) {
  const Transform F = [](Complex s) { return std::exp(-s) / (s * s); };
  const auto t = rationalTimes();
  HosonoOptions o;
  o.adaptive = true;
  o.tolerance = 1e-15;
  o.k_max = 80;
  auto r = hosonoInvert(F, t, o);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->tolerance_met);
  EXPECT_EQ(r->k_reached, 80);
  o.threads = 1;
  auto r1 = hosonoInvert(F, t, o);
  ASSERT_TRUE(r1);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(r->points[i].f, r1->points[i].f);
}

TEST(HosonoOptionsTest, BadInputIsRejectedWithClearMessages) {
  const Transform F = [](Complex s) { return 1.0 / s; };
  HosonoOptions o;
  o.a = 0.0;
  auto r = hosonoInvert(F, {1.0}, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "ilt.a must be in [1, 40], got 0");
  o = {};
  o.m = -1;
  EXPECT_EQ(hosonoInvert(F, {1.0}, o).error().code, ErrorCode::kInvalidArgument);
  auto bad_t = hosonoInvert(F, {1.0, -2.0});
  ASSERT_FALSE(bad_t);
  EXPECT_EQ(bad_t.error().message, "t[1] must be > 0 s, got -2");
  auto nan = hosonoInvert([](Complex) { return Complex(NAN, 0.0); }, {1.0});
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("not finite"), std::string::npos);
  RationalParams zero{{1.0}, {0.0, 0.0}, 0.0};
  auto v = zero.validate();
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("den must not be the zero polynomial"), std::string::npos);
  RationalParams improper{{1.0, 0.0}, {1.0, 1.0}, 0.0};
  EXPECT_FALSE(improper.validate());
  RationalParams neg{{1.0}, {1.0, 1.0}, -1.0};
  EXPECT_EQ(neg.validate().error().message, "delay must be >= 0 s, got -1");
  std::atomic<bool> cancel{true};
  o = {};
  o.cancel = &cancel;
  EXPECT_EQ(hosonoInvert(F, rationalTimes(), o).error().code, ErrorCode::kCancelled);
}

}  // namespace
