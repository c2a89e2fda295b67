// toStateSpace and the exact ZOH discretisation against analytic solutions of ẋ = Ax + Bu.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "flexteach/lti/state_space.hpp"

namespace flexteach::lti {
namespace {

// Damped oscillator ẋ1 = x2, ẋ2 = −ω² x1 − 2ζω x2 + ω² u (0 < ζ < 1) and its closed-form
// solution for constant u from x(0) = (p0, v0).
struct Oscillator {
  double w = 40.0, z = 0.1;
  [[nodiscard]] StateSpace system() const {
    StateSpace s;
    s.A.resize(2, 2);
    s.A << 0.0, 1.0, -w * w, -2.0 * z * w;
    s.B.resize(2);
    s.B << 0.0, w * w;
    s.C = Eigen::MatrixXd::Identity(2, 2);
    s.D = Eigen::VectorXd::Zero(2);
    return s;
  }
  [[nodiscard]] Eigen::Vector2d solution(double t, double p0, double v0, double u) const {
    // e = p − u obeys the free equation: e(t) = e^{−σt}(e0 cos ω_d t + (v0 + σ e0)/ω_d sin ω_d t).
    const double sigma = z * w, wd = w * std::sqrt(1.0 - z * z);
    const double e0 = p0 - u, ex = std::exp(-sigma * t), c = std::cos(wd * t), s = std::sin(wd * t);
    const double a = e0, b = (v0 + sigma * e0) / wd;
    const double e = ex * (a * c + b * s);
    const double de = ex * ((-sigma * a + wd * b) * c + (-sigma * b - wd * a) * s);
    return {u + e, de};
  }
};

TEST(ToStateSpace, RealisesTheTransferFunction) {
  // G = (3s² + 2s + 5)/(2s³ + 4s² + 6s + 8) and a biproper one, plain and balanced (ω = 7).
  const TransferFunction strict{Polynomial({5.0, 2.0, 3.0}), Polynomial({8.0, 6.0, 4.0, 2.0})};
  const TransferFunction bi{Polynomial({1.0, 0.5, 0.0, 4.0}), Polynomial({8.0, 6.0, 4.0, 2.0})};
  for (const TransferFunction* g : {&strict, &bi}) {
    for (double w : {1.0, 7.0}) {
      auto ss = toStateSpace(*g, w);
      ASSERT_TRUE(ss) << ss.error().message;
      ASSERT_TRUE(ss->validate());
      ASSERT_EQ(ss->order(), 3);
      for (Complex s :
           {Complex(0.0, 0.0), Complex(0.3, 1.0), Complex(-2.0, 5.0), Complex(0.0, 40.0)}) {
        const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(3, 3) - ss->A.cast<Complex>();
        const Eigen::VectorXcd x = M.fullPivLu().solve(ss->B.cast<Complex>());
        const Complex got = (ss->C.cast<Complex>() * x)(0) + ss->D(0);
        EXPECT_LE(std::abs(got - g->evaluate(s)), 1e-14 * std::max(1.0, std::abs(g->evaluate(s))))
            << "s = " << s << ", ω = " << w;
      }
    }
  }
  auto plain = toStateSpace(strict);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->A(0, 1), 1.0);  // the textbook chain x = [v, v′, v″]
  EXPECT_EQ(plain->B(2), 1.0);
  EXPECT_EQ(plain->A(2, 0), -4.0);
  EXPECT_EQ(plain->D(0), 0.0);
  auto constant =
      toStateSpace(TransferFunction{Polynomial::constant(3.0), Polynomial::constant(2.0)});
  ASSERT_TRUE(constant);
  EXPECT_EQ(constant->order(), 0);
  EXPECT_EQ(constant->D(0), 1.5);
}

TEST(ToStateSpace, Errors) {
  auto improper =
      toStateSpace(TransferFunction{Polynomial({0.0, 0.0, 1.0}), Polynomial({1.0, 1.0})});
  ASSERT_FALSE(improper);
  EXPECT_EQ(improper.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(improper.error().message.find("proper"), std::string::npos);
  EXPECT_FALSE(toStateSpace(TransferFunction{Polynomial::constant(1.0), Polynomial()}));
  EXPECT_FALSE(toStateSpace(TransferFunction{
      Polynomial::constant(1.0), Polynomial({1.0, std::numeric_limits<double>::infinity()})}));
  EXPECT_FALSE(
      toStateSpace(TransferFunction{Polynomial::constant(1.0), Polynomial({1.0, 1.0})}, 0.0));
}

TEST(Zoh, ScalarSystemMatchesClosedForm) {
  // ẋ = −a x + b u: Ad = e^{−aT}, B0 = b (1 − e^{−aT})/a.
  for (double a : {1e-3, 1.0, 1e3}) {
    for (double T : {1e-4, 0.25, 2.0}) {
      StateSpace s{Eigen::MatrixXd::Constant(1, 1, -a), Eigen::VectorXd::Constant(1, 2.0),
                   Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::VectorXd::Zero(1)};
      auto d = discretize(s, T, Hold::kZoh);
      ASSERT_TRUE(d) << d.error().message;
      EXPECT_NEAR(d->Ad(0, 0), std::exp(-a * T), 1e-15);
      EXPECT_NEAR(d->B0(0), -2.0 * std::expm1(-a * T) / a, 1e-15 * std::max(1.0, T));
      EXPECT_EQ(d->B1(0), 0.0);
      EXPECT_EQ(d->T, T);
      EXPECT_EQ(d->hold, Hold::kZoh);
    }
  }
}

TEST(Zoh, OscillatorSingleStepMatchesAnalyticSolution) {
  const Oscillator osc;
  for (double T : {1e-4, 2.5e-3, 0.05, 0.4}) {
    auto d = discretize(osc.system(), T, Hold::kZoh);
    ASSERT_TRUE(d) << d.error().message;
    const Eigen::Vector2d x0(0.3, -2.0);
    const double u = 1.7;
    const Eigen::Vector2d got = d->Ad * x0 + d->B0 * u;
    const Eigen::Vector2d want = osc.solution(T, x0(0), x0(1), u);
    // Padé with scaling and squaring: rounding grows with ‖A T‖ (~640 at T = 0.4 s).
    const double scale = std::max(1.0, osc.system().A.norm() * T);
    EXPECT_NEAR(got(0), want(0), 1e-15 * scale + 1e-15) << T;
    EXPECT_NEAR(got(1), want(1), 4e-14 * scale) << T;
  }
}

TEST(Zoh, RecursionOverManySamplesStaysOnTheAnalyticSolution) {
  // 4000 steps of a constant input: x_k = x(kT) exactly, so the recursion's only error is the
  // accumulated rounding of Ad.
  const Oscillator osc;
  const double T = 2.5e-4;
  auto d = discretize(osc.system(), T, Hold::kZoh);
  ASSERT_TRUE(d);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(4000, 1.0);
  const Eigen::MatrixXd X = simulateStates(*d, u, Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(X.rows(), 2);
  ASSERT_EQ(X.cols(), 4000);
  double worst_p = 0.0, worst_v = 0.0;
  for (Eigen::Index k = 0; k < X.cols(); ++k) {
    const Eigen::Vector2d want = osc.solution(static_cast<double>(k) * T, 0.0, 0.0, 1.0);
    worst_p = std::max(worst_p, std::abs(X(0, k) - want(0)));
    worst_v = std::max(worst_v, std::abs(X(1, k) - want(1)));
  }
  EXPECT_LT(worst_p, 1e-13);
  EXPECT_LT(worst_v, 1e-11);  // velocities are ~ω = 40 times larger
  const Eigen::MatrixXd Y = simulateOutputs(*d, u, Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(Y.rows(), 2);
  EXPECT_LT((Y - X).cwiseAbs().maxCoeff(), 1e-15);  // C = I, D = 0
}

TEST(Zoh, StepResponseOfATransferFunction) {
  // G = (s + 3)/(s + 1): y_k = 3 − 2 e^{−kT} for u ≡ 1 (y_0 = G(∞) = 1 through D).
  auto ss = toStateSpace(TransferFunction{Polynomial({3.0, 1.0}), Polynomial({1.0, 1.0})});
  ASSERT_TRUE(ss);
  const double T = 0.01;
  auto d = discretize(*ss, T, Hold::kZoh);
  ASSERT_TRUE(d);
  const Eigen::MatrixXd Y =
      simulateOutputs(*d, Eigen::VectorXd::Ones(500), Eigen::VectorXd::Zero(1));
  ASSERT_EQ(Y.cols(), 500);
  for (Eigen::Index k = 0; k < 500; ++k)
    EXPECT_NEAR(Y(0, k), 3.0 - 2.0 * std::exp(-static_cast<double>(k) * T), 1e-13) << k;
}

TEST(Discretize, Errors) {
  const StateSpace good = Oscillator().system();
  for (double T : {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    for (Hold h : {Hold::kZoh, Hold::kFoh, Hold::kTustin}) {
      auto d = discretize(good, T, h);
      ASSERT_FALSE(d) << T;
      EXPECT_EQ(d.error().code, ErrorCode::kInvalidArgument);
      EXPECT_NE(d.error().message.find("T"), std::string::npos) << d.error().message;
    }
  }
  StateSpace bad = good;
  bad.A.resize(2, 3);
  bad.A.setZero();
  EXPECT_NE(discretize(bad, 1e-3, Hold::kZoh).error().message.find("square"), std::string::npos);
  bad = good;
  bad.B.resize(3);
  bad.B.setZero();
  EXPECT_NE(discretize(bad, 1e-3, Hold::kZoh).error().message.find("B"), std::string::npos);
  bad = good;
  bad.C.resize(1, 3);
  bad.C.setZero();
  EXPECT_NE(discretize(bad, 1e-3, Hold::kZoh).error().message.find("C"), std::string::npos);
  bad = good;
  bad.D.resize(1);
  EXPECT_NE(discretize(bad, 1e-3, Hold::kZoh).error().message.find("D"), std::string::npos);
  bad = good;
  bad.A(1, 0) = std::numeric_limits<double>::quiet_NaN();
  auto nan = discretize(bad, 1e-3, Hold::kFoh);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("A(1,0)"), std::string::npos) << nan.error().message;
}

TEST(Simulate, InconsistentSizesGiveEmptyResultAndEmptyInputIsFine) {
  auto d = discretize(Oscillator().system(), 1e-3, Hold::kZoh);
  ASSERT_TRUE(d);
  EXPECT_EQ(simulateStates(*d, Eigen::VectorXd::Ones(5), Eigen::VectorXd::Zero(3)).size(), 0);
  EXPECT_EQ(simulateOutputs(*d, Eigen::VectorXd::Ones(5), Eigen::VectorXd::Zero(1)).size(), 0);
  const Eigen::MatrixXd X = simulateStates(*d, Eigen::VectorXd(), Eigen::VectorXd::Zero(2));
  EXPECT_EQ(X.rows(), 2);
  EXPECT_EQ(X.cols(), 0);
}

}  // namespace
}  // namespace flexteach::lti
