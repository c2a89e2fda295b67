// The beam model against independent results: textbook cantilever roots, the frequency
// equation with tip mass and rotary inertia, the corrected 3×3 solve of P2 eq. 17 (set up here
// from the boundary conditions), the modal expansion, the series near s = 0, G′ and the zeros.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>

#include "flexteach/arm/beam_model.hpp"

namespace {

using flexteach::arm::ArmParams;
using flexteach::arm::BeamModel;
using C = std::complex<double>;

BeamModel model(double M_p = 0.0, double J_p = 0.0, double c = 0.0) {
  ArmParams p;
  p.M_p = M_p;
  p.J_p = J_p;
  p.c = c;
  auto m = BeamModel::make(p);
  EXPECT_TRUE(m);
  return *m;
}

// P2 eq. 17 corrected (docs/design.md §10), rows from the tip boundary conditions, third row
// (0, 0, 1) for the hub-angle input; returns W_s(l)/(lΘ).
C threeByThree(const BeamModel& m, C s) {
  const double mu = m.mu(), J = m.jp();
  const C a2 = m.tau2() * s * s, q = 1.0 + m.c() * s;
  const C b = std::pow(-a2 / q, 0.25);
  const C sb = std::sin(b), cb = std::cos(b), shb = std::sinh(b), chb = std::cosh(b);
  Eigen::Matrix3cd A;
  A << -J * a2 * b * (sb + shb) - q * b * b * (cb + chb),
      J * a2 * b * (cb - chb) - q * b * b * (sb + shb), J * a2 * chb + q * b * shb,
      mu * a2 * (cb - chb) - q * b * b * b * (sb - shb),
      mu * a2 * (sb - shb) + q * b * b * b * (cb + chb), mu * a2 * shb / b - q * b * b * chb, 0.0,
      0.0, 1.0;
  const Eigen::Vector3cd x = A.partialPivLu().solve(Eigen::Vector3cd(0.0, 0.0, 1.0));
  return x[0] * (cb - chb) + x[1] * (sb - shb) + x[2] * shb / b;
}

TEST(BeamModel, CantileverRootsWithoutPayload) {
  const auto modes = model().modes(6);
  ASSERT_EQ(modes.size(), 6u);
  EXPECT_NEAR(modes[0].beta, 1.87510406871196, 1e-9);
  EXPECT_NEAR(modes[1].beta, 4.69409113297418, 1e-9);
  EXPECT_NEAR(modes[2].beta, 7.85475743823761, 1e-9);
  EXPECT_NEAR(modes[5].beta, 5.5 * std::numbers::pi, 1e-6);  // (2n − 1)π/2 asymptotically
  const BeamModel m = model();
  EXPECT_NEAR(modes[0].omega, modes[0].beta * modes[0].beta / std::sqrt(m.tau2()), 1e-12);
  // ρAl⁴/(EI) for the paper's arm: 2700·12/(70e9·0.002²) s².
  EXPECT_NEAR(m.tau2(), 2700.0 * 12.0 / (70e9 * 0.002 * 0.002), 1e-15);
}

TEST(BeamModel, FrequencyEquationWithPayloadAndRotaryInertia) {
  for (auto [M_p, J_p] : {std::pair{0.1, 0.0}, {0.3, 2e-4}, {0.0, 1e-3}}) {
    const BeamModel m = model(M_p, J_p);
    const double mu = m.mu(), J = m.jp();
    for (const auto& mode : m.modes(5)) {
      const double b = mode.beta;
      const double D = 1 + std::cos(b) * std::cosh(b) -
                       J * b * b * b * (std::cos(b) * std::sinh(b) + std::cosh(b) * std::sin(b)) +
                       mu * b * (std::cos(b) * std::sinh(b) - std::cosh(b) * std::sin(b)) +
                       mu * J * b * b * b * b * (1 - std::cos(b) * std::cosh(b));
      EXPECT_NEAR(D / std::cosh(b), 0.0, 1e-12) << M_p << " " << J_p << " beta " << b;
    }
    // A payload lowers the first frequency; a heavy one tends to the spring–mass limit
    // β₁⁴ → 3/μ.
    EXPECT_LT(m.modes(1)[0].beta, 1.87510406871196);
  }
  const BeamModel heavy = model(1000.0);
  EXPECT_NEAR(std::pow(heavy.modes(1)[0].beta, 4) * heavy.mu() / 3.0, 1.0, 1e-3);
}

TEST(BeamModel, DampingFromKelvinVoigt) {
  const BeamModel m = model(0.0, 0.0, 1e-3);
  for (const auto& mode : m.modes(3)) {
    EXPECT_NEAR(mode.zeta, 0.5e-3 * mode.omega, 1e-15);
    const C s = mode.pole, w2 = mode.omega * mode.omega;
    EXPECT_NEAR(std::abs(s * s + 1e-3 * w2 * s + w2) / std::abs(w2), 0.0, 1e-12);
  }
}

TEST(BeamModel, TipTransferMatchesTheThreeByThreeSolveAndTheModalExpansion) {
  for (auto [M_p, J_p, c] : {std::tuple{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 1e-4, 2e-4}}) {
    const BeamModel m = model(M_p, J_p, c);
    const auto modes = m.modes(150);
    for (C s :
         {C(0.3, 0.5), C(1.0, 4.0), C(2.0, 30.0), C(-1.0, 80.0), C(5.0, -200.0), C(30.0, 0.0)}) {
      const C g = m.tipTransfer(s), ref = threeByThree(m, s);
      EXPECT_NEAR(std::abs(g - ref) / std::abs(ref), 0.0, 1e-10) << s;
      EXPECT_NEAR(std::abs(g - m.modalTransfer(s, modes)) / std::abs(ref), 0.0, 1e-4) << s;
    }
    double sum = 0.0;
    for (const auto& mode : modes) sum += mode.participation;
    EXPECT_NEAR(sum, 1.0, 1e-4);
  }
}

TEST(BeamModel, SeriesNearZeroAndOverflowSafety) {
  const BeamModel m = model(0.1, 1e-4);
  EXPECT_EQ(m.tipTransfer(C(0.0, 0.0)), C(1.0, 0.0));
  // h2 = (ρAl⁴/EI)(11/120 + μ/3 + j/2), and the branch switch is seamless.
  EXPECT_NEAR(m.h2(), m.tau2() * (11.0 / 120 + m.mu() / 3 + m.jp() / 2), 1e-15);
  const double lam_edge = 1e-3 / (1 + m.mu() + m.jp());
  const C s_in(0.0, std::sqrt(0.99 * lam_edge / m.tau2())),
      s_out(0.0, std::sqrt(1.01 * lam_edge / m.tau2()));
  EXPECT_NEAR(std::abs(m.tipTransfer(s_in) - threeByThree(m, s_in)), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(m.tipTransfer(s_out) - threeByThree(m, s_out)), 0.0, 1e-9);
  const C s(0.0, 0.01);
  EXPECT_NEAR(((1.0 / m.tipTransfer(s) - 1.0) / (s * s)).real(), m.h2(), 1e-8);
  for (C big : {C(1e6, 1e7), C(3.0, 1e12), C(1e100, 0.0)}) {
    const C g = m.tipTransfer(big);
    EXPECT_TRUE(std::isfinite(g.real()) && std::isfinite(g.imag())) << big;
  }
}

TEST(BeamModel, DerivativeMatchesFiniteDifferences) {
  const BeamModel m = model(0.1, 1e-4, 1e-4);
  for (C s : {C(0.2, 0.3), C(3.0, 10.0), C(32.0, 0.0), C(0.0, 0.02)}) {
    const double h = 1e-5 * std::max(1.0, std::abs(s));
    const C fd = (m.tipTransfer(s + h) - m.tipTransfer(s - h)) / (2.0 * h);
    EXPECT_NEAR(std::abs(m.tipTransferDerivative(s) - fd) / std::max(1e-3, std::abs(fd)), 0.0, 1e-6)
        << s;
  }
}

TEST(BeamModel, ZerosAreRootsOfTheNumeratorAndIndependentOfThePayload) {
  const BeamModel a = model(), b = model(0.3);
  const auto za = a.realZeros(5), zb = b.realZeros(5);
  ASSERT_EQ(za.size(), 5u);
  for (std::size_t i = 0; i < za.size(); ++i) {
    const C beta = za[i].g * std::exp(C(0.0, std::numbers::pi / 4));
    const C N = std::sin(beta) + std::sinh(beta);
    EXPECT_NEAR(std::abs(N) / std::abs(std::sinh(beta)), 0.0, 1e-14);
    EXPECT_NEAR(za[i].positive, za[i].g * za[i].g / std::sqrt(a.tau2()), 1e-10 * za[i].positive);
    EXPECT_NEAR(za[i].negative, -za[i].positive, 1e-10 * za[i].positive);
    EXPECT_NEAR(zb[i].positive, za[i].positive, 1e-10 * za[i].positive);
    EXPECT_LT(std::abs(b.tipTransfer(C(zb[i].positive, 0.0))), 1e-12);
  }
  // With damping the pair is σ₊ σ₋ = −g⁴/τ², σ₊ + σ₋ = c g⁴/τ².
  const BeamModel d = model(0.0, 0.0, 1e-3);
  const auto zd = d.realZeros(2);
  const double g4 = std::pow(zd[0].g, 4);
  EXPECT_NEAR(zd[0].positive * zd[0].negative, -g4 / d.tau2(), 1e-9 * g4 / d.tau2());
  EXPECT_NEAR(zd[0].positive + zd[0].negative, 1e-3 * g4 / d.tau2(), 1e-9);
  // Rotary inertia: one undamped zero pair on the imaginary axis, G_tip(jω_z) = 0.
  const BeamModel j = model(0.0, 1e-3);
  const auto wz = j.imaginaryZero();
  ASSERT_TRUE(wz.has_value());
  EXPECT_LT(std::abs(j.tipTransfer(C(0.0, *wz))), 1e-10);
  EXPECT_FALSE(a.imaginaryZero().has_value());
}

TEST(BeamModel, BadParametersAreRejectedEachWithItsMessage) {
  const std::pair<double ArmParams::*, const char*> fields[] = {
      {&ArmParams::E, "arm.E must be > 0 Pa, got -1"},
      {&ArmParams::rho, "arm.rho must be > 0 kg/m³, got -1"},
      {&ArmParams::b, "arm.b must be > 0 m, got -1"},
      {&ArmParams::h, "arm.h must be > 0 m, got -1"},
      {&ArmParams::l, "arm.l must be > 0 m, got -1"},
      {&ArmParams::M_p, "arm.M_p must be >= 0 kg, got -1"},
      {&ArmParams::J_p, "arm.J_p must be >= 0 kg·m², got -1"},
      {&ArmParams::c, "arm.c must be >= 0 s, got -1"}};
  for (const auto& [field, message] : fields) {
    ArmParams p;
    p.*field = -1.0;
    auto m = BeamModel::make(p);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().message, message);
  }
  ArmParams zero;
  zero.E = 0.0;
  EXPECT_EQ(BeamModel::make(zero).error().message, "arm.E must be > 0 Pa, got 0");
}

}  // namespace
