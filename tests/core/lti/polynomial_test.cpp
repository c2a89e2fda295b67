// Polynomial arithmetic and roots() against polynomials built from known roots.

#include "flexteach/lti/polynomial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace flexteach::lti {
namespace {

// The monic polynomial Π (s − r) with real coefficients (r given as real roots and upper halves
// of conjugate pairs), multiplied out exactly as a test oracle independent of roots().
Polynomial fromRoots(const std::vector<double>& real, const std::vector<Complex>& pairs,
                     double lead = 1.0) {
  Polynomial p = Polynomial::constant(lead);
  for (double r : real) p = p * Polynomial({-r, 1.0});
  for (Complex z : pairs) p = p * Polynomial({std::norm(z), -2.0 * z.real(), 1.0});
  return p;
}

void expectRootsNear(const std::vector<Complex>& got, const std::vector<Complex>& want,
                     double rel_tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_LE(std::abs(got[i] - want[i]), rel_tol * std::max(1.0, std::abs(want[i])))
        << "root " << i << ": got " << got[i] << ", want " << want[i];
  }
}

TEST(Polynomial, DegreeTrimsHighZerosAndAccessorsAreConsistent) {
  const Polynomial p({1.0, 2.0, 0.0, 0.0});
  EXPECT_EQ(p.degree(), 1);
  EXPECT_EQ(p.leading(), 2.0);
  EXPECT_EQ(p.coefficient(5), 0.0);
  EXPECT_EQ(p.coefficient(-1), 0.0);
  EXPECT_EQ(Polynomial().degree(), -1);
  EXPECT_EQ(Polynomial({0.0, 0.0}).degree(), -1);
  EXPECT_EQ(Polynomial().leading(), 0.0);
  const Polynomial d = Polynomial::fromDescending({3.0, 0.0, -1.0});  // 3s² − 1
  EXPECT_EQ(d.degree(), 2);
  EXPECT_EQ(d.coefficient(0), -1.0);
  EXPECT_EQ(d.coefficient(2), 3.0);
}

TEST(Polynomial, EvaluateDerivativeAndArithmetic) {
  const Polynomial p({1.0, -3.0, 0.0, 2.0});  // 2s³ − 3s + 1
  EXPECT_DOUBLE_EQ(p.evaluate(2.0), 11.0);
  const Complex z(1.0, 1.0);  // (1+i)³ = −2 + 2i
  EXPECT_NEAR(std::abs(p.evaluate(z) - Complex(-4.0 - 3.0 + 1.0, 4.0 - 3.0)), 0.0, 1e-15);
  const Polynomial dp = p.derivative();  // 6s² − 3
  EXPECT_EQ(dp.degree(), 2);
  EXPECT_DOUBLE_EQ(dp.evaluate(1.0), 3.0);
  EXPECT_EQ(Polynomial::constant(4.0).derivative().degree(), -1);
  const Polynomial q({1.0, 1.0});
  EXPECT_EQ((p * q).coefficients(), (std::vector<double>{1.0, -2.0, -3.0, 2.0, 2.0}));
  EXPECT_EQ((p + q).coefficients(), (std::vector<double>{2.0, -2.0, 0.0, 2.0}));
  EXPECT_EQ((p - p).degree(), -1);
  EXPECT_EQ((2.0 * q).coefficients(), (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ((p * Polynomial()).degree(), -1);
}

TEST(PolynomialRoots, SimpleRealRootsSorted) {
  auto r = fromRoots({-1.0, 3.0, -2.0}, {}).roots();
  ASSERT_TRUE(r) << r.error().message;
  expectRootsNear(*r, {-2.0, -1.0, 3.0}, 1e-14);
  for (const Complex& z : *r) EXPECT_EQ(z.imag(), 0.0);
}

TEST(PolynomialRoots, ComplexPairsAreExactConjugatesAndSorted) {
  // (s + 4)(s² + 2s + 5)(s² + 9): −4, −1 ± 2i, ±3i.
  auto r = fromRoots({-4.0}, {{-1.0, 2.0}, {0.0, 3.0}}, 2.5).roots();
  ASSERT_TRUE(r) << r.error().message;
  expectRootsNear(*r, {{-4.0, 0.0}, {-1.0, -2.0}, {-1.0, 2.0}, {0.0, -3.0}, {0.0, 3.0}}, 1e-14);
  EXPECT_EQ((*r)[0].imag(), 0.0);
  EXPECT_EQ((*r)[1], std::conj((*r)[2]));
  EXPECT_EQ((*r)[3], std::conj((*r)[4]));
}

TEST(PolynomialRoots, ZeroRootsFromLowZeroCoefficientsAreExact) {
  // s³ (s + 2): ascending {0, 0, 0, 2, 1}.
  auto r = Polynomial({0.0, 0.0, 0.0, 2.0, 1.0}).roots();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 4u);
  EXPECT_EQ((*r)[0], Complex(-2.0, 0.0));
  for (int i = 1; i < 4; ++i) EXPECT_EQ((*r)[static_cast<std::size_t>(i)], Complex(0.0, 0.0));
  auto lone = Polynomial({0.0, 3.0}).roots();
  ASSERT_TRUE(lone);
  ASSERT_EQ(lone->size(), 1u);
  EXPECT_EQ((*lone)[0], Complex(0.0));
}

TEST(PolynomialRoots, DegreeZeroAndLinear) {
  auto none = Polynomial::constant(7.0).roots();
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
  auto none2 = Polynomial({7.0, 0.0, 0.0}).roots();  // high zeros: still degree 0
  ASSERT_TRUE(none2);
  EXPECT_TRUE(none2->empty());
  auto lin = Polynomial({3.0, -1.5}).roots();
  ASSERT_TRUE(lin);
  ASSERT_EQ(lin->size(), 1u);
  EXPECT_EQ((*lin)[0], Complex(2.0, 0.0));
}

TEST(PolynomialRoots, RepeatedRootsToEpsilonToTheOneOverM) {
  // Accuracy of an m-fold root is ~ε^(1/m): 1.5e-8 (m = 2), 6e-6 (m = 3), 1.2e-4 (m = 4).
  auto two = fromRoots({-2.0, -2.0, 1.0}, {}).roots();
  ASSERT_TRUE(two);
  expectRootsNear(*two, {-2.0, -2.0, 1.0}, 1e-7);
  auto three = fromRoots({-1.0, -1.0, -1.0}, {}).roots();
  ASSERT_TRUE(three);
  for (const Complex& z : *three) EXPECT_LE(std::abs(z + 1.0), 5e-5);
  // The mean of a cluster is accurate to rounding: the symmetric functions are well conditioned.
  Complex mean = 0.0;
  for (const Complex& z : *three) mean += z / 3.0;
  EXPECT_LE(std::abs(mean + 1.0), 1e-13);
  auto four = fromRoots({-130.0, -130.0, -130.0, -130.0}, {}).roots();
  ASSERT_TRUE(four);
  for (const Complex& z : *four) EXPECT_LE(std::abs(z + 130.0), 130.0 * 2e-3);
  // A repeated complex pair.
  auto pair2 = fromRoots({}, {{-1.0, 3.0}, {-1.0, 3.0}}).roots();
  ASSERT_TRUE(pair2);
  for (const Complex& z : *pair2)
    EXPECT_LE(std::abs(Complex(z.real(), std::abs(z.imag())) - Complex(-1.0, 3.0)), 1e-6);
}

TEST(PolynomialRoots, WidelySpreadMagnitudes) {
  // Nine decades between the smallest and largest root.
  const std::vector<double> want = {-1e6, -1e3, -1.0, -1e-3};
  auto r = fromRoots(want, {}).roots();
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LE(std::abs((*r)[i] - want[i]), 1e-13 * std::abs(want[i])) << (*r)[i];
}

TEST(PolynomialRoots, BeltLikeQuarticFromKnownFactors) {
  // a4 (s + 16)(s + 170)(s² + 2ζω s + ω²), ω = 2π·390 rad/s, ζ = 0.02, a4 = 3e-10 as in the
  // belt drive (docs/design.md §4): coefficients from 3e-10 to ~1.
  const double w = 2.0 * M_PI * 390.0, zeta = 0.02;
  const Complex pole(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
  auto r = fromRoots({-16.0, -170.0}, {pole}, 3e-10).roots();
  ASSERT_TRUE(r) << r.error().message;
  expectRootsNear(*r, {{-170.0, 0.0}, std::conj(pole), pole, {-16.0, 0.0}}, 1e-12);
}

TEST(PolynomialRoots, ErrorsForZeroAndNonFinitePolynomials) {
  auto zero = Polynomial().roots();
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(zero.error().message.find("zero polynomial"), std::string::npos);
  auto nan = Polynomial({1.0, std::numeric_limits<double>::quiet_NaN(), 1.0}).roots();
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(nan.error().message.find("s^1"), std::string::npos) << nan.error().message;
  auto inf = Polynomial({1.0, std::numeric_limits<double>::infinity()}).roots();
  ASSERT_FALSE(inf);
  EXPECT_EQ(inf.error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace flexteach::lti
