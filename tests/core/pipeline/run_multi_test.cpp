#include "flexteach/pipeline/run_multi.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline {
namespace {

io::Project twoAxisRun() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "two-axis.json") {
      auto p = io::parseProject(e.json);
      EXPECT_TRUE(p) << (p ? "" : p.error().message);
      if (p) return *p;
    }
  }
  ADD_FAILURE() << "two-axis.json is not embedded";
  return io::Project{};
}

// The rest-to-rest trapezoid's minimum time, independent of the planner.
double optimalTime(double D, double v, double a) {
  D = std::abs(D);
  return D >= v * v / a ? D / v + v / a : 2.0 * std::sqrt(D / a);
}

MultiRunOptions quick() {
  MultiRunOptions o;
  o.safe_gamma = false;
  return o;
}

TEST(RunMulti, TheSlowestAxisSetsTheTimeAndTheOthersFinishWithIt) {
  const io::Project p = twoAxisRun();
  auto run = runMulti(p, quick());
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_EQ(run->axes.size(), 2u);
  const auto& base = p.multi.axes[0].belt.motion;
  const auto& wrist = p.multi.axes[1].belt.motion;
  const double t_base = optimalTime(base.distance, base.v_max, base.a_max);
  const double t_wrist = optimalTime(wrist.distance, wrist.v_max, wrist.a_max);
  ASSERT_GT(t_base, t_wrist);
  EXPECT_NEAR(run->move_time, t_base, 1e-12 * t_base);
  EXPECT_EQ(run->slowest_axis, 0u);
  EXPECT_EQ(run->axes[0].sync.stretch_factor, 1.0);
  EXPECT_EQ(run->axes[0].project.belt.motion.v_max, base.v_max);  // unchanged
  EXPECT_NEAR(run->axes[1].sync.stretch_factor, t_base / t_wrist, 1e-12);
  EXPECT_LT(run->axes[1].project.belt.motion.v_max, wrist.v_max);
  for (const AxisRun& a : run->axes) {
    SCOPED_TRACE(a.name);
    ASSERT_TRUE(a.belt);
    const trajectory::Trajectory& r = a.belt->objective;
    EXPECT_NEAR(r.move_time, run->move_time, 1e-12 * run->move_time);
    EXPECT_EQ(r.pos[0], 0.0);
    EXPECT_EQ(r.exact.evaluate(run->move_time * (1 + 1e-12)).pos, r.exact.finalPosition());
    EXPECT_LE(r.peak_velocity, a.project.belt.motion.v_max * (1 + 1e-12));
    EXPECT_LE(r.peak_acceleration, a.project.belt.motion.a_max * (1 + 1e-12));
    EXPECT_EQ(a.time_offset, 0.0);
  }
}

TEST(RunMulti, EachAxisIsExactlyTheSingleAxisRunOfItsSynchronisedProject) {
  const io::Project p = twoAxisRun();
  auto run = runMulti(p, quick());
  ASSERT_TRUE(run) << run.error().message;
  for (const AxisRun& a : run->axes) {
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.project.kind, io::ProjectKind::kBelt);
    auto single = runBelt(a.project);
    ASSERT_TRUE(single);
    EXPECT_EQ(single->compensated.u, a.belt->compensated.u);
    EXPECT_EQ(single->metrics.residual_vibration_compensated, a.residual_vibration);
    EXPECT_EQ(single->metrics.motor_max_abs_torque, a.peak_torque);
  }
  const MultiSummary& s = run->summary;
  EXPECT_EQ(s.worst_residual_vibration,
            std::max(run->axes[0].residual_vibration, run->axes[1].residual_vibration));
  EXPECT_EQ(s.max_peak_torque, std::max(run->axes[0].peak_torque, run->axes[1].peak_torque));
  ASSERT_TRUE(s.inertia_worst_residual);
  EXPECT_EQ(s.inertia_worst_axis, "wrist");
}

// The per-axis studies work on the axis as the multi run runs it (issue 20.8).
TEST(RunMulti, TheSynchronisedAxisProjectIsTheOneTheRunRan) {
  const io::Project p = twoAxisRun();
  auto run = runMulti(p, quick());
  ASSERT_TRUE(run) << run.error().message;
  for (std::size_t i = 0; i < run->axes.size(); ++i) {
    auto axis = synchronisedAxisProject(p, i);
    ASSERT_TRUE(axis) << axis.error().message;
    EXPECT_EQ(io::serializeProject(*axis), io::serializeProject(run->axes[i].project));
  }
  EXPECT_FALSE(synchronisedAxisProject(p, 2));
  EXPECT_FALSE(synchronisedAxisProject(io::defaultProject(), 0));
}

TEST(RunMulti, TheInertiaStudyCoversTheTableAndItsWorstCaseIsIndependentlyReproduced) {
  const io::Project p = twoAxisRun();
  auto run = runMulti(p, quick());
  ASSERT_TRUE(run) << run.error().message;
  const AxisRun& w = run->axes[1];
  ASSERT_TRUE(w.inertia);
  EXPECT_FALSE(run->axes[0].inertia);
  const InertiaStudy& s = *w.inertia;
  const io::LoadInertiaTable& table = *p.multi.axes[1].load_inertia_table;
  ASSERT_GE(s.samples.size(), 20u);
  EXPECT_EQ(s.position_low, 0.0);
  EXPECT_EQ(s.position_high, p.multi.axes[1].belt.motion.distance);
  for (double x : table.position) {  // every table point inside the travel is a sample
    if (x < s.position_low || x > s.position_high) continue;
    EXPECT_TRUE(std::any_of(s.samples.begin(), s.samples.end(), [&](const InertiaSample& m) {
      return m.position == x;
    })) << x;
  }
  for (const InertiaSample& m : s.samples) EXPECT_EQ(m.J_L, table.at(m.position));
  EXPECT_EQ(s.J_L_min, 1.6e-5);
  EXPECT_NEAR(s.J_L_max, table.at(s.position_high), 1e-20);
  for (const InertiaSample& m : s.samples) {
    EXPECT_LE(m.residual_vibration, s.worstSample().residual_vibration);
  }
  // The table is monotone: the worst J_L is at one end of the travel.
  const InertiaSample& worst = s.worstSample();
  EXPECT_TRUE(worst.position == s.position_low || worst.position == s.position_high)
      << worst.position;

  // Independently: the wrist's taught data on the worst plant, through the other simulator
  // (the closed-form ZOH response) and the belt-mode envelope at the hold instant.
  belt::BeltParams plant = w.project.belt.drive;
  plant.J_L = worst.J_L;
  auto model = belt::makeBeltModel(plant);
  ASSERT_TRUE(model);
  const Eigen::VectorXd& u = w.belt->compensated.u;
  const double D = w.belt->objective.exact.finalPosition();
  auto resp = simulation::simulateAnalytic(*model, u, w.belt->objective.T);
  ASSERT_TRUE(resp);
  const Eigen::Index hold = analysis::holdIndex(u, D);
  const double load = resp->load_pos[hold] - u[u.size() - 1];
  const double envelope = analysis::residualEnvelope(
      *model, Eigen::Vector4d(load + resp->stretch[hold], resp->motor_vel[hold], load,
                              resp->load_vel[hold]));
  EXPECT_NEAR(worst.residual_vibration, envelope, 1e-6 * envelope + 1e-15);
  // The uncompensated residual on that plant is what runBelt reports for a project whose drive
  // has the worst J_L (method none: the taught data does not depend on the model).
  io::Project worst_project = w.project;
  worst_project.belt.drive.J_L = worst.J_L;
  BeltRunOptions none;
  none.method = compensation::Method::kNone;
  auto plain = runBelt(worst_project, none);
  ASSERT_TRUE(plain);
  EXPECT_EQ(worst.residual_vibration_uncompensated,
            plain->metrics.residual_vibration_uncompensated);
  // At the nominal J_L the compensation is exact: nothing left but rounding.
  EXPECT_LT(w.residual_vibration, 1e-2 * worst.residual_vibration);
}

TEST(RunMulti, TheSafeGammaPassesEveryJLAndTheNextFailingGammaDoesNot) {
  const io::Project p = twoAxisRun();
  MultiRunOptions o;
  o.gamma_points = 13;
  auto run = runMulti(p, o);
  ASSERT_TRUE(run) << run.error().message;
  const InertiaStudy& s = *run->axes[1].inertia;
  ASSERT_TRUE(s.safe_gamma) << s.safe_gamma_reason;
  ASSERT_FALSE(s.safe_gamma_at_scan_edge) << "the example should bound the safe γ";
  ASSERT_TRUE(s.safe_gamma_fails);
  EXPECT_GT(*s.safe_gamma_fails, *s.safe_gamma);
  EXPECT_LT(*s.safe_gamma_fails, *s.safe_gamma * 1.001);
  // Checked with the robustness study (a J_L grid over the table's range, the same threshold),
  // on projects whose γ is the safe one and the failing one.
  const double nominal = s.nominal_J_L;
  RobustnessParams rp;
  rp.grid = {PlantParam::kJL};
  rp.range_low = s.J_L_min / nominal - 1;
  rp.range_high = s.J_L_max / nominal - 1;
  rp.points = 21;
  rp.threshold_ratio = s.threshold_ratio;
  auto study = [&](double gamma) {
    io::Project q = run->axes[1].project;
    q.belt.compensation.gamma = gamma;
    q.belt.motion.settle_time = std::max(q.belt.motion.settle_time, 30.0 / gamma);
    auto r = robustness(q, rp);
    EXPECT_TRUE(r) << (r ? "" : r.error().message);
    return r ? *r : RobustnessResult{};
  };
  const RobustnessResult safe = study(*s.safe_gamma);
  ASSERT_EQ(safe.grid.size(), 21u);
  for (const auto& g : safe.grid) EXPECT_TRUE(g.within(rp.threshold_ratio)) << g.errors[0];
  const RobustnessResult above = study(*s.safe_gamma_fails);
  ASSERT_EQ(above.grid.size(), 21u);
  EXPECT_TRUE(std::any_of(above.grid.begin(), above.grid.end(), [&](const RobustnessSample& g) {
    return !g.within(rp.threshold_ratio);
  }));
}

TEST(RunMulti, AnArmAxisTakesTheCommonDurationAndShiftsTheBeltAxes) {
  io::Project p = twoAxisRun();
  p.multi.axes.resize(1);
  io::AxisProject arm;
  arm.name = "arm";
  arm.kind = io::AxisKind::kArm;
  arm.arm.tip_motion.duration = 0.1;  // shorter than the belt: stretched to T_move
  arm.arm.tip_motion.delay = 0.25;
  arm.arm.tip_motion.T = 0.00025 * 20;
  arm.arm.tip_motion.settle_time = 0.3;
  arm.arm.ilt.tolerance = 1e-6;
  p.multi.axes.push_back(arm);
  auto run = runMulti(p, quick());
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->slowest_axis, 0u);
  const AxisRun& a = run->axes[1];
  ASSERT_TRUE(a.arm);
  EXPECT_EQ(a.project.arm.tip_motion.duration, run->move_time);
  EXPECT_NEAR(a.move_time, run->move_time, 1e-12);
  EXPECT_NEAR(a.sync.stretch_factor, run->move_time / 0.1, 1e-12);
  EXPECT_EQ(run->motion_start, 0.25);
  EXPECT_EQ(run->axes[0].time_offset, 0.25);
  EXPECT_EQ(a.time_offset, 0.0);
  EXPECT_DOUBLE_EQ(a.arm->tip.start, 0.25);
}

TEST(RunMulti, ErrorsAndCancellation) {
  auto belt = runMulti(io::defaultProject());
  ASSERT_FALSE(belt);
  EXPECT_EQ(belt.error().code, ErrorCode::kInvalidArgument);
  io::Project p = twoAxisRun();
  p.multi.axes[1].belt.motion.a_max = -1;
  auto bad = runMulti(p);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("axes[1].motion.a_max"), std::string::npos);
  MultiRunOptions o;
  o.inertia_points = 5;
  auto opt = runMulti(twoAxisRun(), o);
  ASSERT_FALSE(opt);
  EXPECT_NE(opt.error().message.find("multi.inertia_points"), std::string::npos);
  std::atomic<bool> cancel{true};
  MultiRunOptions c;
  c.cancel = &cancel;
  auto cancelled = runMulti(twoAxisRun(), c);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().code, ErrorCode::kCancelled);
}

TEST(RunMulti, TheReportNamesTheCommonTimeAndTheStretchFactors) {
  auto run = runMulti(twoAxisRun(), quick());
  ASSERT_TRUE(run);
  const nlohmann::json j = toJson(*run);
  EXPECT_EQ(j["move_time_s"].get<double>(), run->move_time);
  EXPECT_EQ(j["slowest_axis"], "base");
  EXPECT_EQ(j["axes"][1]["stretch_factor"].get<double>(), run->axes[1].sync.stretch_factor);
  EXPECT_TRUE(j["axes"][1].contains("inertia"));
  EXPECT_EQ(j["axes"][1]["inertia"]["worst"]["J_L_kgm2"].get<double>(),
            run->axes[1].inertia->worstSample().J_L);
}

}  // namespace
}  // namespace flexteach::pipeline
