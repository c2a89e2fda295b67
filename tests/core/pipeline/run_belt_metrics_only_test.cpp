// runBelt without series (BeltRunOptions::series = false, issue 22) streams the run in chunks and
// keeps only the metrics: they and the warnings must be those of the run with series bit for
// bit, on every belt example and on the cases that take the other paths (several chunks, a
// sample count that is no multiple of the recursion's reseed interval, method none, the motor
// target's extra poles, a discrete method, an S-curve, a sequence, a run that does not settle).

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "support/belt_cases.hpp"

namespace flexteach::pipeline {
namespace {

using MetricsOnlyCase = test::BeltCase;

std::vector<MetricsOnlyCase> metricsOnlyCases() {
  std::vector<MetricsOnlyCase> out = test::beltPathCases();
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;  // 41,000 samples: three chunks, the last one partial
  io::Project motor = p;
  motor.belt.compensation.target = compensation::Target::kMotor;
  out.push_back({"motor target", motor});
  io::Project scurve = p;
  scurve.belt.motion.j_max = 2.0e6;
  out.push_back({"s-curve, 3 chunks", scurve});
  io::Project seq = io::defaultProject();
  seq.belt.motion.moves = {{1.0, {}, {}, 0.01, {}}, {-0.5, {}, {}, 0.02, {}}, {2.0, {}, {}, 0, {}}};
  out.push_back({"sequence", seq});
  io::Project many = io::defaultProject();
  for (int i = 0; i < 12; ++i)
    many.belt.motion.moves.push_back({i % 2 ? -0.3 : 0.5, {}, {}, 0.005, {}});
  out.push_back({"12 moves (stored: more than 32 switches)", many});
  io::Project short_run = io::defaultProject();
  short_run.belt.motion.settle_time = 0.0;  // ends while the load still moves: held check
  out.push_back({"unsettled", short_run});
  return out;
}

nlohmann::json metricsOnlyReport(const BeltRun& run) {
  nlohmann::json j = beltReport(run);
  j.erase("compute_seconds");
  return j;
}

TEST(RunBeltMetricsOnly, SameMetricsAndWarningsBitForBitAsWithSeries) {
  for (const MetricsOnlyCase& c : metricsOnlyCases()) {
    SCOPED_TRACE(c.name);
    for (const bool uncompensated : {true, false}) {
      BeltRunOptions with;
      with.uncompensated = uncompensated;
      BeltRunOptions without = with;
      without.series = false;
      auto a = runBelt(c.project, with);
      auto b = runBelt(c.project, without);
      ASSERT_TRUE(a.has_value()) << a.error().message;
      ASSERT_TRUE(b.has_value()) << b.error().message;
      // 17 significant digits: equal text is equal doubles.
      EXPECT_EQ(metricsOnlyReport(*a).dump(), metricsOnlyReport(*b).dump());
      EXPECT_EQ(a->metrics.samples, b->objective.sample_count);
      EXPECT_EQ(b->compensated.u.size(), 0);
      EXPECT_EQ(b->compensated.load_pos.size(), 0);
      EXPECT_EQ(b->uncompensated.load_pos.size(), 0);
      EXPECT_EQ(b->load_ideal.size(), 0);
      EXPECT_EQ(b->objective.t.size(), 0);
      EXPECT_EQ(a->objective.t.size(), static_cast<Eigen::Index>(a->metrics.samples));
    }
  }
}

TEST(RunBeltMetricsOnly, TheSkipOptionsCombine) {
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;
  BeltRunOptions with;
  with.analytic_check = false;
  BeltRunOptions without = with;
  without.series = false;
  auto a = runBelt(p, with);
  auto b = runBelt(p, without);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(metricsOnlyReport(*a).dump(), metricsOnlyReport(*b).dump());
  EXPECT_TRUE(std::isnan(b->metrics.numerical_vs_analytical_position));
}

TEST(RunBeltMemoryBudget, RefusesARunAboveTheBudgetNamingTAndTheHorizon) {
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1e-5;
  auto plan = trajectory::planTrajectory(p.belt.motion, false);
  ASSERT_TRUE(plan.has_value());
  const std::size_t n = plan->sample_count;
  EXPECT_GT(n, 50000U);
  EXPECT_EQ(plan->t.size(), 0);
  BeltRunOptions o;
  o.memory_budget_bytes = 1e6;
  BeltRunOptions metrics_only = o;
  metrics_only.series = false;
  EXPECT_GT(estimateBeltRunBytes(n, o, compensation::Method::kExact) -
                estimateBeltRunBytes(n, metrics_only, compensation::Method::kExact),
            150.0 * static_cast<double>(n));  // the series: ~190 B per sample
  auto r = runBelt(p, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kInfeasible);
  const std::string& msg = r.error().message;
  EXPECT_NE(msg.find("motion.T = 1e-05 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("horizon of " + formatNumber(1e-5 * static_cast<double>(n - 1)) + " s"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("memory budget of 976.6 KiB"), std::string::npos) << msg;
  // Without series the same run needs O(1) memory: a budget of a few MiB is enough.
  o.series = false;
  o.memory_budget_bytes = 16e6;
  EXPECT_LT(estimateBeltRunBytes(n, o, compensation::Method::kExact), 16e6);
  EXPECT_EQ(estimateBeltRunBytes(n, o, compensation::Method::kExact),
            estimateBeltRunBytes(1000 * n, o, compensation::Method::kExact));
  EXPECT_TRUE(runBelt(p, o).has_value());
  // The default budget is half the physical memory.
  EXPECT_GT(beltMemoryBudget(BeltRunOptions{}), 1e8);
}

}  // namespace
}  // namespace flexteach::pipeline
