// Frequency responses against closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "flexteach/lti/frequency_response.hpp"

namespace flexteach::lti {
namespace {

using C = std::complex<double>;

// First-order lag a/(s + a): one state, ẋ = −a x + a u, y = x.
StateSpace lag(double a) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -a);
  s.B = Eigen::VectorXd::Constant(1, a);
  s.C = Eigen::MatrixXd::Identity(1, 1);
  s.D = Eigen::VectorXd::Zero(1);
  return s;
}

TEST(ContinuousResponse, EqualsTheTransferFunctionOfALag) {
  const double a = 30.0;
  for (double w : {0.0, 1.0, 30.0, 1e3}) {
    const auto g = continuousResponse(lag(a), w);
    ASSERT_TRUE(g) << g.error().message;
    const C expected = a / (C(0.0, w) + a);
    EXPECT_NEAR(std::abs((*g)(0) - expected), 0.0, 1e-15 * std::abs(expected)) << w;
  }
}

TEST(DiscreteResponse, EqualsTheZohTransferFunctionOfALag) {
  // ZOH of a/(s + a): G_d(z) = (1 − e^{−aT}) / (z − e^{−aT}).
  const double a = 30.0, T = 1e-3;
  const auto d = discretize(lag(a), T, Hold::kZoh);
  ASSERT_TRUE(d);
  const double p = std::exp(-a * T);
  for (double w : {0.0, 5.0, 300.0, 3000.0}) {
    const auto g = discreteResponse(*d, w);
    ASSERT_TRUE(g) << g.error().message;
    const C z = std::polar(1.0, w * T);
    const C expected = (1.0 - p) / (z - p);
    EXPECT_NEAR(std::abs((*g)(0) - expected), 0.0, 1e-13 * std::abs(expected)) << w;
  }
}

TEST(DiscreteResponse, RefusesAFrequencyAtAPole) {
  // An integrator ẋ = u has Ad = 1: z = e^{j0} = 1 is its pole.
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(1, 1);
  s.B = Eigen::VectorXd::Ones(1);
  s.C = Eigen::MatrixXd::Identity(1, 1);
  s.D = Eigen::VectorXd::Zero(1);
  const auto d = discretize(s, 1e-3, Hold::kZoh);
  ASSERT_TRUE(d);
  const auto g = discreteResponse(*d, 0.0);
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().code, ErrorCode::kInfeasible);
  EXPECT_FALSE(discreteResponse(*d, std::nan("")));
}

}  // namespace
}  // namespace flexteach::lti
