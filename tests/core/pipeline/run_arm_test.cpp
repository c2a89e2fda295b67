// runArm's general path (Hosono's FT, ArmRunOptions::Method::kIlt) on the two arm examples after
// the issue-8 speed-up (θ and θ̇ from one set of
// evaluations of Θ, cheaper G_tip): against the residue series (independent, docs/design.md §9.3),
// against its numerical derivative for θ̇, and against values of the previous implementation
// (separate θ and θ̇ inversions, std::exp/std::sqrt/complex division throughout; printed at
// main 589ecf9 with %.17g).
#include "flexteach/pipeline/run_arm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "flexteach/arm/hub_inversion.hpp"

namespace {

using namespace flexteach;

io::Project example(std::string_view file) {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == file) {
      auto p = io::parseProject(e.json);
      EXPECT_TRUE(p) << p.error().message;
      return *p;
    }
  }
  ADD_FAILURE() << file << " is not embedded";
  return {};
}

struct Reference {
  double t, theta, velocity;
};

bool nearSwitch(const arm::TipTrajectory& tip, double t, double margin) {
  for (const auto& sw : tip.switches) {
    if (std::abs(t - sw.t) < margin) return true;
  }
  return false;
}

void checkAgainstPrevious(const pipeline::ArmRun& r, const std::vector<Reference>& ref) {
  for (const Reference& x : ref) {
    const auto k = static_cast<Eigen::Index>(std::lround(x.t / r.T()));
    ASSERT_NEAR(r.t[k], x.t, 1e-12);
    // The previous values to ~1e−13 (measured: ≤ 2.3e−13 rad, 2e−12 rad/s over all samples);
    // the bounds leave room for a different libm but not for a changed k sequence.
    EXPECT_NEAR(r.hub[k], x.theta, 1e-11) << "t=" << x.t;
    EXPECT_NEAR(r.hub_vel[k], x.velocity, 1e-10) << "t=" << x.t;
  }
}

pipeline::ArmRunOptions generalPath() {
  pipeline::ArmRunOptions o;
  o.method = pipeline::ArmRunOptions::Method::kIlt;
  return o;
}

TEST(RunArmSpeedUp, PaperArmMatchesThePreviousImplementationAndTheResidueSeries) {
  const io::Project p = example("paper-arm.json");
  auto r = pipeline::runArm(p, generalPath());
  ASSERT_TRUE(r) << r.error().message;
  checkAgainstPrevious(*r, {{0.0, 2.047565092392476e-09, 6.73354854416356e-08},
                            {0.3, 3.9432377964615854e-05, 0.0012967593149613133},
                            {0.5, 0.02121429633163499, 0.3722889251412646},
                            {0.75, 0.16740571895516063, 0.9997527562860994},
                            {1.0, 0.4999999860156988, 1.2554518471215563},
                            {1.25, 0.8325942750890917, 0.9997252539452406},
                            {1.5, 0.9787857178364352, 0.3724184482634305},
                            {1.75, 0.9999923864430846, 0.000253792316550133},
                            {2.0, 1.0000000025393685, 1.0764297857361635e-05}});
  EXPECT_EQ(r->metrics.ilt_k, 4096);
  // Independent: the residue series (60 zero pairs) away from the switch instants, where it
  // converges; θ to the project's tolerance 1e−7 (plus the series' own error), θ̇ against the
  // series' central difference (h = 1e−4 s: O(h²θ‴) ≲ 1e−6) to the velocity tolerance scale.
  double worst = 0.0, worst_v = 0.0;
  for (Eigen::Index k = 0; k < r->t.size(); k += 5) {
    const double t = r->t[k];
    if (nearSwitch(r->tip, t, 0.05)) continue;
    worst = std::max(worst, std::abs(r->hub[k] - arm::hubAngleResidueSeries(r->model, r->tip, t)));
    const double h = 1e-4;
    const double dv = (arm::hubAngleResidueSeries(r->model, r->tip, t + h) -
                       arm::hubAngleResidueSeries(r->model, r->tip, t - h)) /
                      (2 * h);
    worst_v = std::max(worst_v, std::abs(r->hub_vel[k] - dv));
  }
  EXPECT_LT(worst, 3e-7);
  EXPECT_LT(worst_v, 1e-4);
}

TEST(RunArmSpeedUp, PayloadArmMatchesThePreviousImplementation) {
  const io::Project p = example("paper-arm-payload.json");
  auto r = pipeline::runArm(p, generalPath());
  ASSERT_TRUE(r) << r.error().message;
  checkAgainstPrevious(*r, {{0.0, 7.941036603964466e-09, 2.6114605910425983e-07},
                            {0.3, 0.00015292995135577047, 0.005029199597990709},
                            {0.5, 0.06899259205349186, 0.8835582758576607},
                            {0.75, 0.26289656854329685, 0.99891566309994},
                            {1.0, 0.5000000293885248, 0.2106167123128382},
                            {1.25, 0.7371033830964601, 0.9976674412907373},
                            {1.5, 0.9310074229084202, 0.8990781850446913},
                            {1.75, 0.9999705286569827, 0.0010986815967128176},
                            {2.0, 0.9999999236124202, -0.00025258773239076487},
                            {2.25, 1.0000000280986325, 0.00022043878813481194},
                            {2.5, 0.9999999871930468, 4.493737533661254e-05}});
  EXPECT_TRUE(r->metrics.swing_back);
}

TEST(RunArmSpeedUp, VelocityOnEverySecondPointEqualsTheSeparateInversion) {
  // velocity_every = 2 (as runArm uses it) against a velocity-only inversion on those points.
  const io::Project p = example("paper-arm.json");
  auto model = arm::BeamModel::make(p.arm.arm);
  auto tip = arm::tipTrajectory(p.arm.tip_motion, p.arm.arm.l);
  ASSERT_TRUE(model && tip);
  std::vector<double> t, even;
  for (int i = 0; i <= 40; ++i) t.push_back(0.05 * i);
  for (std::size_t i = 0; i < t.size(); i += 2) even.push_back(t[i]);
  arm::HubInversionOptions o;
  o.ilt.adaptive = true;
  o.ilt.tolerance = 1e-7;
  o.ilt.k_max = 4096;
  o.velocity_tolerance = 1e-5;
  o.velocity_every = 2;
  auto both = arm::invertHubAngle(*model, *tip, t, o);
  o.velocity_every = 1;
  o.angle = false;
  auto vel = arm::invertHubAngle(*model, *tip, even, o);
  ASSERT_TRUE(both && vel);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (i % 2 == 1) {
      EXPECT_EQ(both->velocity[k], 0.0);
    } else {
      EXPECT_NEAR(both->velocity[k], vel->velocity[k / 2], 1e-12) << t[i];
    }
  }
  o.velocity_every = 0;
  EXPECT_FALSE(arm::invertHubAngle(*model, *tip, t, o));
}

// The fast path (the default): every shipped arm example meets its tolerance without a warning,
// agrees with Hosono's FT (hub_fast_vs_ilt, and here the general path at every sample within
// Hosono's own error estimate), and keeps the pre-/post-actuation and swing-back of the general
// path.
TEST(RunArmFast, ExamplesMeetTheirToleranceWithoutWarningsAndMatchTheGeneralPath) {
  for (const char* file : {"paper-arm.json", "paper-arm-payload.json"}) {
    const io::Project p = example(file);
    auto fast = pipeline::runArm(p);
    auto ilt = pipeline::runArm(p, generalPath());
    ASSERT_TRUE(fast && ilt) << file;
    const pipeline::ArmMetrics& m = fast->metrics;
    EXPECT_EQ(m.method, "residue_series") << file;
    EXPECT_TRUE(m.fallback_reason.empty());
    EXPECT_TRUE(fast->warnings.empty()) << file << ": " << fast->warnings.front().code;
    EXPECT_LE(m.fast_error_estimate, p.arm.ilt.tolerance);
    EXPECT_EQ(m.switch_samples, 3);  // the three switch instants of the bang-bang target
    EXPECT_EQ(m.series_samples + m.switch_samples, fast->t.size());
    EXPECT_GT(m.series_terms, 5);
    EXPECT_GE(m.hub_fast_vs_ilt_points, 8);
    EXPECT_LE(m.hub_fast_vs_ilt, 10 * m.hub_fast_vs_ilt_ilt_error + p.arm.ilt.tolerance);
    EXPECT_NEAR(fast->hub[fast->hub.size() - 1], 1.0, 1e-8);  // the post-actuation's tail
    // Hosono's FT at the examples' settings (k_max 4096) is off by up to ~1.5e−6 rad near the
    // switches, 10–20 times its own estimate there (the fast path agrees with the long-double
    // series to 1e−9: residue_expansion_test); at every sample the two agree to that.
    double worst = 0.0;
    for (Eigen::Index k = 0; k < fast->t.size(); ++k) {
      worst = std::max(worst, std::abs(fast->hub[k] - ilt->hub[k]));
    }
    EXPECT_LT(worst, 3e-6) << file;
    EXPECT_GT(worst, 0.0);
    EXPECT_NEAR(m.pre_actuation_s, ilt->metrics.pre_actuation_s, 1e-12);
    EXPECT_NEAR(m.post_actuation_s, ilt->metrics.post_actuation_s, 1e-12);
    EXPECT_EQ(m.swing_back, ilt->metrics.swing_back);
    EXPECT_LT(m.forward_check_max_error, 1e-4);
    EXPECT_NEAR(m.hub_min_velocity, ilt->metrics.hub_min_velocity, 1e-3);
  }
}

TEST(RunArmFast, CheckOnEverySampleAndTheFallbackForDamping) {
  io::Project p = example("paper-arm.json");
  p.arm.tip_motion.T = 0.02;
  pipeline::ArmRunOptions o;
  o.check_every_sample = true;
  auto r = pipeline::runArm(p, o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->metrics.hub_fast_vs_ilt_points, r->t.size());
  EXPECT_LE(r->metrics.hub_fast_vs_ilt, 10 * r->metrics.hub_fast_vs_ilt_ilt_error + 1e-7);
  p.arm.arm.c = 1e-4;
  p.arm.ilt.k_max = 256;
  auto d = pipeline::runArm(p);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->metrics.method, "ilt");
  EXPECT_NE(d->metrics.fallback_reason.find("arm.c = 0"), std::string::npos);
  EXPECT_TRUE(std::isnan(d->metrics.hub_fast_vs_ilt));
  for (char c : d->hub_method) EXPECT_EQ(c, 2);
}

}  // namespace

namespace flexteach::pipeline {
namespace {

// Issue 18: a servo period as long as the move used to give one sample and exit 0.
TEST(RunArmInput, APeriodTooCoarseForTheMoveIsRefusedNamingTheField) {
  for (const double T : {1e308, 0.5, 0.06}) {
    io::Project p = example("paper-arm.json");
    p.arm.tip_motion.T = T;
    auto run = runArm(p);
    ASSERT_FALSE(run) << "T = " << T;
    EXPECT_EQ(run.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(run.error().message.rfind("tip_motion.T = ", 0), 0u) << run.error().message;
  }
  io::Project p = example("paper-arm.json");
  p.arm.tip_motion.T = 0.05;  // 20 samples of P2's 1 s move: allowed
  EXPECT_TRUE(runArm(p));
}

}  // namespace
}  // namespace flexteach::pipeline
