#include "flexteach/analysis/belt_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace flexteach::analysis {
namespace {

TEST(Spikes, ClustersAndWindows) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1001, 0.0, 1.0);  // dt = 1 ms
  Eigen::VectorXd dev = Eigen::VectorXd::Zero(1001);
  dev[50] = 2.0;   // after the switch at 0.04
  dev[60] = -3.0;  // same cluster (second switch at 0.05)
  dev[500] = 1.5;  // isolated switch at 0.45
  dev[700] = 9.0;  // outside every window
  const std::vector<trajectory::Switch> sw = {{0.04, 10}, {0.05, -20}, {0.45, 5}};
  const auto spikes = findSpikes(t, dev, sw, 0.1);
  ASSERT_EQ(spikes.size(), 2u);
  EXPECT_EQ(spikes[0].switch_count, 2);
  EXPECT_DOUBLE_EQ(spikes[0].delta_a, -10);
  EXPECT_DOUBLE_EQ(spikes[0].peak, -3.0);
  EXPECT_NEAR(spikes[0].t_peak, 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(spikes[0].max, 2.0);
  EXPECT_DOUBLE_EQ(spikes[0].peak_to_peak, 5.0);
  EXPECT_EQ(spikes[1].switch_count, 1);
  EXPECT_DOUBLE_EQ(spikes[1].peak, 1.5);
  EXPECT_FALSE(spikes[1].predicted_peak.has_value());
}

TEST(Residual, EnvelopeBoundsTheFreeVibration) {
  auto m = belt::makeBeltModel(belt::BeltParams{});
  ASSERT_TRUE(m);
  // A state made of the belt mode only: x0 = 2 Re(v), v the belt eigenvector.
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(m->physical.A);
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < 4; ++i) {
    if (std::abs(es.eigenvalues()[i] - m->belt_pole) < 1e-6 * std::abs(m->belt_pole)) j = i;
  }
  const Eigen::Vector4d x0 = 2.0 * es.eigenvectors().col(j).real() * 1e-3;
  const double env = residualEnvelope(*m, x0);
  // Over one period the free load vibration peaks between env·e^{−σ·period} and env.
  const double sigma = -m->belt_pole.real(), period = 2 * M_PI / m->belt_pole.imag();
  double peak = 0;
  for (int i = 0; i <= 400; ++i) {
    const double t = period * i / 400.0;
    peak = std::max(peak, std::abs(((m->physical.A * t).exp() * x0)[2]));
  }
  EXPECT_LE(peak, env * (1 + 1e-9));
  EXPECT_GE(peak, env * std::exp(-sigma * period) * (1 - 1e-9));
  // A rigid-body state has no belt-mode content.
  EXPECT_NEAR(residualEnvelope(*m, Eigen::Vector4d(1e-3, 0, 1e-3, 0)) / 1e-3, 0.0, 0.05);
}

TEST(Residual, HoldIndexAndSettling) {
  Eigen::VectorXd u(6);
  u << 0, 1, 2, 3, 3 + 1e-12, 3;
  EXPECT_EQ(holdIndex(u, 3.0), 3);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(6, 0, 5);
  Eigen::VectorXd e(6);
  e << -1, -0.5, 0.01, -2e-3, 5e-4, 5e-6;
  const auto s = settlingTimes(t, e, {1e-3, 1e-4, 1e-5, 1e-7});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(*s[0].time, 4.0);
  EXPECT_DOUBLE_EQ(*s[1].time, 5.0);
  EXPECT_DOUBLE_EQ(*s[2].time, 5.0);
  EXPECT_FALSE(s[3].time.has_value());
}

TEST(Spikes, IdealDevGivesThePrediction) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  Eigen::VectorXd dev = Eigen::VectorXd::Zero(11), ideal = Eigen::VectorXd::Zero(11);
  dev[3] = 1.0;
  ideal[2] = -0.5;
  ideal[4] = 0.9;
  const auto spikes = findSpikes(t, dev, {{0.15, 1.0}}, 0.5, &ideal);
  ASSERT_EQ(spikes.size(), 1u);
  EXPECT_DOUBLE_EQ(*spikes[0].predicted_peak, 0.9);
}

}  // namespace
}  // namespace flexteach::analysis
