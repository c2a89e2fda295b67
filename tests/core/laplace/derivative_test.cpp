// hosonoInvertWithDerivative: f and f′ from one set of evaluations, against exact pairs, against
// separate hosonoInvert calls of F and sF, with principal parts removed, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/hosono_pair.hpp"
#include "flexteach/laplace/principal_parts.hpp"

namespace {

using namespace flexteach::laplace;
using flexteach::ErrorCode;

std::vector<double> derivativeTimes() {
  std::vector<double> t;
  for (int i = 1; i <= 40; ++i) t.push_back(0.25 * i);
  return t;
}

TEST(HosonoDerivative, ExactPairsForTheValueAndTheDerivative) {
  struct Pair {
    Transform F;
    double (*f)(double);
    double (*df)(double);
  };
  const std::vector<Pair> pairs{
      {[](Complex s) { return 1.0 / (s + 1.0); }, [](double t) { return std::exp(-t); },
       [](double t) { return -std::exp(-t); }},
      {[](Complex s) { return 1.0 / (s * s + 1.0); }, [](double t) { return std::sin(t); },
       [](double t) { return std::cos(t); }},
      {[](Complex s) { return 1.0 / (s * s); }, [](double t) { return t; },
       [](double) { return 1.0; }},
  };
  const auto t = derivativeTimes();
  HosonoOptions o;
  o.k = 40;  // t·|Im p| up to 10 (docs/design.md §8: k ≳ 20 + t·max|Im p|/π)
  for (const Pair& p : pairs) {
    auto r = hosonoInvertWithDerivative(p.F, t, {}, o, o);
    ASSERT_TRUE(r) << r.error().message;
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(r->value.points[i].f, p.f(t[i]), 1e-9 * std::max(1.0, t[i])) << t[i];
      EXPECT_NEAR(r->derivative.points[i].f, p.df(t[i]), 1e-8 * std::max(1.0, t[i])) << t[i];
    }
  }
}

TEST(HosonoDerivative, SameValuesAsSeparateInversionsOfFAndSF) {
  // A transform with delays (a kinked f) in the adaptive mode: the shared cache must not change
  // the k sequence or the values of either series.
  const Transform F = [](Complex s) { return std::exp(-s) / (s * s * (s + 2.0)); };
  const Transform sF = [&F](Complex s) { return s * F(s); };
  const auto t = derivativeTimes();
  HosonoOptions o;
  o.adaptive = true;
  o.tolerance = 1e-8;
  o.k_max = 2048;
  HosonoOptions od = o;
  od.tolerance = 1e-6;
  od.estimate_discretisation = false;
  auto both = hosonoInvertWithDerivative(F, t, {}, o, od);
  auto f = hosonoInvert(F, t, o);
  auto df = hosonoInvert(sF, t, od);
  ASSERT_TRUE(both && f && df);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(both->value.points[i].k, f->points[i].k);
    EXPECT_EQ(both->derivative.points[i].k, df->points[i].k);
    EXPECT_NEAR(both->value.points[i].f, f->points[i].f, 1e-14);
    EXPECT_NEAR(both->value.points[i].error_estimate, f->points[i].error_estimate, 1e-14);
    EXPECT_NEAR(both->derivative.points[i].f, df->points[i].f, 1e-13);
  }
  EXPECT_EQ(both->value.k_reached, f->k_reached);
  EXPECT_EQ(both->derivative.k_reached, df->k_reached);
}

TEST(HosonoDerivative, WantSelectsTheSeriesPerPoint) {
  const Transform F = [](Complex s) { return 1.0 / (s + 1.0); };
  const std::vector<double> t{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5};
  std::vector<char> want(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) want[i] = static_cast<char>(i % 4);
  auto r = hosonoInvertWithDerivative(F, t, want, {}, {});
  ASSERT_TRUE(r) << r.error().message;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(r->value.points[i].f, (want[i] & 1) ? std::exp(-t[i]) : 0.0, 1e-9);
    EXPECT_NEAR(r->derivative.points[i].f, (want[i] & 2) ? -std::exp(-t[i]) : 0.0, 1e-8);
    EXPECT_EQ(r->value.points[i].k, (want[i] & 1) ? 20 : 0);
  }
}

TEST(HosonoDerivative, RemovedPolesAddBackTheDerivativesTimeFunction) {
  // F = 1/((s − 2)(s + 1)) = (1/3)/(s − 2) − (1/3)/(s + 1). Anti-causal in the pole at 2:
  // f(t) = −e^(−t)/3 for t > 0; causal: f = (e^(2t) − e^(−t))/3, f′ = (2e^(2t) + e^(−t))/3.
  const Transform F = [](Complex s) { return 1.0 / ((s - 2.0) * (s + 1.0)); };
  const std::vector<PrincipalPart> parts{{Complex(2.0, 0.0), Complex(1.0 / 3.0, 0.0)}};
  const std::vector<double> t{0.1, 0.3, 0.7, 1.0, 1.6, 2.5, 3.0, 4.0};
  auto anti = hosonoInvertRemovingWithDerivative(F, parts, PoleInverse::kAntiCausal, t, {}, {}, {});
  auto causal = hosonoInvertRemovingWithDerivative(F, parts, PoleInverse::kCausal, t, {}, {}, {});
  ASSERT_TRUE(anti && causal);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = std::exp(-t[i]), g = std::exp(2.0 * t[i]);
    EXPECT_NEAR(anti->value.points[i].f, -e / 3.0, 1e-10) << t[i];
    EXPECT_NEAR(anti->derivative.points[i].f, e / 3.0, 1e-9) << t[i];
    EXPECT_NEAR(causal->value.points[i].f, (g - e) / 3.0, 1e-10 * g) << t[i];
    EXPECT_NEAR(causal->derivative.points[i].f, (2.0 * g + e) / 3.0, 1e-9 * g) << t[i];
  }
}

TEST(HosonoDerivative, BadInputIsRejected) {
  const Transform F = [](Complex s) { return 1.0 / (s + 1.0); };
  HosonoOptions o, od;
  od.a = 10.0;
  auto a = hosonoInvertWithDerivative(F, {1.0}, {}, o, od);
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message.find("must equal"), std::string::npos) << a.error().message;
  EXPECT_FALSE(hosonoInvertWithDerivative(F, {1.0, 2.0}, {1}, o, o));
  EXPECT_FALSE(hosonoInvertWithDerivative(F, {1.0}, {4}, o, o));
  EXPECT_FALSE(hosonoInvertWithDerivative(F, {-1.0}, {}, o, o));
  EXPECT_FALSE(hosonoInvertWithDerivative(Transform{}, {1.0}, {}, o, o));
  const std::vector<PrincipalPart> bad{{Complex(NAN, 0.0), Complex(1.0, 0.0)}};
  auto b = hosonoInvertRemovingWithDerivative(F, bad, PoleInverse::kCausal, {1.0}, {}, o, o);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("removed pole 0 is not finite: NaN + 0j"), std::string::npos)
      << b.error().message;
  // A finite pole with an overflowed residue (an arm with M_p = 1e308): the message says that
  // the residue is the bad one, not the pole.
  const std::vector<PrincipalPart> residue{{Complex(-1.0, 0.0), Complex(1.0, 0.0)},
                                           {Complex(32.8856, -2.0), Complex(INFINITY, NAN)}};
  auto r = hosonoInvertRemoving(F, residue, PoleInverse::kCausal, {1.0}, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("removed pole 1 = 32.8856 - 2j, its residue is not finite: "
                                   "inf + NaNj"),
            std::string::npos)
      << r.error().message;
}

}  // namespace
