#include "flexteach/belt/belt_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "../../support/quartic.hpp"

namespace flexteach::belt {
namespace {

TEST(BeltModel, DcGainsAreOne) {
  auto m = makeBeltModel(BeltParams{});
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_NEAR(m->G_L.dcGain(), 1.0, 1e-15);
  EXPECT_NEAR(m->G_M.dcGain(), 1.0, 1e-15);
  EXPECT_NEAR(std::abs(m->G_L.evaluate({0.0, 1e-9})), 1.0, 1e-9);
}

TEST(BeltModel, CoefficientsAreThePapers) {
  const BeltParams p{};
  auto m = makeBeltModel(p);
  ASSERT_TRUE(m);
  // P1 eq. 7–8, computed here term by term.
  EXPECT_DOUBLE_EQ(m->Q.coefficient(4), p.J_M * p.J_L);
  EXPECT_DOUBLE_EQ(m->Q.coefficient(3), p.Kv * p.J_L + p.D_L * p.J_M);
  EXPECT_DOUBLE_EQ(m->Q.coefficient(2),
                   p.Kp * p.Kv * p.J_L + p.K_L * p.J_M + p.Kv * p.D_L + p.J_L * p.K_L);
  EXPECT_DOUBLE_EQ(m->Q.coefficient(1), p.Kp * p.Kv * p.D_L + p.K_L * p.Kv + p.K_L * p.D_L);
  EXPECT_DOUBLE_EQ(m->Q.coefficient(0), p.K_L * p.Kp * p.Kv);
}

// The state-space model and the transfer functions describe the same system: the eigenvalues of
// A are the roots of Q, and C (sI − A)⁻¹ B equals G_L and G_M at a few frequencies.
TEST(BeltModel, StateSpaceMatchesTransferFunctions) {
  auto m = makeBeltModel(BeltParams{});
  ASSERT_TRUE(m);
  for (double w : {1.0, 100.0, 2400.0, 1e5}) {
    const std::complex<double> s(0.3 * w, w);
    const Eigen::Matrix4cd M =
        s * Eigen::Matrix4cd::Identity() - m->physical.A.cast<std::complex<double>>();
    const Eigen::Vector4cd x = M.partialPivLu().solve(m->physical.B.cast<std::complex<double>>());
    EXPECT_LT(std::abs(x[2] - m->G_L.evaluate(s)), 1e-12 * std::abs(m->G_L.evaluate(s)) + 1e-300);
    EXPECT_LT(std::abs(x[0] - m->G_M.evaluate(s)), 1e-12 * std::abs(m->G_M.evaluate(s)) + 1e-300);
  }
}

TEST(BeltModel, PolesMatchFerrariClosedForm) {
  for (const BeltParams& p :
       {BeltParams{}, BeltParams{20, 0.01, 1e-4, 5e-4, 200, 1e-3},
        BeltParams{15, 0.0023, 1.5e-5, 2e-5, 51.3, 0.0}, BeltParams{5, 0.5, 1e-3, 2e-2, 10, 0.1}}) {
    auto m = makeBeltModel(p);
    ASSERT_TRUE(m) << m.error().message;
    const auto ref =
        test::quarticRoots(m->Q.coefficient(4), m->Q.coefficient(3), m->Q.coefficient(2),
                           m->Q.coefficient(1), m->Q.coefficient(0));
    ASSERT_EQ(m->poles.size(), 4u);
    for (const auto& r : ref) {
      // Each closed-form root has a computed pole within 1e-9 relative.
      double best = 1e300;
      for (const auto& pole : m->poles) {
        best = std::min(best, std::abs(std::complex<double>(r) - pole) / std::abs(pole));
      }
      EXPECT_LT(best, 1e-9) << "root " << r.real() << " " << r.imag();
    }
  }
}

TEST(BeltModel, PaperCaseHasTwoRealPolesAndTheBeltMode) {
  auto m = makeBeltModel(BeltParams{});
  ASSERT_TRUE(m);
  int real = 0;
  for (const auto& p : m->poles) {
    EXPECT_LT(p.real(), 0);
    if (p.imag() == 0) ++real;
  }
  EXPECT_EQ(real, 2);
  ASSERT_TRUE(m->has_belt_mode);
  // Belt mode near 390 Hz and lightly damped (docs/design.md §2): the undamped two-inertia
  // frequency √(K_L(1/J_M + 1/J_L))/2π is 388 Hz for the paper's values.
  const double w_belt = std::sqrt(51.3 * (1 / 1.5e-5 + 1 / 2.0e-5)) / (2 * std::numbers::pi);
  EXPECT_NEAR(m->resonance_hz, w_belt, 0.03 * w_belt);
  EXPECT_GT(m->resonance_zeta, 0.005);
  EXPECT_LT(m->resonance_zeta, 0.05);
}

TEST(BeltModel, BadParametersNameTheField) {
  const double nan = std::nan(""), inf = INFINITY;
  struct Field {
    const char* name;
    double BeltParams::*member;
    bool zero_allowed;
  };
  const Field fields[] = {
      {"drive.Kp", &BeltParams::Kp, false},   {"drive.Kv", &BeltParams::Kv, false},
      {"drive.J_M", &BeltParams::J_M, false}, {"drive.J_L", &BeltParams::J_L, false},
      {"drive.K_L", &BeltParams::K_L, false}, {"drive.D_L", &BeltParams::D_L, true}};
  for (const Field& f : fields) {
    for (double bad : {nan, inf, -inf, 0.0, -1.0}) {
      if (bad == 0.0 && f.zero_allowed) continue;
      BeltParams p;
      p.*f.member = bad;
      auto m = makeBeltModel(p);
      ASSERT_FALSE(m) << f.name << " = " << bad;
      EXPECT_EQ(m.error().code, ErrorCode::kInvalidArgument);
      EXPECT_NE(m.error().message.find(f.name), std::string::npos) << m.error().message;
    }
  }
}

TEST(BeltModel, UnstablePoleIsNamed) {
  auto r = checkPolesStable({{-1.0, 0.0}, {0.5, 20.0}, {0.5, -20.0}});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kUnstable);
  EXPECT_NE(r.error().message.find("0.5 + 20j"), std::string::npos) << r.error().message;
  auto marginal = checkPolesStable({{0.0, 3.0}});
  ASSERT_FALSE(marginal);
  EXPECT_NE(marginal.error().message.find("marginally"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::belt
