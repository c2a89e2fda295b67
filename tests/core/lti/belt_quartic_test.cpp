// The belt drive's quartic Q(s) (docs/design.md §4, paper case): roots against an independent
// long-double Bairstow factorisation, step responses against the initial- and final-value
// theorems, and the ZOH recursion against the step-response superposition.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexteach/lti/state_space.hpp"
#include "flexteach/lti/transfer_function.hpp"

namespace flexteach::lti {
namespace {

struct Belt {
  double Kp = 15.0, Kv = 0.0023, JM = 1.5e-5, JL = 2.0e-5, KL = 51.3, DL = 5.2355e-4;
  [[nodiscard]] std::vector<double> q() const {  // ascending a0 … a4
    return {KL * Kp * Kv, Kp * Kv * DL + KL * Kv + KL * DL,
            Kp * Kv * JL + KL * JM + Kv * DL + JL * KL, Kv * JL + DL * JM, JM * JL};
  }
  [[nodiscard]] TransferFunction load() const {
    return {Polynomial::constant(Kp * Kv * KL), Polynomial(q())};
  }
  [[nodiscard]] TransferFunction motor() const {
    return {Polynomial({Kp * Kv * KL, Kp * Kv * DL, Kp * Kv * JL}), Polynomial(q())};
  }
};

using LD = long double;

// Q = (s² + u s + v)(q2 s² + q1 s + q0) + r1 s + r0 by long division.
void divide(const std::vector<LD>& a, LD u, LD v, LD q[3], LD r[2]) {
  q[2] = a[4];
  q[1] = a[3] - u * q[2];
  q[0] = a[2] - u * q[1] - v * q[2];
  r[1] = a[1] - u * q[0] - v * q[1];
  r[0] = a[0] - v * q[0];
}

TEST(BeltQuartic, RootsAgreeWithIndependentBairstowFactorisation) {
  const Belt belt;
  const std::vector<double> a = belt.q();
  const std::vector<LD> al(a.begin(), a.end());
  // Newton on the remainder (r1, r0) in long double, started at the undamped belt mode
  // Ω² = K_L (1/J_M + 1/J_L), finite-difference Jacobian.
  LD u = 0.0L, v = static_cast<LD>(belt.KL * (1.0 / belt.JM + 1.0 / belt.JL));
  LD q[3], r[2];
  for (int it = 0; it < 60; ++it) {
    divide(al, u, v, q, r);
    const LD hu = 1e-7L * std::sqrt(v), hv = 1e-7L * v;
    LD qp[3], rp[2], qm[3], rm[2], J[2][2];
    divide(al, u + hu, v, qp, rp);
    divide(al, u - hu, v, qm, rm);
    J[0][0] = (rp[1] - rm[1]) / (2 * hu);
    J[1][0] = (rp[0] - rm[0]) / (2 * hu);
    divide(al, u, v + hv, qp, rp);
    divide(al, u, v - hv, qm, rm);
    J[0][1] = (rp[1] - rm[1]) / (2 * hv);
    J[1][1] = (rp[0] - rm[0]) / (2 * hv);
    const LD det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    u -= (J[1][1] * r[1] - J[0][1] * r[0]) / det;
    v -= (-J[1][0] * r[1] + J[0][0] * r[0]) / det;
  }
  divide(al, u, v, q, r);
  ASSERT_LT(std::abs(static_cast<double>(r[0])), 1e-15 * a[0]);

  // The pair from s² + u s + v, the real roots from the quotient (stable quadratic formula).
  const LD im = std::sqrt(4 * v - u * u) / 2;
  const LD disc = q[1] * q[1] - 4 * q[2] * q[0];
  ASSERT_GT(disc, 0.0L);  // P1's case: two real rigid-body poles
  const LD qq = -(q[1] + std::sqrt(disc)) / 2;
  std::vector<Complex> want = {{static_cast<double>(qq / q[2]), 0.0},
                               {static_cast<double>(-u / 2), -static_cast<double>(im)},
                               {static_cast<double>(-u / 2), static_cast<double>(im)},
                               {static_cast<double>(q[0] / qq), 0.0}};
  std::sort(want.begin(), want.end(), [](Complex x, Complex y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });

  auto got = Polynomial(a).roots();
  ASSERT_TRUE(got) << got.error().message;
  ASSERT_EQ(got->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LE(std::abs((*got)[i] - want[i]), 1e-13 * std::abs(want[i]))
        << "got " << (*got)[i] << " want " << want[i];
  }
  // The belt mode: near 390 Hz and lightly damped (docs/design.md §2).
  const Complex belt_pole = want[1].imag() != 0.0 ? want[2] : want[3];
  EXPECT_NEAR(std::abs(belt_pole) / (2.0 * M_PI), 390.0, 10.0);
  EXPECT_NEAR(-belt_pole.real() / std::abs(belt_pole), 0.02, 0.01);
}

TEST(BeltQuartic, StepResponsesObeyInitialAndFinalValueTheorems) {
  const Belt belt;
  // G_L has relative degree 4: s … s‴ start at 0 and s⁗(0+) = lim s⁴ G_L = Kp Kv K_L / a4.
  auto load = stepResponse(belt.load());
  ASSERT_TRUE(load) << load.error().message;
  EXPECT_NEAR(load->dc_gain, 1.0, 1e-15);
  EXPECT_NEAR(load->value(0.0), 0.0, 1e-13);
  EXPECT_NEAR(load->value(0.0, 1), 0.0, 1e-11);
  EXPECT_NEAR(load->value(0.0, 2), 0.0, 1e-8);  // modal terms of ~1e3 cancel
  EXPECT_NEAR(load->value(0.0, 3), 0.0, 1e-5);  // terms of ~1e6
  const double s4 = belt.Kp * belt.Kv * belt.KL / belt.q()[4];
  EXPECT_NEAR(load->value(0.0, 4), s4, 1e-10 * s4);
  EXPECT_NEAR(load->value(20.0), 1.0, 1e-13);
  // G_M has relative degree 2: s″(0+) = Kp Kv J_L / a4 = Kp Kv / J_M.
  auto motor = stepResponse(belt.motor());
  ASSERT_TRUE(motor) << motor.error().message;
  EXPECT_NEAR(motor->value(0.0), 0.0, 1e-13);
  EXPECT_NEAR(motor->value(0.0, 1), 0.0, 1e-10);
  const double s2 = belt.Kp * belt.Kv / belt.JM;
  EXPECT_NEAR(motor->value(0.0, 2), s2, 1e-10 * s2);
  EXPECT_NEAR(motor->value(20.0), 1.0, 1e-13);
}

TEST(BeltQuartic, ZohRecursionMatchesStepResponseSamples) {
  // u ≡ 1 held: the ZOH recursion's outputs are the step response at kT exactly.
  const Belt belt;
  const std::vector<double> a = belt.q();
  const double omega = std::pow(a[0] / a[4], 0.25);  // geometric mean of the pole magnitudes
  auto ss = toStateSpace(belt.load(), omega);
  ASSERT_TRUE(ss) << ss.error().message;
  const double T = 2.5e-4;
  auto d = discretize(*ss, T, Hold::kZoh);
  ASSERT_TRUE(d);
  auto sr = stepResponse(belt.load());
  ASSERT_TRUE(sr);
  const Eigen::Index N = 2400;  // 0.6 s
  const Eigen::MatrixXd Y = simulateOutputs(*d, Eigen::VectorXd::Ones(N), Eigen::VectorXd::Zero(4));
  double worst = 0.0;
  for (Eigen::Index k = 0; k < N; ++k)
    worst = std::max(worst, std::abs(Y(0, k) - sr->value(static_cast<double>(k) * T)));
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace flexteach::lti
