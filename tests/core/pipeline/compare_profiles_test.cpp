// Trapezoid vs S-curve on the belt drives: move times against the closed forms, the S-curve's
// vibration filtering against the theory of a ramp of acceleration, and the feed-forward.
#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/pipeline/compare_profiles.hpp"

namespace flexteach::pipeline {
namespace {

const ProfileComparisonRow& row(const ProfileComparison& c, const std::string& profile,
                                const std::string& compensation) {
  for (const auto& r : c.rows) {
    if (r.profile == profile && r.compensation == compensation) return r;
  }
  static ProfileComparisonRow missing;
  ADD_FAILURE() << "no row " << profile << " / " << compensation;
  return missing;
}

io::Project slowProfileBelt() {
  // The soft belt (36.9 Hz) with a_max low enough that the acceleration lasts 60 ms, more than
  // two belt periods, so the S-curve's jerk phases can last a whole period.
  io::Project p = io::defaultProject();
  p.belt.drive.K_L = 1.0;
  p.belt.motion.a_max = 400.0;
  return p;
}

TEST(CompareProfiles, MoveTimesEqualTheClosedForms) {
  io::Project p = io::defaultProject();
  ProfileComparisonParams params;
  params.j_max = 2.0e6;
  auto c = compareProfiles(p, params);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->rows.size(), 4u);
  const double D = p.belt.motion.distance, v = p.belt.motion.v_max, a = p.belt.motion.a_max;
  // Both profiles cruise at v_max and reach a_max: T = D/v + v/a (+ a/j for the S-curve).
  EXPECT_NEAR(row(*c, "trapezoid", "none").move_time, D / v + v / a, 1e-12);
  EXPECT_NEAR(row(*c, "s-curve", "none").move_time, D / v + v / a + a / 2.0e6, 1e-12);
  EXPECT_EQ(row(*c, "trapezoid", "feed-forward").move_time, row(*c, "trapezoid", "none").move_time);
  EXPECT_EQ(c->j_max_source, "option");
  // The uncompensated taught data is the objective itself.
  EXPECT_NEAR(row(*c, "s-curve", "none").taught_peak_velocity, v, 1e-9 * v);
  EXPECT_NEAR(row(*c, "s-curve", "none").taught_peak_acceleration, a, 1e-9 * a);
  EXPECT_NEAR(row(*c, "s-curve", "none").objective_peak_jerk, 2.0e6, 1e-6);
  EXPECT_EQ(row(*c, "trapezoid", "none").objective_peak_jerk, 0.0);
  EXPECT_EQ(c->trapezoid.objective.peak_jerk, 0.0);
  EXPECT_NEAR(c->scurve.objective.peak_jerk, 2.0e6, 1e-6);
}

TEST(CompareProfiles, JerkLimitComesFromOptionProjectOrBeltMode) {
  io::Project p = slowProfileBelt();
  auto model = belt::makeBeltModel(p.belt.drive);
  ASSERT_TRUE(model);
  auto c = compareProfiles(p);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->j_max_source, "belt mode");
  EXPECT_DOUBLE_EQ(*c->params.j_max, p.belt.motion.a_max * model->resonance_hz);
  p.belt.motion.j_max = 5.0e4;
  c = compareProfiles(p);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->j_max_source, "project");
  EXPECT_EQ(*c->params.j_max, 5.0e4);
  // The trapezoid run really is a trapezoid although the project asks for an S-curve.
  EXPECT_EQ(c->trapezoid.objective.peak_jerk, 0.0);
}

// When the S-curve reaches a_max, its acceleration is the trapezoid's convolved with a box of
// width τ = a_max/j_max (normalised), so every mode of the (linear) plant is the trapezoid's mode
// convolved with the box: the belt mode e^(pt), measured when u stops (τ later), is scaled by
// |e^(pτ) − 1| / |pτ| exactly, up to the sampling. For τ = 2π/|p| (the default j_max) that is
// only the damping's leftover, |e^(2π Re p/|p|) − 1| / 2π; an undamped mode would be cancelled.
double rampFactor(lti::Complex p, double tau) {
  return std::abs(std::exp(p * tau) - 1.0) / std::abs(p * tau);
}

TEST(CompareProfiles, JerkPhaseFiltersTheBeltModeAsTheoryPredicts) {
  io::Project p = slowProfileBelt();
  auto model = belt::makeBeltModel(p.belt.drive);
  ASSERT_TRUE(model);
  auto one = compareProfiles(p);
  ASSERT_TRUE(one) << one.error().message;
  const double trap = row(*one, "trapezoid", "none").residual_vibration;
  ASSERT_GT(trap, 1e-5);
  for (double periods : {1.0, 1.5, 0.5}) {
    ProfileComparisonParams params;
    params.j_max = *one->params.j_max / periods;
    auto c = compareProfiles(p, params);
    ASSERT_TRUE(c) << c.error().message;
    const double tau = p.belt.motion.a_max / *params.j_max;
    const double expected = rampFactor(model->belt_pole, tau);
    EXPECT_NEAR(row(*c, "s-curve", "none").residual_vibration / trap, expected, 0.02 * expected)
        << periods << " belt periods";
  }
  // The default, one period, beats the neighbours.
  const double f = model->resonance_hz;
  EXPECT_LT(rampFactor(model->belt_pole, 1.0 / f), rampFactor(model->belt_pole, 1.5 / f));
  EXPECT_LT(rampFactor(model->belt_pole, 1.0 / f), 0.25 * rampFactor(model->belt_pole, 0.5 / f));
}

TEST(CompareProfiles, FeedForwardRemovesTheVibrationOfBoth) {
  io::Project p = slowProfileBelt();
  auto c = compareProfiles(p);
  ASSERT_TRUE(c) << c.error().message;
  const double trap = row(*c, "trapezoid", "none").residual_vibration;
  for (const char* profile : {"trapezoid", "s-curve"}) {
    const auto& ff = row(*c, profile, "feed-forward");
    EXPECT_LT(ff.residual_vibration, 1e-4 * trap) << profile;
    ASSERT_TRUE(ff.settling_time.has_value()) << profile;
    EXPECT_GT(*ff.settling_time, ff.move_time) << profile;
  }
  // The S-curve's taught data has no acceleration jumps to invert: a lower motor spike.
  EXPECT_LT(row(*c, "s-curve", "feed-forward").spike_height,
            row(*c, "trapezoid", "feed-forward").spike_height);
}

TEST(CompareProfiles, FeedForwardWhenTheProjectHasNone) {
  io::Project p = io::defaultProject();
  p.belt.compensation.method = compensation::Method::kNone;
  auto c = compareProfiles(p);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_LT(row(*c, "trapezoid", "feed-forward").residual_vibration,
            1e-3 * row(*c, "trapezoid", "none").residual_vibration);
}

TEST(CompareProfiles, BadInputNamesTheField) {
  io::Project p = io::defaultProject();
  ProfileComparisonParams params;
  params.j_max = -1.0;
  auto c = compareProfiles(p, params);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("compare.j_max"), std::string::npos);
  params.j_max = std::nan("");
  EXPECT_FALSE(compareProfiles(p, params));
  params = {};
  params.tolerance = 0.0;
  c = compareProfiles(p, params);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("compare.tolerance"), std::string::npos);
  p.kind = io::ProjectKind::kArm;
  c = compareProfiles(p);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("belt project"), std::string::npos);
  p = io::defaultProject();
  p.belt.drive.J_L = 0.0;
  c = compareProfiles(p);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("J_L"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::pipeline
