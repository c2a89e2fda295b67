// Input shapers against their closed forms (Singer–Seering, Singhose): impulse times and
// weights, the residual vibration at and near the design mode, and the shaped objective.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexteach/tuning/input_shaper.hpp"

namespace flexteach::tuning {
namespace {

constexpr double kPi = std::numbers::pi;

InputShaper design(ShaperType type, double f, double zeta) {
  auto s = designShaper({type, f, zeta, 0.05});
  EXPECT_TRUE(s) << s.error().message;
  return *s;
}

TEST(InputShaper, ImpulseTimesAndWeightsAreTheClosedForms) {
  const double f = 50.0, zeta = 0.1;
  const double df = std::sqrt(1 - zeta * zeta);
  const double td = 1 / (f * df);
  const double k = std::exp(-zeta * kPi / df);
  const InputShaper zv = design(ShaperType::kZv, f, zeta);
  ASSERT_EQ(zv.impulses.size(), 2u);
  EXPECT_DOUBLE_EQ(zv.impulses[1].t, td / 2);
  EXPECT_NEAR(zv.impulses[0].a, 1 / (1 + k), 1e-15);
  EXPECT_NEAR(zv.impulses[1].a, k / (1 + k), 1e-15);
  const InputShaper zvd = design(ShaperType::kZvd, f, zeta);
  ASSERT_EQ(zvd.impulses.size(), 3u);
  EXPECT_NEAR(zvd.impulses[1].a, 2 * k / ((1 + k) * (1 + k)), 1e-15);
  EXPECT_DOUBLE_EQ(zvd.duration(), td);
  const InputShaper mzv = design(ShaperType::kMzv, f, zeta);
  EXPECT_DOUBLE_EQ(mzv.duration(), 0.75 * td);
  for (ShaperType type : kAllShapers) {
    double sum = 0;
    for (const Impulse& i : design(type, f, zeta).impulses) {
      EXPECT_GT(i.a, 0);
      sum += i.a;
    }
    EXPECT_NEAR(sum, 1.0, 1e-15) << shaperName(type);
  }
}

TEST(InputShaper, ResidualVibrationAtAndNearTheDesignMode) {
  for (double zeta : {0.0, 0.02, 0.2}) {
    EXPECT_LT(residualVibrationRatio(design(ShaperType::kZv, 40, zeta), 40, zeta), 1e-14);
    EXPECT_LT(residualVibrationRatio(design(ShaperType::kZvd, 40, zeta), 40, zeta), 1e-14);
  }
  // Undamped: ZV leaves |cos(πρ/2)|, ZVD cos²(πρ/2) at a frequency ratio ρ; EI leaves V at ρ = 1.
  for (double rho : {0.8, 0.95, 1.01, 1.3}) {
    const double c = std::cos(kPi * rho / 2);
    EXPECT_NEAR(residualVibrationRatio(design(ShaperType::kZv, 40, 0), 40 * rho, 0), std::abs(c),
                1e-12);
    EXPECT_NEAR(residualVibrationRatio(design(ShaperType::kZvd, 40, 0), 40 * rho, 0), c * c, 1e-12);
  }
  EXPECT_NEAR(residualVibrationRatio(design(ShaperType::kEi, 40, 0), 40, 0), 0.05, 1e-12);
  EXPECT_LT(residualVibrationRatio(design(ShaperType::kMzv, 40, 0), 40, 0), 1e-14);
  // A single impulse (no shaping) leaves everything.
  InputShaper none{ShaperType::kZv, 40, 0, {{0.0, 1.0}}};
  EXPECT_DOUBLE_EQ(residualVibrationRatio(none, 55, 0.1), 1.0);
}

TEST(InputShaper, TheShapedObjectiveIsTheWeightedSumOfDelayedCopies) {
  trajectory::MotionParams m;
  m.distance = 1.0;
  m.v_max = 2.0;
  m.a_max = 20.0;
  m.T = 1e-3;
  m.settle_time = 0.2;
  auto r = trajectory::planTrajectory(m);
  ASSERT_TRUE(r) << r.error().message;
  const InputShaper zv = design(ShaperType::kZv, 7.3, 0.05);
  const Eigen::Index n = r->t.size() + 200;
  const Eigen::VectorXd u = shapeObjective(zv, r->exact, m.T, n);
  for (Eigen::Index k :
       {Eigen::Index{0}, Eigen::Index{37}, Eigen::Index{120}, Eigen::Index{400}, n - 1}) {
    const double t = m.T * static_cast<double>(k);
    auto at = [&](double tau) {
      return tau <= 0 ? 0.0 : tau >= r->exact.endTime() ? 1.0 : r->exact.evaluate(tau).pos;
    };
    EXPECT_NEAR(u[k], zv.impulses[0].a * at(t) + zv.impulses[1].a * at(t - zv.impulses[1].t),
                1e-15);
  }
  EXPECT_NEAR(u[n - 1], 1.0, 1e-15);
}

TEST(InputShaper, BadDesignsNameTheField) {
  auto f = designShaper({ShaperType::kZv, -1, 0, 0.05});
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().message, "shaper.frequency must be a finite number > 0 Hz, got -1");
  auto z = designShaper({ShaperType::kZvd, 10, 1.0, 0.05});
  ASSERT_FALSE(z);
  EXPECT_EQ(z.error().message, "shaper.damping must be in [0, 1), got 1");
  EXPECT_FALSE(designShaper({ShaperType::kEi, 10, 0.1, 0.0}));
  EXPECT_FALSE(designShaper({ShaperType::kEi, std::nan(""), 0.1, 0.05}));
}

}  // namespace
}  // namespace flexteach::tuning
