// Input shaping vs feed-forward on the paper's belt drive: every method on the same plant.
#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/tuning/input_shaper.hpp"

namespace flexteach::pipeline {
namespace {

const ShaperComparisonRow& row(const ShaperComparison& c, const std::string& method) {
  for (const auto& r : c.rows) {
    if (r.method == method) return r;
  }
  static ShaperComparisonRow missing;
  ADD_FAILURE() << "no row " << method;
  return missing;
}

TEST(CompareShapers, PaperBelt) {
  auto c = compareShapers(io::defaultProject());
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->rows.size(), 6u);
  auto run = runBelt(io::defaultProject());
  ASSERT_TRUE(run);
  EXPECT_DOUBLE_EQ(c->mode_hz, run->model.resonance_hz);
  // The feed-forward row is the pipeline's own run: same residual vibration.
  EXPECT_NEAR(row(*c, "feed-forward").residual_vibration,
              run->metrics.residual_vibration_compensated, 1e-15);
  EXPECT_NEAR(row(*c, "none").residual_vibration, run->metrics.residual_vibration_uncompensated,
              1e-3 * run->metrics.residual_vibration_uncompensated);

  const auto& none = row(*c, "none");
  const auto& ff = row(*c, "feed-forward");
  const auto& zv = row(*c, "ZV");
  const auto& zvd = row(*c, "ZVD");
  const auto& ei = row(*c, "EI");
  // Unshaped: never within 5 % of itself, so no band.
  EXPECT_EQ(none.band_low, 0.0);
  EXPECT_EQ(none.band_high, 0.0);
  // ZV and ZVD cancel the design mode: what is left is the ZOH's doing, 1e-3 of the unshaped.
  EXPECT_LT(zv.residual_vibration, 2e-3 * none.residual_vibration);
  EXPECT_LT(zvd.residual_vibration, 2e-3 * none.residual_vibration);
  // Robustness: ZVD and EI are the insensitive designs, wider than ZV.
  EXPECT_LE(zvd.band_low, zv.band_low);
  EXPECT_GE(zvd.band_high, zv.band_high);
  EXPECT_LE(ei.band_low, zv.band_low);
  EXPECT_GE(ei.band_high, zv.band_high);
  // Shapers only add their length to the reference; they leave the servo's lag, which the
  // feed-forward compensates: it settles first.
  for (const char* m : {"ZV", "ZVD", "EI", "MZV"}) {
    const auto& s = row(*c, m);
    EXPECT_NEAR(s.reference_end, none.reference_end + s.shaper_duration, 2 * 2.5e-4) << m;
    ASSERT_TRUE(s.settling_time && ff.settling_time) << m;
    EXPECT_LT(*ff.settling_time, *s.settling_time) << m;
  }
}

// The ZV band is where the Singer–Seering residual V(f(e), ζ(e)) of the nominal design stays
// below the threshold, f(e), ζ(e) the belt mode of the plant with K_L·(1 + e).
TEST(CompareShapers, TheZvBandIsTheClosedFormsBand) {
  const io::Project p = io::defaultProject();
  ShaperComparisonParams params;
  params.robustness_range = 0.12;
  params.robustness_points = 49;  // 0.005 steps
  auto c = compareShapers(p, params);
  ASSERT_TRUE(c) << c.error().message;
  auto zv = tuning::designShaper({tuning::ShaperType::kZv, c->mode_hz, c->mode_zeta, 0.05});
  ASSERT_TRUE(zv);
  double lo = 0, hi = 0;
  for (int j = 0; j < params.robustness_points; ++j) {
    const double e = params.robustness_range * (2.0 * j / (params.robustness_points - 1) - 1.0);
    belt::BeltParams q = p.belt.drive;
    q.K_L *= 1 + e;
    auto m = belt::makeBeltModel(q);
    ASSERT_TRUE(m);
    if (tuning::residualVibrationRatio(*zv, m->resonance_hz, m->resonance_zeta) <= 0.05) {
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  const double step = 0.005;
  EXPECT_NEAR(row(*c, "ZV").band_low, lo, 1.01 * step);
  EXPECT_NEAR(row(*c, "ZV").band_high, hi, 1.01 * step);
  EXPECT_GT(hi, 0.03);  // about ±6 %: 2·arccos(0.05)/π − 1 in frequency, doubled in stiffness
}

TEST(CompareShapers, BadInputIsRefused) {
  ShaperComparisonParams params;
  params.robustness_points = 4;
  auto bad = compareShapers(io::defaultProject(), params);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "compare.robustness_points must be odd in [3, 401], got 4");
  io::Project arm = io::defaultProject();
  arm.kind = io::ProjectKind::kArm;
  auto not_belt = compareShapers(arm);
  ASSERT_FALSE(not_belt);
  EXPECT_EQ(not_belt.error().message, "compare-shapers needs a belt project, got kind \"arm\"");
  EXPECT_EQ(not_belt.error().field, "kind");
  io::Project negative = io::defaultProject();
  negative.belt.drive.K_L = -1;
  auto bad_k = compareShapers(negative);
  ASSERT_FALSE(bad_k);
  EXPECT_NE(bad_k.error().message.find("drive.K_L"), std::string::npos) << bad_k.error().message;
}

}  // namespace
}  // namespace flexteach::pipeline
