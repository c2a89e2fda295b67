// FOH (exact for piecewise-linear inputs) and Tustin (bilinear, second order).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <vector>

#include "flexteach/lti/state_space.hpp"

namespace flexteach::lti {
namespace {

StateSpace firstOrder(double a, double b) {
  return StateSpace{Eigen::MatrixXd::Constant(1, 1, -a), Eigen::VectorXd::Constant(1, b),
                    Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::VectorXd::Zero(1)};
}

Eigen::VectorXd samples(Eigen::Index n, double T, double (*f)(double)) {
  Eigen::VectorXd u(n);
  for (Eigen::Index k = 0; k < n; ++k) u(k) = f(static_cast<double>(k) * T);
  return u;
}

TEST(Foh, ExactOnARampFirstOrder) {
  // ẋ = −a x + b t from 0: x(t) = b [t/a − (1 − e^{−at})/a²].
  const double a = 30.0, b = 2.0, T = 0.01;
  auto d = discretize(firstOrder(a, b), T, Hold::kFoh);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->hold, Hold::kFoh);
  const Eigen::VectorXd u = samples(300, T, [](double t) { return t; });
  const Eigen::MatrixXd X = simulateStates(*d, u, Eigen::VectorXd::Zero(1));
  auto zoh = discretize(firstOrder(a, b), T, Hold::kZoh);
  ASSERT_TRUE(zoh);
  const Eigen::MatrixXd Xz = simulateStates(*zoh, u, Eigen::VectorXd::Zero(1));
  double worst = 0.0, worst_zoh = 0.0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double t = static_cast<double>(k) * T;
    const double want = b * (t / a + std::expm1(-a * t) / (a * a));
    worst = std::max(worst, std::abs(X(0, k) - want));
    worst_zoh = std::max(worst_zoh, std::abs(Xz(0, k) - want));
  }
  EXPECT_LT(worst, 1e-15);
  // ZOH lags the ramp by about T/2: its error tends to (b/a)·T/2.
  EXPECT_NEAR(worst_zoh, b / a * T / 2.0, 0.1 * b / a * T / 2.0);
}

TEST(Foh, ExactOnARampOscillator) {
  // G = ω²/(s² + 2ζω s + ω²) with u = t: x1 = t − 2ζ/ω + e^{−σt}[(2ζ/ω) cos ω_d t +
  // ((2ζ² − 1)/ω_d) sin ω_d t], x2 = ẋ1 = 1 − e^{−σt}(cos ω_d t + σ/ω_d sin ω_d t).
  const double w = 40.0, z = 0.1, sigma = z * w, wd = w * std::sqrt(1.0 - z * z), T = 2.5e-3;
  StateSpace s;
  s.A.resize(2, 2);
  s.A << 0.0, 1.0, -w * w, -2.0 * z * w;
  s.B = Eigen::Vector2d(0.0, w * w);
  s.C = Eigen::MatrixXd::Identity(2, 2);
  s.D = Eigen::VectorXd::Zero(2);
  auto d = discretize(s, T, Hold::kFoh);
  ASSERT_TRUE(d) << d.error().message;
  const Eigen::VectorXd u = samples(800, T, [](double t) { return t; });
  const Eigen::MatrixXd Y = simulateOutputs(*d, u, Eigen::Vector2d::Zero());
  double worst_p = 0.0, worst_v = 0.0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double t = static_cast<double>(k) * T, e = std::exp(-sigma * t);
    const double c = std::cos(wd * t), sn = std::sin(wd * t);
    const double p = t - 2.0 * z / w + e * (2.0 * z / w * c + (2.0 * z * z - 1.0) / wd * sn);
    const double v = 1.0 - e * (c + sigma / wd * sn);
    worst_p = std::max(worst_p, std::abs(Y(0, k) - p));
    worst_v = std::max(worst_v, std::abs(Y(1, k) - v));
  }
  EXPECT_LT(worst_p, 1e-14);
  EXPECT_LT(worst_v, 1e-13);
}

TEST(Foh, StepPartMatchesZoh) {
  // For a constant input FOH and ZOH coincide: B0 + B1 (FOH) = B0 (ZOH), same Ad.
  StateSpace s;
  s.A.resize(3, 3);
  s.A << -1.0, 2.0, 0.0, -3.0, -0.5, 1.0, 0.0, -4.0, -2.0;
  s.B = Eigen::Vector3d(1.0, -1.0, 0.5);
  s.C = Eigen::MatrixXd::Ones(1, 3);
  s.D = Eigen::VectorXd::Zero(1);
  auto f = discretize(s, 0.1, Hold::kFoh);
  auto z = discretize(s, 0.1, Hold::kZoh);
  ASSERT_TRUE(f && z);
  EXPECT_LT((f->Ad - z->Ad).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((f->B0 + f->B1 - z->B0).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Tustin, IsTheBilinearTransform) {
  // C (zI − Ad)⁻¹ (B0 + z B1) + D = G((2/T)(z − 1)/(z + 1)) on the unit circle.
  const TransferFunction g{Polynomial({5.0, 2.0, 3.0, 0.5}), Polynomial({8.0, 6.0, 4.0, 2.0})};
  auto ss = toStateSpace(g);
  ASSERT_TRUE(ss);
  const double T = 0.05;
  auto d = discretize(*ss, T, Hold::kTustin);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->hold, Hold::kTustin);
  for (double theta : {0.0, 0.1, 1.0, 2.5, 3.0}) {
    const Complex zz = std::polar(1.0, theta);
    const Eigen::MatrixXcd M = zz * Eigen::MatrixXcd::Identity(3, 3) - d->Ad.cast<Complex>();
    const Eigen::VectorXcd rhs = d->B0.cast<Complex>() + zz * d->B1.cast<Complex>();
    const Complex got = (d->C.cast<Complex>() * M.fullPivLu().solve(rhs))(0) + d->D(0);
    const Complex want = g.evaluate(2.0 / T * (zz - 1.0) / (zz + 1.0));
    EXPECT_LE(std::abs(got - want), 1e-13 * std::max(1.0, std::abs(want))) << theta;
  }
}

TEST(Tustin, SecondOrderConvergence) {
  // ẋ = −a x + u, u = sin ωt from 0: x(t) = (a sin ωt − ω cos ωt + ω e^{−at})/(a² + ω²).
  // The largest error over [0, 1] s falls by ~4 per halving of T.
  const double a = 2.0, w = 3.0;
  std::vector<double> errors;
  for (double T : {0.02, 0.01, 0.005, 0.0025}) {
    auto d = discretize(firstOrder(a, 1.0), T, Hold::kTustin);
    ASSERT_TRUE(d);
    const auto n = static_cast<Eigen::Index>(std::lround(1.0 / T)) + 1;
    Eigen::VectorXd u(n);
    for (Eigen::Index k = 0; k < n; ++k) u(k) = std::sin(w * static_cast<double>(k) * T);
    const Eigen::MatrixXd Y = simulateOutputs(*d, u, Eigen::VectorXd::Zero(1));
    double worst = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * T;
      const double want =
          (a * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-a * t)) / (a * a + w * w);
      worst = std::max(worst, std::abs(Y(0, k) - want));
    }
    errors.push_back(worst);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double ratio = errors[i - 1] / errors[i];
    EXPECT_GT(ratio, 3.7) << i;
    EXPECT_LT(ratio, 4.3) << i;
  }
  EXPECT_LT(errors.back(), 1e-5);
}

TEST(Tustin, PreservesTheDcGain) {
  // The continuous steady state x* = −A⁻¹ B (here (1, 0)) is a fixed point of the recursion:
  // (I − Ad) x* = B0 + B1.
  StateSpace s;
  s.A.resize(2, 2);
  s.A << 0.0, 1.0, -1600.0, -8.0;
  s.B = Eigen::Vector2d(0.0, 1600.0);
  s.C = Eigen::MatrixXd::Identity(2, 2);
  s.D = Eigen::VectorXd::Zero(2);
  auto d = discretize(s, 1e-3, Hold::kTustin);
  ASSERT_TRUE(d);
  const Eigen::Vector2d xs(1.0, 0.0);
  const Eigen::Vector2d residual = xs - d->Ad * xs - (d->B0 + d->B1);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Tustin, SingularPencilIsAnError) {
  // A = 2/T makes I − A T/2 singular.
  auto d = discretize(firstOrder(-2000.0, 1.0), 1e-3, Hold::kTustin);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(d.error().message.find("singular"), std::string::npos) << d.error().message;
}

TEST(Discretize, OrderZeroSystemIsADirectFeedthrough) {
  StateSpace s{Eigen::MatrixXd(0, 0), Eigen::VectorXd(0), Eigen::MatrixXd(1, 0),
               Eigen::VectorXd::Constant(1, 2.0)};
  for (Hold h : {Hold::kZoh, Hold::kFoh, Hold::kTustin}) {
    auto d = discretize(s, 1e-3, h);
    ASSERT_TRUE(d) << d.error().message;
    const Eigen::MatrixXd Y =
        simulateOutputs(*d, Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::VectorXd(0));
    ASSERT_EQ(Y.cols(), 3);
    EXPECT_EQ(Y(0, 2), 6.0);
  }
}

}  // namespace
}  // namespace flexteach::lti
