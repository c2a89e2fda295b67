// Partial fractions and step responses against hand-derived inverse Laplace transforms.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "flexteach/lti/transfer_function.hpp"

namespace flexteach::lti {
namespace {

const std::vector<double> kTimes = {0.0, 0.05, 0.3, 1.0, 2.5, 7.0};

Polynomial power(const Polynomial& p, int k) {
  Polynomial out = Polynomial::constant(1.0);
  for (int i = 0; i < k; ++i) out = out * p;
  return out;
}

TEST(PartialFractions, DistinctRealPoles) {
  // 1/((s+1)(s+2)) = 1/(s+1) − 1/(s+2) → e^{−t} − e^{−2t}.
  auto pf = partialFractions(Polynomial::constant(1.0), Polynomial({2.0, 3.0, 1.0}));
  ASSERT_TRUE(pf) << pf.error().message;
  EXPECT_EQ(pf->direct, 0.0);
  ASSERT_EQ(pf->terms.size(), 2u);
  for (const PoleTerm& term : pf->terms) {
    ASSERT_EQ(term.multiplicity, 1);
    const double want = term.pole.real() > -1.5 ? 1.0 : -1.0;
    EXPECT_NEAR(std::abs(term.coeffs[0] - want), 0.0, 1e-14);
  }
  for (double t : kTimes) {
    const double a = std::exp(-t), b = std::exp(-2.0 * t);
    EXPECT_NEAR(pf->evaluate(t), a - b, 1e-14) << t;
    EXPECT_NEAR(pf->evaluate(t, 1), -a + 2.0 * b, 1e-14) << t;
    EXPECT_NEAR(pf->evaluate(t, 2), a - 4.0 * b, 1e-14) << t;
    EXPECT_NEAR(pf->evaluate(t, 3), -a + 8.0 * b, 1e-13) << t;
  }
  EXPECT_EQ(pf->evaluate(-1.0), 0.0);
  EXPECT_TRUE(std::isnan(pf->evaluate(1.0, -1)));
}

TEST(PartialFractions, TriplePole) {
  // 1/(s+1)³ → t² e^{−t}/2: the three scattered companion roots (~1e-5 apart) are one pole.
  auto pf = partialFractions(Polynomial::constant(1.0), power(Polynomial({1.0, 1.0}), 3));
  ASSERT_TRUE(pf) << pf.error().message;
  ASSERT_EQ(pf->terms.size(), 1u);
  const PoleTerm& term = pf->terms[0];
  EXPECT_EQ(term.multiplicity, 3);
  EXPECT_EQ(term.pole.imag(), 0.0);
  EXPECT_NEAR(term.pole.real(), -1.0, 1e-13);
  ASSERT_EQ(term.coeffs.size(), 3u);
  EXPECT_NEAR(std::abs(term.coeffs[0]), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(term.coeffs[1]), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(term.coeffs[2] - 1.0), 0.0, 1e-12);
  for (double t : kTimes) {
    const double e = std::exp(-t);
    EXPECT_NEAR(pf->evaluate(t), 0.5 * t * t * e, 1e-12) << t;
    EXPECT_NEAR(pf->evaluate(t, 1), (t - 0.5 * t * t) * e, 1e-12) << t;
    EXPECT_NEAR(pf->evaluate(t, 2), (1.0 - 2.0 * t + 0.5 * t * t) * e, 1e-12) << t;
  }
}

TEST(PartialFractions, QuadruplePoleOfTheCompensatorFilter) {
  // γ⁴/(s+γ)⁴ → γ⁴ t³ e^{−γt}/6, which peaks at t = 3/γ with the value γ·27e^{−3}/6.
  const double g = 130.0;
  auto pf = partialFractions(Polynomial::constant(std::pow(g, 4)), power(Polynomial({g, 1.0}), 4));
  ASSERT_TRUE(pf) << pf.error().message;
  ASSERT_EQ(pf->terms.size(), 1u);
  EXPECT_EQ(pf->terms[0].multiplicity, 4);
  EXPECT_NEAR(pf->terms[0].pole.real(), -g, 1e-11 * g);
  for (double t : {0.0, 0.002, 3.0 / g, 0.05, 0.1}) {
    const double want = std::pow(g, 4) * t * t * t * std::exp(-g * t) / 6.0;
    const double want1 = std::pow(g, 4) * (0.5 * t * t - g * t * t * t / 6.0) * std::exp(-g * t);
    EXPECT_NEAR(pf->evaluate(t), want, 1e-9 * g) << t;
    EXPECT_NEAR(pf->evaluate(t, 1), want1, 1e-9 * g * g) << t;
  }
  EXPECT_NEAR(pf->evaluate(3.0 / g), g * 27.0 * std::exp(-3.0) / 6.0, 1e-9 * g);
}

TEST(PartialFractions, RepeatedAndSimplePoleTogether) {
  // 1/((s+1)²(s+2)) = 1/(s+1)² − 1/(s+1) + 1/(s+2) → t e^{−t} − e^{−t} + e^{−2t}.
  auto pf = partialFractions(Polynomial::constant(1.0),
                             power(Polynomial({1.0, 1.0}), 2) * Polynomial({2.0, 1.0}));
  ASSERT_TRUE(pf) << pf.error().message;
  ASSERT_EQ(pf->terms.size(), 2u);
  for (double t : kTimes) {
    const double a = std::exp(-t), b = std::exp(-2.0 * t);
    EXPECT_NEAR(pf->evaluate(t), t * a - a + b, 1e-12) << t;
    EXPECT_NEAR(pf->evaluate(t, 1), (1.0 - t) * a + a - 2.0 * b, 1e-12) << t;
    EXPECT_NEAR(pf->evaluate(t, 2), (t - 2.0) * a - a + 4.0 * b, 1e-12) << t;
  }
}

TEST(PartialFractions, DampedSineHasConjugateTermsAndRealValues) {
  // ω/((s+a)² + ω²) → e^{−at} sin ωt.
  const double a = 0.5, w = 3.0;
  auto pf = partialFractions(Polynomial::constant(w), Polynomial({a * a + w * w, 2.0 * a, 1.0}));
  ASSERT_TRUE(pf) << pf.error().message;
  ASSERT_EQ(pf->terms.size(), 2u);
  EXPECT_EQ(pf->terms[0].pole, std::conj(pf->terms[1].pole));
  EXPECT_EQ(pf->terms[0].coeffs[0], std::conj(pf->terms[1].coeffs[0]));
  for (double t : kTimes) {
    const double e = std::exp(-a * t), s = std::sin(w * t), c = std::cos(w * t);
    EXPECT_NEAR(pf->evaluate(t), e * s, 1e-14) << t;
    EXPECT_NEAR(pf->evaluate(t, 1), e * (w * c - a * s), 1e-14) << t;
    EXPECT_NEAR(pf->evaluate(t, 2), e * ((a * a - w * w) * s - 2.0 * a * w * c), 1e-13) << t;
  }
}

TEST(PartialFractions, UndampedSineAndDoubleComplexPole) {
  // ω/(s² + ω²) → sin ωt;   2/(s² + 1)² → sin t − t cos t.
  auto sine = partialFractions(Polynomial::constant(2.0), Polynomial({4.0, 0.0, 1.0}));
  ASSERT_TRUE(sine);
  auto dbl = partialFractions(Polynomial::constant(2.0), power(Polynomial({1.0, 0.0, 1.0}), 2));
  ASSERT_TRUE(dbl) << dbl.error().message;
  ASSERT_EQ(dbl->terms.size(), 2u);
  EXPECT_EQ(dbl->terms[0].multiplicity, 2);
  for (double t : kTimes) {
    EXPECT_NEAR(sine->evaluate(t), std::sin(2.0 * t), 1e-14) << t;
    EXPECT_NEAR(dbl->evaluate(t), std::sin(t) - t * std::cos(t), 1e-7) << t;
    EXPECT_NEAR(dbl->evaluate(t, 1), t * std::sin(t), 1e-7) << t;
  }
}

TEST(PartialFractions, BiproperHasDirectTerm) {
  // (s + 3)/(s + 1) = 1 + 2/(s + 1) → δ(t) + 2e^{−t}.
  auto pf = partialFractions(Polynomial({3.0, 1.0}), Polynomial({1.0, 1.0}));
  ASSERT_TRUE(pf) << pf.error().message;
  EXPECT_EQ(pf->direct, 1.0);
  ASSERT_EQ(pf->terms.size(), 1u);
  EXPECT_NEAR(std::abs(pf->terms[0].coeffs[0] - 2.0), 0.0, 1e-15);
  for (double t : kTimes) EXPECT_NEAR(pf->evaluate(t), 2.0 * std::exp(-t), 1e-15);
  // (2s² + 1)/(s² + 3s + 2) = 2 + (−6s − 3)/((s+1)(s+2)) → 2δ + 3e^{−t} − 9e^{−2t}.
  auto pf2 = partialFractions(Polynomial({1.0, 0.0, 2.0}), Polynomial({2.0, 3.0, 1.0}));
  ASSERT_TRUE(pf2);
  EXPECT_EQ(pf2->direct, 2.0);
  for (double t : kTimes)
    EXPECT_NEAR(pf2->evaluate(t), 3.0 * std::exp(-t) - 9.0 * std::exp(-2.0 * t), 1e-14);
  // A constant over a constant is only the direct term.
  auto c = partialFractions(Polynomial::constant(3.0), Polynomial::constant(2.0));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->direct, 1.5);
  EXPECT_TRUE(c->terms.empty());
}

TEST(PartialFractions, PoleAtZeroAndZeroNumerator) {
  // 1/(s(s + 1)) → 1 − e^{−t}.
  auto pf = partialFractions(Polynomial::constant(1.0), Polynomial({0.0, 1.0, 1.0}));
  ASSERT_TRUE(pf);
  for (double t : kTimes) EXPECT_NEAR(pf->evaluate(t), 1.0 - std::exp(-t), 1e-15);
  auto zero = partialFractions(Polynomial(), Polynomial({1.0, 1.0}));
  ASSERT_TRUE(zero);
  EXPECT_TRUE(zero->terms.empty());
  EXPECT_EQ(zero->evaluate(1.0), 0.0);
}

TEST(PartialFractions, ClusterToleranceMergesClosePoles) {
  // Poles at −1 and −1 − 1e-9 are merged into a double pole: the exact response
  // (e^{−t} − e^{−(1+d)t})/d differs from the merged t e^{−t} by O(d t²).
  const double d = 1e-9;
  const Polynomial den = Polynomial({1.0, 1.0}) * Polynomial({1.0 + d, 1.0});
  auto merged = partialFractions(Polynomial::constant(1.0), den);
  ASSERT_TRUE(merged);
  ASSERT_EQ(merged->terms.size(), 1u);
  EXPECT_EQ(merged->terms[0].multiplicity, 2);
  for (double t : kTimes) EXPECT_NEAR(merged->evaluate(t), t * std::exp(-t), 1e-8);
}

TEST(PartialFractions, Errors) {
  auto improper = partialFractions(Polynomial({0.0, 0.0, 1.0}), Polynomial({1.0, 1.0}));
  ASSERT_FALSE(improper);
  EXPECT_EQ(improper.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(improper.error().message.find("proper"), std::string::npos);
  auto zero_den = partialFractions(Polynomial::constant(1.0), Polynomial());
  ASSERT_FALSE(zero_den);
  EXPECT_NE(zero_den.error().message.find("zero polynomial"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad_num = partialFractions(Polynomial({nan}), Polynomial({1.0, 1.0}));
  ASSERT_FALSE(bad_num);
  EXPECT_NE(bad_num.error().message.find("numerator"), std::string::npos);
  auto bad_den = partialFractions(Polynomial::constant(1.0), Polynomial({1.0, nan}));
  ASSERT_FALSE(bad_den);
  EXPECT_NE(bad_den.error().message.find("denominator"), std::string::npos);
  auto bad_tol = partialFractions(Polynomial::constant(1.0), Polynomial({1.0, 1.0}), -1.0);
  ASSERT_FALSE(bad_tol);
  EXPECT_NE(bad_tol.error().message.find("cluster_tol"), std::string::npos);
}

TEST(StepResponse, SecondOrderClosedFormWithDerivatives) {
  // G = K ω²/(s² + 2ζω s + ω²): s(t) = K[1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t)],
  // s′ = K ω/√(1−ζ²) e^{−ζωt} sin ω_d t, s″ = K ω/√(1−ζ²) e^{−ζωt}(ω_d cos ω_d t − ζω sin ω_d t),
  // s″(0+) = K ω² (relative degree 2: the finite limit).
  const double K = 2.5, w = 10.0, z = 0.3, wd = w * std::sqrt(1.0 - z * z);
  const TransferFunction g{Polynomial::constant(K * w * w), Polynomial({w * w, 2.0 * z * w, 1.0})};
  auto sr = stepResponse(g);
  ASSERT_TRUE(sr) << sr.error().message;
  EXPECT_DOUBLE_EQ(sr->dc_gain, K);
  for (double t : {0.0, 0.01, 0.1, 0.37, 1.0, 3.0}) {
    const double e = std::exp(-z * w * t), c = std::cos(wd * t), s = std::sin(wd * t);
    const double k1 = K * w / std::sqrt(1.0 - z * z);
    EXPECT_NEAR(sr->value(t), K * (1.0 - e * (c + z / std::sqrt(1.0 - z * z) * s)), 1e-14) << t;
    EXPECT_NEAR(sr->value(t, 1), k1 * e * s, 1e-13) << t;
    EXPECT_NEAR(sr->value(t, 2), k1 * e * (wd * c - z * w * s), 1e-11) << t;
  }
  EXPECT_NEAR(sr->value(0.0, 2), K * w * w, 1e-11);
  EXPECT_EQ(sr->value(-0.1), 0.0);
}

TEST(StepResponse, BiproperJumpsToHighFrequencyGain) {
  // G = (s + 3)/(s + 1): s(t) = 3 − 2e^{−t}, s(0+) = G(∞) = 1, s′ = 2e^{−t} (impulse excluded).
  auto sr = stepResponse(TransferFunction{Polynomial({3.0, 1.0}), Polynomial({1.0, 1.0})});
  ASSERT_TRUE(sr) << sr.error().message;
  EXPECT_DOUBLE_EQ(sr->dc_gain, 3.0);
  EXPECT_EQ(sr->modes.direct, 0.0);
  for (double t : kTimes) {
    EXPECT_NEAR(sr->value(t), 3.0 - 2.0 * std::exp(-t), 1e-15) << t;
    EXPECT_NEAR(sr->value(t, 1), 2.0 * std::exp(-t), 1e-15) << t;
    EXPECT_NEAR(sr->value(t, 2), -2.0 * std::exp(-t), 1e-15) << t;
  }
}

TEST(StepResponse, RepeatedPole) {
  // 1/(s+1)²: s(t) = 1 − (1 + t) e^{−t}, s′ = t e^{−t}.
  auto sr = stepResponse(TransferFunction{Polynomial::constant(1.0), Polynomial({1.0, 2.0, 1.0})});
  ASSERT_TRUE(sr) << sr.error().message;
  for (double t : kTimes) {
    EXPECT_NEAR(sr->value(t), 1.0 - (1.0 + t) * std::exp(-t), 1e-12) << t;
    EXPECT_NEAR(sr->value(t, 1), t * std::exp(-t), 1e-12) << t;
  }
}

TEST(StepResponse, Errors) {
  auto integrator =
      stepResponse(TransferFunction{Polynomial::constant(1.0), Polynomial({0.0, 1.0})});
  ASSERT_FALSE(integrator);
  EXPECT_EQ(integrator.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(integrator.error().message.find("D(0)"), std::string::npos);
  auto improper =
      stepResponse(TransferFunction{Polynomial({1.0, 0.0, 1.0}), Polynomial({1.0, 1.0})});
  ASSERT_FALSE(improper);
  EXPECT_NE(improper.error().message.find("proper"), std::string::npos);
  auto nan = stepResponse(TransferFunction{
      Polynomial::constant(std::numeric_limits<double>::quiet_NaN()), Polynomial({1.0, 1.0})});
  ASSERT_FALSE(nan);
  auto zero = stepResponse(TransferFunction{Polynomial::constant(1.0), Polynomial()});
  ASSERT_FALSE(zero);
}

}  // namespace
}  // namespace flexteach::lti
