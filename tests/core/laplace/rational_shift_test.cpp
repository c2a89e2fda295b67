// invertRational on unstable transforms against their closed-form inverses: the abscissa shift
// c = max Re p must make Hosono's and Talbot's values and Hosono's error estimates right where
// the plain inversion was silently wrong (issue 18: e^(11t) at t = 1 came out 52,737).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/rational.hpp"
#include "flexteach/laplace/talbot.hpp"

namespace {

using namespace flexteach::laplace;

Inverter hosono(const HosonoOptions& o = {}) {
  return [o](const Transform& F, const std::vector<double>& t) { return hosonoInvert(F, t, o); };
}

TEST(RationalShift, TheRightmostPoleIsTheShift) {
  auto s = rightmostPoleRealPart(RationalParams{{1.0}, {1.0, -11.0}, 0.0});
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(*s, 11.0, 1e-12);
  auto stable = rightmostPoleRealPart(RationalParams{{1.0}, {1.0, 3.0, 2.0}, 0.0});  // −1, −2
  ASSERT_TRUE(stable);
  EXPECT_NEAR(*stable, -1.0, 1e-12);
}

TEST(RationalShift, UnstableExponentialIsExactWithAnHonestEstimate) {
  const std::vector<double> t = {0.25, 1.0, 2.0, 5.0};
  auto r = invertRational(RationalParams{{1.0}, {1.0, -11.0}, 0.0}, t, hosono());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r->shift, 11.0, 1e-12);
  for (const IltPoint& p : r->result.points) {
    const double exact = std::exp(11.0 * p.t);
    EXPECT_NEAR(p.f, exact, 1e-9 * exact) << p.t;
    // The estimate bounds the true error (with the round-off floor of the exact value's size).
    EXPECT_LE(std::abs(p.f - exact), p.error_estimate + 1e-13 * exact) << p.t;
    EXPECT_LT(p.error_estimate, 1e-8 * exact) << p.t;
  }
}

TEST(RationalShift, GrowingOscillationHosonoAndTalbot) {
  // (s − 1)/((s − 1)² + 4) = e^t cos 2t.
  const RationalParams F{{1.0, -1.0}, {1.0, -2.0, 5.0}, 0.0};
  const std::vector<double> t = {0.5, 1.0, 3.0};
  auto h = invertRational(F, t, hosono());
  ASSERT_TRUE(h) << h.error().message;
  EXPECT_NEAR(h->shift, 1.0, 1e-12);
  TalbotOptions to;
  auto tb = invertRational(F, t, [to](const Transform& G, const std::vector<double>& ts) {
    return talbotInvert(G, ts, to);
  });
  ASSERT_TRUE(tb) << tb.error().message;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double exact = std::exp(t[i]) * std::cos(2.0 * t[i]);
    EXPECT_NEAR(h->result.points[i].f, exact, 1e-9 * std::exp(t[i])) << t[i];
    EXPECT_NEAR(tb->result.points[i].f, exact, 1e-9 * std::exp(t[i])) << t[i];
  }
}

TEST(RationalShift, StableTransformsAreNotShifted) {
  const std::vector<double> t = {1.0};
  auto r = invertRational(RationalParams{{1.0}, {1.0, 1.0}, 0.0}, t, hosono());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->shift, 0.0);
  EXPECT_NEAR(r->result.points[0].f, std::exp(-1.0), 1e-10);
}

TEST(RationalShift, OverflowIsAnErrorNotInfinity) {
  auto r = invertRational(RationalParams{{1.0}, {1.0, -1000.0}, 0.0}, {1.0}, hosono());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, flexteach::ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("overflows"), std::string::npos) << r.error().message;
}

TEST(RationalShift, HosonoTermsAreCappedAtTheProjectFilesRange) {
  HosonoOptions o;
  o.k = kHosonoMaxTerms + 1;
  auto v = o.validate();
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("ilt.k must be in [1, 65536]"), std::string::npos)
      << v.error().message;
  o.k = kHosonoMaxTerms;
  EXPECT_TRUE(o.validate());
}

}  // namespace
