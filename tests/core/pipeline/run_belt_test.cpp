#include "flexteach/pipeline/run_belt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/pipeline/reports.hpp"

namespace flexteach::pipeline {
namespace {

TEST(RunBelt, PaperCase) {
  auto run = runBelt(io::defaultProject());
  ASSERT_TRUE(run) << run.error().message;
  const auto& m = run->metrics;
  const Eigen::Index n = run->t().size();
  EXPECT_EQ(run->compensated.u.size(), n);
  EXPECT_EQ(run->load_ideal.size(), n);
  // The two simulations agree (issue 3: below 1e-9 rad and 1e-6 rad/s).
  EXPECT_LT(m.numerical_vs_analytical_position, 1e-9);
  EXPECT_LT(m.numerical_vs_analytical_velocity, 1e-6);
  // Vibration restraint: at least 100× less residual vibration than without compensation.
  EXPECT_GT(m.residual_vibration_uncompensated, 100.0 * m.residual_vibration_compensated);
  // The load arrives: final error well below the 1e-5 rad tolerance, and it settles.
  EXPECT_LT(std::abs(m.load_final_error), 1e-6);
  ASSERT_EQ(m.settling.size(), 3u);
  for (const auto& s : m.settling) EXPECT_TRUE(s.time.has_value()) << s.tolerance;
  // Spikes: the paper's switches are closer than W = 12/γ in pairs: two clusters.
  ASSERT_EQ(m.spikes.size(), 2u);
  EXPECT_EQ(m.spikes[0].switch_count, 2);
  EXPECT_GT(m.spikes[0].peak_to_peak, 0.0);
  EXPECT_TRUE(run->warnings.empty()) << run->warnings.front().message;
  // Taught data starts at 0 and ends at D.
  EXPECT_NEAR(run->compensated.u[0], 0.0, 1e-12);
  EXPECT_NEAR(run->compensated.u[n - 1], 6.28, 1e-9);
}

// Isolated acceleration switches (t_a = 0.24 s ≫ W = 12/γ). With D_L = 0 the ideal spike is the
// jerk term alone, (J_L/K_L) ΔA γ 27e⁻³/6 at t = 3/γ after the switch (hand-derived). The ZOH
// staircase perturbs the simulated spike at second order in T (ωT = 0.6 for the 390 Hz belt mode
// at T = 0.25 ms gives up to 26 %): the error falls ~4× per halving of T and is < 1 % at 31 µs.
TEST(RunBelt, IsolatedSpikesConvergeToClosedForm) {
  io::Project p = io::defaultProject();
  p.belt.motion.a_max = 100.0;
  p.belt.motion.distance = 12.0;
  p.belt.drive.D_L = 0.0;
  std::vector<double> worst;
  for (double T : {2.5e-4, 1.25e-4, 6.25e-5, 3.125e-5}) {
    p.belt.motion.T = T;
    auto run = runBelt(p);
    ASSERT_TRUE(run) << run.error().message;
    ASSERT_EQ(run->metrics.spikes.size(), 4u);
    double w = 0;
    for (const auto& s : run->metrics.spikes) {
      const double hand = analysis::predictedSpikePeak(p.belt.drive, 130.0, s.delta_a);
      w = std::max(w, std::abs(s.peak - hand) / std::abs(hand));
      // The sampled closed form peaks within a sample of 3/γ: 1e-4 relative.
      EXPECT_NEAR(*s.predicted_peak, hand, 1e-4 * std::abs(hand));
      EXPECT_NEAR(s.t_peak - s.switch_time, 3.0 / 130.0, 2 * T);
    }
    worst.push_back(w);
  }
  for (std::size_t i = 0; i + 1 < worst.size(); ++i) EXPECT_GT(worst[i] / worst[i + 1], 3.0);
  EXPECT_LT(worst.back(), 0.01);
  // With the paper's D_L, (D_L/K_L)·H·r̈ adds a sustained offset; the closed-form ideal dev
  // still predicts the simulated spikes (here at T = 31 µs, within 1 %).
  p.belt.drive.D_L = 5.2355e-4;
  auto damped = runBelt(p);
  ASSERT_TRUE(damped);
  for (const auto& s : damped->metrics.spikes) {
    ASSERT_TRUE(s.predicted_peak.has_value());
    EXPECT_NEAR(s.peak, *s.predicted_peak, 0.01 * std::abs(*s.predicted_peak));
  }
}

TEST(RunBelt, EveryMethodRuns) {
  io::Project p = io::defaultProject();
  double zoh = 0, tustin = 0;
  for (auto method :
       {compensation::Method::kExact, compensation::Method::kZoh, compensation::Method::kFoh,
        compensation::Method::kTustin, compensation::Method::kNone}) {
    BeltRunOptions o;
    o.method = method;
    auto run = runBelt(p, o);
    ASSERT_TRUE(run) << run.error().message;
    if (method == compensation::Method::kZoh) zoh = *run->metrics.compensation_vs_exact;
    if (method == compensation::Method::kTustin) tustin = *run->metrics.compensation_vs_exact;
    if (method == compensation::Method::kNone) {
      EXPECT_EQ(run->compensated.u, run->objective.pos);
      EXPECT_NEAR(run->metrics.residual_vibration_compensated,
                  run->metrics.residual_vibration_uncompensated, 1e-15);
    }
  }
  EXPECT_GT(zoh, tustin);
}

TEST(RunBelt, MotorTargetWarnsAboutLightlyDampedZeros) {
  io::Project p = io::defaultProject();
  p.belt.compensation.target = compensation::Target::kMotor;
  auto run = runBelt(p);
  ASSERT_TRUE(run) << run.error().message;
  bool found = false;
  for (const auto& w : run->warnings) found |= w.code == "lightly_damped_zeros";
  EXPECT_TRUE(found);
}

TEST(RunBelt, LimitsGiveWarnings) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits.torque = 0.01;
  p.belt.motion.motor_limits.velocity = 1.0;
  p.belt.motion.motor_limits.acceleration = 1.0;
  auto run = runBelt(p);
  ASSERT_TRUE(run);
  std::set<std::string> codes;
  for (const auto& w : run->warnings) codes.insert(w.code);
  EXPECT_TRUE(codes.count("motor_torque_limit"));
  EXPECT_TRUE(codes.count("motor_velocity_limit"));
  EXPECT_TRUE(codes.count("motor_acceleration_limit"));
}

TEST(RunBelt, BadInput) {
  io::Project p = io::defaultProject();
  p.belt.compensation.gamma = 0;
  auto r1 = runBelt(p);
  ASSERT_FALSE(r1);
  EXPECT_NE(r1.error().message.find("compensation.gamma"), std::string::npos);
  p = io::defaultProject();
  p.belt.compensation.gamma = -130;
  EXPECT_FALSE(runBelt(p));
  p = io::defaultProject();
  p.belt.motion.T = 0.5;  // longer than the 0.27 s move
  auto r2 = runBelt(p);
  ASSERT_FALSE(r2);
  EXPECT_EQ(r2.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(r2.error().message.find("motion.T"), std::string::npos);
  p = io::defaultProject();
  p.belt.drive.K_L = std::nan("");
  auto r3 = runBelt(p);
  ASSERT_FALSE(r3);
  EXPECT_NE(r3.error().message.find("drive.K_L"), std::string::npos);
  p = io::defaultProject();
  p.kind = io::ProjectKind::kArm;
  EXPECT_FALSE(runBelt(p));
}

TEST(RunBelt, CancelStopsTheRun) {
  std::atomic<bool> cancel{true};
  BeltRunOptions o;
  o.cancel = &cancel;
  auto run = runBelt(io::defaultProject(), o);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().code, ErrorCode::kCancelled);
}

TEST(RunBelt, ReportHasTheDocumentedKeys) {
  auto run = runBelt(io::defaultProject());
  ASSERT_TRUE(run);
  const auto j = beltReport(*run);
  for (const char* key : {"poles", "resonance_hz", "resonance_zeta", "move_time", "samples",
                          "taught", "motor", "load", "spikes", "residual_vibration",
                          "settling_time", "numerical_vs_analytical", "warnings"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["poles"].size(), 4u);
  EXPECT_TRUE(j["settling_time"].contains("1e-05"));
  EXPECT_TRUE(j["load"].contains("max_tracking_error_vs_Hr"));
}

}  // namespace
}  // namespace flexteach::pipeline
