// Robustness of the feed-forward to model errors: nominal exactness, theory's monotone band,
// reproducible Monte Carlo.
#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {
namespace {

// The soft belt (37 Hz, ζ 0.18): the uncompensated move leaves 1.8 mrad, so the residual left by
// a model error is far above the rounding floor (on the paper's stiff belt both are ~1e-12 rad:
// H·r hardly excites a 389 Hz mode whatever the model).
io::Project softRobustBelt() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "soft-belt.json") {
      auto p = io::parseProject(e.json);
      if (p) return *p;
    }
  }
  ADD_FAILURE() << "soft-belt.json is not embedded";
  return io::defaultProject();
}

TEST(Robustness, ZeroErrorGivesTheNominalMetricsExactly) {
  const io::Project p = io::defaultProject();
  auto run = runBelt(p);
  ASSERT_TRUE(run);
  RobustnessParams rp;
  rp.points = 5;
  auto r = robustness(p, rp);
  ASSERT_TRUE(r) << r.error().message;
  const auto& m = run->metrics;
  EXPECT_EQ(r->nominal.residual_vibration, m.residual_vibration_compensated);
  EXPECT_EQ(r->nominal.residual_vibration_uncompensated, m.residual_vibration_uncompensated);
  EXPECT_EQ(r->nominal.final_error, m.load_final_error);
  EXPECT_EQ(r->nominal.peak_torque, m.motor_max_abs_torque);
  double spike = 0.0;
  for (const auto& s : m.spikes) spike = std::max(spike, std::abs(s.peak));
  EXPECT_EQ(r->nominal.spike_height, spike);
  // The grid's middle point is the nominal plant.
  ASSERT_EQ(r->grid.size(), 5u);
  EXPECT_EQ(r->grid[2].errors[0], 0.0);
  EXPECT_EQ(r->grid[2].residual_vibration, r->nominal.residual_vibration);
}

// Issue 20.7: with J_L wrong the final error (at the run's end) is the load still creeping
// towards D, not vibration: it falls by orders of magnitude with a longer settle time while the
// belt mode's residual stays where it was.
TEST(Robustness, TheFinalErrorOfAWrongLoadInertiaIsTheHorizonNotVibration) {
  RobustnessParams rp;
  rp.grid = {PlantParam::kJL};
  rp.points = 3;  // −20 %, 0, +20 %
  auto at = [&](double settle) {
    io::Project p = io::defaultProject();
    p.belt.motion.settle_time = settle;
    auto r = robustness(p, rp);
    EXPECT_TRUE(r) << r.error().message;
    return *r;
  };
  const RobustnessResult short_run = at(0.3), long_run = at(1.0);
  EXPECT_NEAR(short_run.end_time - long_run.end_time, -0.7, 1e-9);
  EXPECT_DOUBLE_EQ(short_run.settle_time, 0.3);
  const auto& s = short_run.grid[2];  // J_L +20 %
  const auto& l = long_run.grid[2];
  EXPECT_GT(std::abs(s.final_error), 1e-5);
  EXPECT_LT(std::abs(l.final_error), 1e-3 * std::abs(s.final_error));
  // No oscillation in either: the belt mode's envelope is at the rounding floor and unchanged.
  EXPECT_LT(s.residual_vibration, 1e-9);
  EXPECT_NEAR(l.residual_vibration, s.residual_vibration, 1e-11);
}

// To first order the residual vibration is proportional to the model error (the compensator
// cancels the nominal mode exactly), so on each side of 0 it grows with |e|, and halving a small
// error halves it.
TEST(Robustness, TheResidualGrowsWithTheErrorAsTheoryPredicts) {
  for (PlantParam which : {PlantParam::kKL, PlantParam::kJL}) {
    SCOPED_TRACE(std::string(plantParamName(which)));
    RobustnessParams rp;
    rp.grid = {which};
    rp.range_low = -0.2;
    rp.range_high = 0.2;
    rp.points = 21;
    auto r = robustness(softRobustBelt(), rp);
    ASSERT_TRUE(r) << r.error().message;
    const auto& g = r->grid;
    for (std::size_t i = 11; i < g.size(); ++i) {
      EXPECT_GT(g[i].residual_vibration, g[i - 1].residual_vibration) << "e = " << g[i].errors[0];
    }
    for (std::size_t i = 0; i + 1 < 10; ++i) {
      EXPECT_GT(g[i].residual_vibration, g[i + 1].residual_vibration) << "e = " << g[i].errors[0];
    }
    // e = ±0.5 % and ±1 %: r(±e) = a·e ± b·e² + O(e³), so the sums of both sides double when e
    // does, to O(e²).
    RobustnessParams small = rp;
    small.range_low = -0.01;
    small.range_high = 0.01;
    small.points = 5;
    auto sm = robustness(softRobustBelt(), small);
    ASSERT_TRUE(sm) << sm.error().message;
    const auto& h = sm->grid;
    EXPECT_NEAR((h[0].residual_vibration + h[4].residual_vibration) /
                    (h[1].residual_vibration + h[3].residual_vibration),
                2.0, 0.01);
    ASSERT_TRUE(r->band && r->band->low && r->band->high);
    EXPECT_LT(*r->band->low, 0.0);
    EXPECT_GT(*r->band->high, 0.0);
    for (const auto& s : g) {
      if (s.errors[0] >= *r->band->low && s.errors[0] <= *r->band->high) {
        EXPECT_TRUE(s.within(rp.threshold_ratio)) << "e = " << s.errors[0];
      }
    }
  }
}

TEST(Robustness, TheBandEndsWhereTheResidualCrossesTheThreshold) {
  const io::Project p = softRobustBelt();
  RobustnessParams rp;
  rp.grid = {PlantParam::kKL};
  rp.range_low = -0.6;
  rp.range_high = 0.6;
  rp.points = 61;
  rp.threshold_ratio = 0.01;
  auto r = robustness(p, rp);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->band && r->band->high);
  if (!r->band->high_at_edge) {
    // Evaluate exactly at the interpolated end: the margin is small there.
    RobustnessParams at = rp;
    at.range_low = *r->band->high * 0.98;
    at.range_high = *r->band->high * 1.02;
    at.points = 3;
    auto e = robustness(p, at);
    ASSERT_TRUE(e);
    EXPECT_TRUE(e->grid[0].within(rp.threshold_ratio));
    EXPECT_FALSE(e->grid[2].within(rp.threshold_ratio));
  }
}

TEST(Robustness, MonteCarloIsReproducibleWithASeedOnAnyThreadCount) {
  RobustnessParams rp;
  rp.grid = {};
  rp.monte_carlo = 24;
  rp.spread = 0.1;
  rp.seed = 7;
  rp.threads = 1;
  auto a = robustness(io::defaultProject(), rp);
  rp.threads = 2;
  auto b = robustness(io::defaultProject(), rp);
  rp.seed = 8;
  auto c = robustness(io::defaultProject(), rp);
  ASSERT_TRUE(a && b && c);
  ASSERT_EQ(a->monte_carlo.size(), 24u);
  for (std::size_t i = 0; i < a->monte_carlo.size(); ++i) {
    EXPECT_EQ(a->monte_carlo[i].errors, b->monte_carlo[i].errors);
    EXPECT_EQ(a->monte_carlo[i].residual_vibration, b->monte_carlo[i].residual_vibration);
    for (double e : a->monte_carlo[i].errors) EXPECT_LE(std::abs(e), 0.1);
  }
  EXPECT_NE(a->monte_carlo[0].errors, c->monte_carlo[0].errors);
  EXPECT_LE(a->mc_residual.p50, a->mc_residual.p95);
  EXPECT_LE(a->mc_residual.p95, a->mc_residual.max);
  EXPECT_GE(a->mc_fraction_within, 0.0);
  EXPECT_LE(a->mc_fraction_within, 1.0);
}

TEST(Robustness, TwoParameterGridIsRowMajor) {
  RobustnessParams rp;
  rp.grid = {PlantParam::kKL, PlantParam::kJL};
  rp.points = 3;
  auto r = robustness(io::defaultProject(), rp);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->grid.size(), 9u);
  EXPECT_EQ(r->grid[1].errors, (std::vector<double>{-0.2, 0.0}));
  EXPECT_FALSE(r->band);
  EXPECT_EQ(r->grid[4].residual_vibration, r->nominal.residual_vibration);
}

TEST(Robustness, BadParametersNameTheField) {
  RobustnessParams rp;
  rp.grid = {PlantParam::kKL, PlantParam::kJL, PlantParam::kDL};
  auto r = robustness(io::defaultProject(), rp);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("robustness.grid"), std::string::npos);
  rp = {};
  rp.range_low = 0.3;
  rp.range_high = 0.1;
  r = robustness(io::defaultProject(), rp);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("range"), std::string::npos);
  EXPECT_FALSE(parsePlantParam("K"));
  EXPECT_EQ(*parsePlantParam("D_L"), PlantParam::kDL);
}

}  // namespace
}  // namespace flexteach::pipeline
