// The belt evaluation kernel (issue 21.1): motor limits, the error band, the settling rule and
// the metrics accumulator, against hand-computed or closed-form values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexteach/analysis/belt_accumulator.hpp"
#include "flexteach/analysis/motor_limits.hpp"

namespace flexteach::analysis {
namespace {

BeltMetrics peaks() {
  BeltMetrics m;
  m.taught_max_abs_velocity = 10.0;
  m.motor_max_velocity = 12.0;
  m.taught_max_abs_acceleration = 300.0;
  m.motor_max_abs_acceleration = 200.0;
  m.motor_max_abs_torque = 0.5;
  return m;
}

TEST(MotorLimits, AtEachLimitPasses) {
  trajectory::MotorLimits lim;
  lim.velocity = 12.0;       // the simulated motor's peak
  lim.acceleration = 300.0;  // the taught data's peak
  lim.torque = 0.5;
  EXPECT_TRUE(checkMotorLimits(lim, peaks()).empty());
  EXPECT_TRUE(checkMotorLimits(trajectory::MotorLimits{}, peaks()).empty());
}

TEST(MotorLimits, OverEachLimitNamesItsPeak) {
  trajectory::MotorLimits lim;
  lim.velocity = 11.0;
  lim.acceleration = 250.0;
  lim.torque = 0.4;
  const auto v = checkMotorLimits(lim, peaks());
  ASSERT_EQ(v.size(), 3U);
  EXPECT_EQ(v[0].quantity, MotorQuantity::kVelocity);
  EXPECT_EQ(v[0].value, 12.0);  // the larger of taught 10 and simulated 12
  EXPECT_EQ(v[0].taught, 10.0);
  EXPECT_EQ(v[0].simulated, 12.0);
  EXPECT_EQ(v[0].limit, 11.0);
  EXPECT_EQ(v[1].quantity, MotorQuantity::kAcceleration);
  EXPECT_EQ(v[1].value, 300.0);
  EXPECT_EQ(v[2].quantity, MotorQuantity::kTorque);
  EXPECT_EQ(v[2].value, 0.5);
  EXPECT_EQ(v[2].limit, 0.4);
  // Only the one that is over.
  trajectory::MotorLimits torque_only;
  torque_only.torque = 0.4;
  ASSERT_EQ(checkMotorLimits(torque_only, peaks()).size(), 1U);
}

TEST(ErrorBand, GridAndInterpolatedEdges) {
  // Within where residual <= 0.5 × uncompensated: errors −0.2 … 0.2, within at −0.1, 0, 0.1.
  const std::vector<double> e{-0.2, -0.1, 0.0, 0.1, 0.2};
  const std::vector<double> unc{1.0, 1.0, 1.0, 1.0, 1.0};
  const std::vector<double> res{0.9, 0.3, 0.0, 0.4, 0.7};
  const auto g = errorBand(e, res, unc, 0.5, BandEdge::kGridPoint);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->low, -0.1);
  EXPECT_EQ(g->high, 0.1);
  EXPECT_FALSE(g->low_at_edge || g->high_at_edge);
  const auto i = errorBand(e, res, unc, 0.5, BandEdge::kInterpolated);
  ASSERT_TRUE(i);
  // Margin 0.5 − res: 0.2 at −0.1, −0.4 at −0.2: zero at −0.1 − 0.1·(0.2/0.6).
  EXPECT_NEAR(i->low, -0.1 - 0.1 / 3.0, 1e-15);
  // 0.1 at 0.1, −0.2 at 0.2: zero at 0.1 + 0.1/3.
  EXPECT_NEAR(i->high, 0.1 + 0.1 / 3.0, 1e-15);
  // The whole grid within: the edges are the grid's, flagged.
  const auto all = errorBand(e, std::vector<double>(5, 0.1), unc, 0.5, BandEdge::kInterpolated);
  ASSERT_TRUE(all);
  EXPECT_EQ(all->low, -0.2);
  EXPECT_EQ(all->high, 0.2);
  EXPECT_TRUE(all->low_at_edge && all->high_at_edge);
  // Not even the nominal plant.
  EXPECT_FALSE(errorBand(e, std::vector<double>(5, 0.6), unc, 0.5, BandEdge::kGridPoint));
}

TEST(Settling, TheRuleForHoldingU) {
  EXPECT_FALSE(needsHeldSettling(0.5e-4, 1e-4));
  EXPECT_TRUE(needsHeldSettling(0.51e-4, 1e-4));
  // No belt mode (an empty projector): the bound is the offset plus the stretch.
  const BeltSample end{1.0, 0.0, 0.0, -2e-5, 3e-5};
  EXPECT_DOUBLE_EQ(settleBound(ResidualProjector{}, end, 1.0), 5e-5);
}

// A first-order load e(t) = e0·exp(−t/τ) sampled at t = kT, fed in uneven chunks: it settles to
// a tolerance after the last sample with |e| > tol, t_s = τ·ln(e0/tol) rounded up to a sample.
TEST(BeltMetricsAccumulator, SettlingOfAFirstOrderResponse) {
  const double T = 1e-3, tau = 0.05, e0 = 0.1;
  const Eigen::Index n = 2000;
  const std::vector<double> tol{1e-3, 1e-4};
  std::vector<double> u(n, 1.0), e(n), zero(n, 0.0), pos(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    e[k] = e0 * std::exp(-static_cast<double>(k) * T / tau);
    pos[k] = 1.0 + e[k];
  }
  u[0] = 0.5;  // u moves at sample 0 only: holds from sample 1
  BeltMetricsAccumulator acc({1.0, 1.0, T, n, 700, {}, 0.0, false, tol});
  for (Eigen::Index k0 = 0, c = 1; k0 < n; k0 += c, c = c * 3 + 1) {
    const Eigen::Index count = std::min(c, n - k0);
    const ChunkView v{pos.data() + k0,  zero.data() + k0, zero.data() + k0,
                      zero.data() + k0, zero.data() + k0, e.data() + k0};
    acc.add(k0, count, u.data() + k0, v, nullptr);
  }
  const auto s = acc.settling();
  ASSERT_EQ(s.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(s[i].time);
    const double exact = tau * std::log(e0 / tol[i]);
    EXPECT_GE(*s[i].time, exact);
    EXPECT_LT(*s[i].time, exact + T + 1e-12);
  }
  EXPECT_EQ(acc.holdIndex(), 1);
  EXPECT_EQ(acc.atHold().load_error, e[1]);
  EXPECT_EQ(acc.atMotionEnd().load_error, e[700]);
  EXPECT_EQ(acc.atEnd().load_error, e[n - 1]);
  // Not settled to a tolerance below the last sample's error.
  BeltMetricsAccumulator tight({1.0, 1.0, T, n, 700, {}, 0.0, false, {e[n - 1] / 2}});
  const ChunkView v{pos.data(), zero.data(), zero.data(), zero.data(), zero.data(), e.data()};
  tight.add(0, n, u.data(), v, nullptr);
  EXPECT_FALSE(tight.settling()[0].time);
}

}  // namespace
}  // namespace flexteach::analysis
