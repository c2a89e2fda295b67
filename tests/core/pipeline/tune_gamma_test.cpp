// Auto-γ: the recommended filter pole under the drive's limits, against analytic optima.
#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"

namespace flexteach::pipeline {
namespace {

double spikeHeightOf(const BeltRun& run) {
  double h = 0.0;
  for (const auto& s : run.metrics.spikes) h = std::max(h, std::abs(s.peak));
  return h;
}

// The ZOH staircase adds a ripple to the motor's velocity of about Kp·Kv·v·T/(2 J_M)·T, 2.5 % of
// the spike at T = 250 µs, 0.5 % at 50 µs: a finer period makes the continuous prediction the
// reference.
constexpr double kFineT = 5e-5;

// A long acceleration phase (t_a = 0.12 s ≫ 12/γ) and no load damping: every switch is an
// isolated jump of ±a_max and the spike of the ideally compensated motor is exactly
// (J_L/K_L)·a_max·γ·27e⁻³/6 (analysis::predictedSpikePeak), linear in γ.
io::Project slowTuneBelt() {
  io::Project p = io::defaultProject();
  p.belt.drive.D_L = 0.0;
  p.belt.motion.a_max = 200.0;
  p.belt.motion.motor_limits = {};
  p.belt.motion.T = kFineT;
  return p;
}

Result<BeltRun> runAt(io::Project p, double gamma) {
  p.belt.compensation.gamma = gamma;
  return runBelt(p);
}

TEST(TuneGamma, ASpikeLimitBindsAtTheAnalyticGamma) {
  const io::Project p = slowTuneBelt();
  const double per_gamma = analysis::predictedSpikePeak(p.belt.drive, 1.0, p.belt.motion.a_max);
  const double expected_gamma = 400.0;
  TuneParams tp;
  tp.limits = TuneLimits{};
  tp.limits->spike = per_gamma * expected_gamma;
  tp.gamma_min = 100;
  tp.gamma_max = 1000;
  tp.scan_points = 11;
  auto r = tuneGamma(p, tp);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->recommended) << r->reason;
  EXPECT_NEAR(r->recommended->gamma, expected_gamma, 1e-2 * expected_gamma);
  EXPECT_TRUE(r->recommended->feasible());
  EXPECT_FALSE(r->at_scan_edge);
  // Checked on a fresh simulated run, not on the study's own numbers.
  auto run = runAt(p, r->recommended->gamma);
  ASSERT_TRUE(run);
  EXPECT_LE(spikeHeightOf(*run), *tp.limits->spike);
  EXPECT_DOUBLE_EQ(spikeHeightOf(*run), r->recommended->spike_height);
}

TEST(TuneGamma, TheRecommendationFitsATorqueLimitAndSettlesFirst) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits = {};
  p.belt.motion.motor_limits.torque = 0.02;  // N·m: γ = 130 needs 0.0295, u = r 0.0127
  auto r = tuneGamma(p);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->recommended) << r->reason;
  const TunePoint& best = *r->recommended;
  auto run = runAt(p, best.gamma);
  ASSERT_TRUE(run);
  EXPECT_LE(run->metrics.motor_max_abs_torque, 0.02);
  for (const auto& w : run->warnings) EXPECT_NE(w.code, "motor_torque_limit") << w.message;
  ASSERT_TRUE(best.settling_time);
  for (const auto& pt : r->scan) {
    if (pt.feasible() && pt.settling_time) {
      EXPECT_LE(*best.settling_time, *pt.settling_time);
    }
  }
  // The limit binds: a slightly larger γ breaks it.
  auto above = runAt(p, best.gamma * 1.01);
  ASSERT_TRUE(above);
  EXPECT_GT(above->metrics.motor_max_abs_torque, 0.02 * 0.999);
  EXPECT_LT(best.gamma, 130.0);
  ASSERT_TRUE(r->project_point);
  EXPECT_FALSE(r->project_point->feasible());
}

TEST(TuneGamma, AMarginLowersEveryLimit) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits = {};
  p.belt.motion.motor_limits.torque = 0.02;
  TuneParams tp;
  tp.margin = 0.1;
  auto r = tuneGamma(p, tp);
  ASSERT_TRUE(r && r->recommended);
  EXPECT_DOUBLE_EQ(*r->limits.torque, 0.018);
  EXPECT_LE(r->recommended->peak_torque, 0.018);
}

TEST(TuneGamma, AVelocityLimitBelowTheObjectiveNeedsAGentleGamma) {
  // The objective cruises at 24 rad/s; only a γ slow enough to smooth the velocity pulse (the
  // load then lags the objective) keeps the taught data and the motor under 20 rad/s.
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits = {};
  p.belt.motion.motor_limits.velocity = 20.0;
  auto r = tuneGamma(p);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->recommended) << r->reason;
  EXPECT_LE(std::max(r->recommended->taught_peak_velocity, r->recommended->motor_peak_velocity),
            20.0);
  EXPECT_LT(r->recommended->gamma, 20.0);
  // In a range of fast filters none fits, and the reason names the limit.
  TuneParams tp;
  tp.gamma_min = 100;
  tp.gamma_max = 1000;
  tp.scan_points = 5;
  r = tuneGamma(p, tp);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->recommended);
  EXPECT_NE(r->reason.find("velocity"), std::string::npos) << r->reason;
}

TEST(TuneGamma, WithoutLimitsTheScanEdgeIsReportedAsSuch) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits = {};
  TuneParams tp;
  tp.scan_points = 9;
  auto r = tuneGamma(p, tp);
  ASSERT_TRUE(r && r->recommended);
  EXPECT_TRUE(r->at_scan_edge);
  EXPECT_DOUBLE_EQ(r->recommended->gamma, r->scan.back().gamma);
}

TEST(TuneGamma, BadParametersNameTheField) {
  TuneParams tp;
  tp.tolerance = std::nan("");
  auto r = tuneGamma(io::defaultProject(), tp);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("tune.tolerance"), std::string::npos) << r.error().message;
  tp = {};
  tp.gamma_min = 100;
  tp.gamma_max = 50;
  r = tuneGamma(io::defaultProject(), tp);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("tune.gamma_max"), std::string::npos);
  tp = {};
  tp.limits = TuneLimits{};
  tp.limits->torque = -1;
  r = tuneGamma(io::defaultProject(), tp);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("tune.limits.torque"), std::string::npos);
}

TEST(TuneGamma, CancelStopsTheStudy) {
  std::atomic<bool> cancel{true};
  auto r = tuneGamma(io::defaultProject(), {}, {}, &cancel);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
}

TEST(TuneGamma, ProgressCountsEveryRunAndEndsAtTheTotal) {
  std::atomic<int> last{0}, last_total{0};
  TuneParams tp;
  tp.scan_points = 9;
  auto r = tuneGamma(io::defaultProject(), tp, [&](int done, int total) {
    if (done >= last.load()) {
      last = done;
      last_total = total;
    }
  });
  ASSERT_TRUE(r && r->recommended);
  EXPECT_FALSE(r->refinement.empty());  // the examples' velocity limit binds inside the scan
  EXPECT_EQ(last.load(), static_cast<int>(r->scan.size() + r->refinement.size()) + 1);
  EXPECT_EQ(last_total.load(), last.load());
}

TEST(MaxLimits, TheLargestAccelerationUnderASpikeLimitIsAnalytic) {
  const io::Project p = slowTuneBelt();
  const double gamma = 400.0, a_expected = 300.0;
  TuneParams tp;
  tp.limits = TuneLimits{};
  tp.limits->spike = analysis::predictedSpikePeak(p.belt.drive, gamma, a_expected);
  auto r = maxLimits(p, gamma, tp);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->max_a_max);
  EXPECT_NEAR(*r->max_a_max, a_expected, 1e-2 * a_expected);
  EXPECT_FALSE(r->a_max_unbounded);
  // A larger v_max shortens the cruise until the two −a_max switches merge into one −2·a_max
  // spike: bounded, below √(D·a_max) where the cruise vanishes.
  ASSERT_TRUE(r->max_v_max);
  EXPECT_GT(*r->max_v_max, p.belt.motion.v_max);
  EXPECT_LT(*r->max_v_max, std::sqrt(p.belt.motion.distance * p.belt.motion.a_max));
}

// The CLI's --max-* flags: what is given wins, the rest of velocity/acceleration/torque comes
// from the project, torque rate and spike only when given.
TEST(TuneLimitsOverProject, GivenLimitsWinTheProjectFillsTheRest) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits.velocity = 100.0;
  p.belt.motion.motor_limits.acceleration = 2e4;
  p.belt.motion.motor_limits.torque = 0.5;
  TuneLimits given;
  given.acceleration = 1e4;
  given.spike = 0.3;
  const TuneLimits l = limitsOverProject(p, given);
  EXPECT_EQ(l.velocity, 100.0);
  EXPECT_EQ(l.acceleration, 1e4);
  EXPECT_EQ(l.torque, 0.5);
  EXPECT_FALSE(l.torque_rate.has_value());
  EXPECT_EQ(l.spike, 0.3);
}

// [2 / move time, min(0.2π/T, 10 Ω)]: on the paper drive (T = 0.25 ms, Ω ≈ 2446 rad/s) the
// sampling bound 0.2π/T = 2513 rad/s is the smaller.
TEST(DefaultGammaRange, FromTheMoveTimeToTheSamplingOrBeltBound) {
  io::Project p = io::defaultProject();
  const GammaRange r = defaultGammaRange(p, 0.5);
  EXPECT_DOUBLE_EQ(r.min, 4.0);
  EXPECT_NEAR(r.max, 0.2 * 3.14159265358979 / 0.00025, 1e-9);
  p.belt.drive.K_L = 0.513;  // a soft belt: Ω/10 → 10 Ω ≈ 244.6 rad/s is the smaller
  EXPECT_NEAR(defaultGammaRange(p, 0.5).max, 10.0 * std::sqrt(0.513 * (1 / 1.5e-5 + 1 / 2e-5)),
              1e-9);
}

// Issue 22: a tune point runs metrics-only and takes its settling time and torque rate from the
// chunks as they go by. Both must equal what the stored series of the same run give, computed
// here by brute force (the last crossing of |θ_L − D| = tol, linearly interpolated; max |Δτ|/T).
TEST(TuneStreamed, SettlingTimeAndTorqueRateEqualTheStoredSeriesBruteForce) {
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;  // ~30,000 samples: two chunks of the streamed run
  TuneParams params;
  params.scan_points = 5;
  params.gamma_min = 100.0;
  params.gamma_max = 200.0;
  auto r = tuneGamma(p, params);
  ASSERT_TRUE(r) << r.error().message;
  for (const TunePoint& pt : r->scan) {
    io::Project q = p;
    q.belt.compensation.gamma = pt.gamma;
    q.belt.motion.settle_time = std::max(q.belt.motion.settle_time, 30.0 / pt.gamma);
    auto run = runBelt(q);
    ASSERT_TRUE(run) << run.error().message;
    const Eigen::VectorXd& e = run->compensated.load_error;
    const Eigen::VectorXd& t = run->t();
    const Eigen::Index n = e.size();
    ASSERT_GT(n, 16384) << "more than one chunk";
    ASSERT_LE(std::abs(e[n - 1]), params.tolerance) << "settled within the run (no held check)";
    Eigen::Index k = n - 1;
    while (k > 0 && std::abs(e[k - 1]) <= params.tolerance) --k;
    ASSERT_GT(k, 0);
    const double a = std::abs(e[k - 1]), b = std::abs(e[k]);
    const double crossing = t[k - 1] + (t[k] - t[k - 1]) * (a - params.tolerance) / (a - b);
    ASSERT_TRUE(pt.settling_time.has_value());
    EXPECT_EQ(*pt.settling_time, crossing) << "γ = " << pt.gamma;
    const Eigen::VectorXd& tau = run->compensated.motor_torque;
    double rate = 0.0;
    for (Eigen::Index j = 1; j < n; ++j) rate = std::max(rate, std::abs(tau[j] - tau[j - 1]));
    EXPECT_EQ(pt.peak_torque_rate, rate / q.belt.motion.T) << "γ = " << pt.gamma;
  }
}

}  // namespace
}  // namespace flexteach::pipeline
