// fitFrf against FRFs computed from theory (frf_theory.hpp: partial fractions over the roots of
// Q from Eigen's companion-matrix eigenvalues), independently of the fit and of lti.

#include "flexteach/identification/fit_frf.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>

#include "core/identification/frf_theory.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/lti/frequency_response.hpp"

namespace flexteach::identification {
namespace {

using namespace frf_theory;

void expectRel(double value, double truth, double tol, const char* what) {
  EXPECT_LT(std::abs(value / truth - 1.0), tol) << what << " = " << value << ", truth " << truth;
}

void expectRecovers(const FitFrfResult& r, const BeltParams& truth, double tol) {
  expectRel(r.params.J_M, truth.J_M, tol, "J_M");
  expectRel(r.params.J_L, truth.J_L, tol, "J_L");
  expectRel(r.params.K_L, truth.K_L, tol, "K_L");
  expectRel(r.params.D_L, truth.D_L, tol, "D_L");
}

TEST(FitFrf, TheoryMatchesLtiDiscreteResponse) {
  // The test's partial-fraction G_d agrees with lti::discreteResponse (a different method) to
  // 1e-8: at 0.45/T the load's |G_d| is ~1e-4 of its DC value, a difference of O(1) terms in
  // both methods (lti's expm of A·T, ‖A T‖ ~ 900, costs a few digits too).
  const BeltParams b = paperBelt();
  auto m = belt::makeBeltModel(b);
  ASSERT_TRUE(m);
  auto d = lti::discretize(m->physical, kT, lti::Hold::kZoh);
  ASSERT_TRUE(d);
  const Eigen::VectorXd f = logLines(20);
  const TrueFrf h = trueFrf(b, f, 0.0, true);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    auto y = lti::discreteResponse(*d, 2 * kPi * f[i]);
    ASSERT_TRUE(y);
    EXPECT_LT(std::abs((*y)[0] / h.motor[i] - 1.0), 1e-8) << f[i];
    EXPECT_LT(std::abs((*y)[2] / h.load[i] - 1.0), 1e-8) << f[i];
  }
}

// A measured ratio next to motor and load repeats their information: by default only motor and
// load are fitted; asked for, the ratio alone is.
TEST(FitFrf, DefaultChannelsLeaveOutAMeasuredRatioWhenMotorAndLoadAreThere) {
  const BeltParams truth = softBelt();
  FrfData d = makeData(truth);
  d.ratio = channelOf(d.load->H.cwiseQuotient(d.motor->H));
  FitFrfParams p;
  p.initial = startFrom(truth);
  auto r = fitFrf(d, p);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->channels.size(), 2u);
  EXPECT_EQ(r->channels[0].channel, FrfChannel::kMotor);
  EXPECT_EQ(r->channels[1].channel, FrfChannel::kLoad);
  p.channels = {FrfChannel::kRatio};
  p.free = {BeltParam::kK_L, BeltParam::kD_L};
  p.fit_delay = false;
  auto ratio = fitFrf(d, p);
  ASSERT_TRUE(ratio) << ratio.error().message;
  ASSERT_EQ(ratio->channels.size(), 1u);
  EXPECT_EQ(ratio->channels[0].channel, FrfChannel::kRatio);
}

TEST(FitFrf, NoiseFreeRecoversParameters) {
  for (const BeltParams& truth : {paperBelt(), softBelt()}) {
    FitFrfParams p;
    p.initial = startFrom(truth);
    auto r = fitFrf(makeData(truth), p);
    ASSERT_TRUE(r) << r.error().message;
    expectRecovers(*r, truth, 1e-6);
    EXPECT_LT(std::abs(r->delay_s), 1e-6 * kT);
    EXPECT_TRUE(r->delay_fitted);
    EXPECT_EQ(r->channels.size(), 2u);
    EXPECT_LT(r->channels[0].rms_log_magnitude, 1e-8);
    EXPECT_TRUE(std::isnan(r->within_noise_band));  // no coherence: no band
    std::cout << "[ figures  ] K_L " << truth.K_L << ": starts " << r->starts << ", evaluations "
              << r->evaluations << ", condition " << r->condition_number << "\n";
  }
}

TEST(FitFrf, NoiseFreeRecoversDelayOfOneAndAHalfSamples) {
  for (const BeltParams& truth : {paperBelt(), softBelt()}) {
    FitFrfParams p;
    p.initial = startFrom(truth);
    auto r = fitFrf(makeData(truth, 1.5), p);
    ASSERT_TRUE(r) << r.error().message;
    expectRecovers(*r, truth, 1e-6);
    EXPECT_NEAR(r->delay_s / kT, 1.5, 1e-6);
    // Motor only.
    FrfData d = makeData(truth, 1.5);
    d.load.reset();
    auto rm = fitFrf(d, p);
    ASSERT_TRUE(rm) << rm.error().message;
    expectRecovers(*rm, truth, 1e-6);
    EXPECT_NEAR(rm->delay_s / kT, 1.5, 1e-6);
  }
}

TEST(FitFrf, ServoGainsWithMotorAndLoad) {
  // Kp is identifiable with the mechanical parameters; Kv is not: scaling Kv, J_M, J_L, K_L and
  // D_L together leaves both position FRFs unchanged (no torque is measured).
  const BeltParams truth = paperBelt();
  FitFrfParams p;
  p.initial = startFrom(truth);
  p.initial.Kp *= 1.2;
  p.free = {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L, BeltParam::kD_L, BeltParam::kKp};
  auto r = fitFrf(makeData(truth, 1.0), p);
  ASSERT_TRUE(r) << r.error().message;
  expectRecovers(*r, truth, 1e-6);
  expectRel(r->params.Kp, truth.Kp, 1e-6, "Kp");
  p.free.push_back(BeltParam::kKv);
  p.initial.Kv *= 0.8;
  auto bad = fitFrf(makeData(truth, 1.0), p);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(bad.error().message.find("not identifiable from the motor and load channels"),
            std::string::npos)
      << bad.error().message;
}

TEST(FitFrf, ModesEqualClosedForms) {
  for (const BeltParams& truth : {paperBelt(), softBelt()}) {
    FitFrfParams p;
    p.initial = startFrom(truth);
    auto r = fitFrf(makeData(truth, 1.5), p);
    ASSERT_TRUE(r) << r.error().message;
    const BeltParams& b = r->params;
    const double fa = std::sqrt(b.K_L / b.J_L) / (2 * kPi);
    const double za = b.D_L / (2 * std::sqrt(b.K_L * b.J_L));
    const auto [fr, zr] = resonanceOf(b);
    ASSERT_TRUE(r->has_resonance);
    EXPECT_LT(std::abs(r->antiresonance_hz.value / fa - 1), 1e-9);
    EXPECT_LT(std::abs(r->antiresonance_zeta.value / za - 1), 1e-9);
    EXPECT_LT(std::abs(r->resonance_hz.value / fr - 1), 1e-9);
    EXPECT_LT(std::abs(r->resonance_zeta.value / zr - 1), 1e-9);
    // And the truth's (the fit is 1e-6 accurate).
    const auto [fr_true, zr_true] = resonanceOf(truth);
    EXPECT_LT(std::abs(r->resonance_hz.value / fr_true - 1), 1e-6);
    EXPECT_LT(std::abs(r->resonance_zeta.value / zr_true - 1), 1e-5);
    EXPECT_LT(std::abs(r->antiresonance_hz.value * 2 * kPi / std::sqrt(truth.K_L / truth.J_L) - 1),
              1e-6);
    EXPECT_LE(r->resonance_hz.ci_low, r->resonance_hz.value);
    EXPECT_GE(r->resonance_hz.ci_high, r->resonance_hz.value);
  }
}

// H_meas = H·(1 + ε(n₁ + j n₂)), n ~ N(0, 1), ε = √((1 − γ²)/(2γ²N)): the Bendat & Piersol
// noise of the stated coherence γ² and averages N.
FrfData noisyData(const BeltParams& truth, unsigned seed, double N) {
  FrfData d = makeData(truth, 1.5);
  std::mt19937 gen(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Index n = d.f_hz.size();
  for (auto* c : {&d.motor, &d.load}) {
    Eigen::VectorXd g2(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      g2[i] = 0.85 + 0.14 * (0.5 + 0.5 * std::cos(static_cast<double>(i) / 7.0));
      const double eps = std::sqrt((1 - g2[i]) / (2 * g2[i] * N));
      (*c)->H[i] *= cd(1.0 + eps * n01(gen), eps * n01(gen));
    }
    (*c)->coherence = g2;
    (*c)->averages = N;
  }
  return d;
}

TEST(FitFrf, NoisyFrfTruthInside95PercentIntervals) {
  const BeltParams truth = paperBelt();
  const auto [fr_true, zr_true] = resonanceOf(truth);
  const double fa_true = std::sqrt(truth.K_L / truth.J_L) / (2 * kPi);
  constexpr int kSeeds = 20;
  int in_jm = 0, in_jl = 0, in_kl = 0, in_dl = 0, in_fr = 0, in_fa = 0, in_delay = 0;
  double worst_kl = 0, worst_jl = 0, worst_fr = 0, worst_fa = 0, band_min = 1, band_sum = 0;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    FitFrfParams p;
    p.initial = startFrom(truth);
    auto r = fitFrf(noisyData(truth, seed, 8.0), p);
    ASSERT_TRUE(r) << r.error().message;
    auto inside = [](double v, double lo, double hi) { return lo <= v && v <= hi ? 1 : 0; };
    const auto& id = r->identified;
    in_jm += inside(truth.J_M, id[0].ci_low, id[0].ci_high);
    in_jl += inside(truth.J_L, id[1].ci_low, id[1].ci_high);
    in_kl += inside(truth.K_L, id[2].ci_low, id[2].ci_high);
    in_dl += inside(truth.D_L, id[3].ci_low, id[3].ci_high);
    in_fr += inside(fr_true, r->resonance_hz.ci_low, r->resonance_hz.ci_high);
    in_fa += inside(fa_true, r->antiresonance_hz.ci_low, r->antiresonance_hz.ci_high);
    const double t_se = r->t_quantile * r->delay_std_error;
    in_delay += inside(1.5 * kT, r->delay_s - t_se, r->delay_s + t_se);
    worst_kl = std::max(worst_kl, std::abs(r->params.K_L / truth.K_L - 1));
    worst_jl = std::max(worst_jl, std::abs(r->params.J_L / truth.J_L - 1));
    worst_fr = std::max(worst_fr, std::abs(r->resonance_hz.value / fr_true - 1));
    worst_fa = std::max(worst_fa, std::abs(r->antiresonance_hz.value / fa_true - 1));
    band_min = std::min(band_min, r->within_noise_band);
    band_sum += r->within_noise_band;
    for (const Warning& w : r->warnings) ADD_FAILURE() << w.code << ": " << w.message;
    EXPECT_GT(r->sigma, 0.85);  // the weights are the noise's inverse standard deviation
    EXPECT_LT(r->sigma, 1.15);
  }
  std::cout << "[ figures  ] inside 95 % intervals of " << kSeeds << " seeds: J_M " << in_jm
            << ", J_L " << in_jl << ", K_L " << in_kl << ", D_L " << in_dl << ", f_r " << in_fr
            << ", f_a " << in_fa << ", delay " << in_delay << "\n"
            << "[ figures  ] worst relative error: K_L " << worst_kl << ", J_L " << worst_jl
            << ", f_r " << worst_fr << ", f_a " << worst_fa
            << "\n[ figures  ] fraction of lines within 2 noise bands: mean " << band_sum / kSeeds
            << ", lowest " << band_min << " (expected 1 − e⁻² = 0.865)\n";
  EXPECT_LT(worst_kl, 0.03);
  EXPECT_LT(worst_jl, 0.03);
  EXPECT_LT(worst_fr, 0.01);
  EXPECT_LT(worst_fa, 0.01);
  for (int in : {in_jm, in_jl, in_kl, in_dl, in_fr, in_fa}) EXPECT_GE(in, kSeeds - 1);
}

// The ratio θ_L/θ_M: fixes K_L/J_L and ζ_a (J_L here is held 25 % off).
TEST(FitFrf, RatioRecoversAntiresonanceAndRefusesServoGains) {
  const BeltParams truth = paperBelt();
  const double wa2 = truth.K_L / truth.J_L;
  const double za = truth.D_L / (2 * std::sqrt(truth.K_L * truth.J_L));
  FitFrfParams p;
  p.initial = truth;
  p.initial.J_L *= 1.25;
  p.initial.K_L *= 0.8;
  p.initial.D_L *= 1.3;
  p.free = {BeltParam::kK_L, BeltParam::kD_L};
  p.channels = {FrfChannel::kRatio};
  // Continuous: the ratio is exactly K_L/(J_L s² + D_L s + K_L), for every J_L.
  {
    FrfData d = makeData(truth, 0.0, false);
    d.ratio = channelOf(d.load->H.cwiseQuotient(d.motor->H));
    d.motor.reset();
    d.load.reset();
    FitFrfParams pc = p;
    pc.model = FrfModel::kContinuous;
    auto r = fitFrf(d, pc);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_FALSE(r->delay_fitted);  // the delay cancels in the ratio
    EXPECT_LT(std::abs(r->params.K_L / r->params.J_L / wa2 - 1), 1e-9);
    EXPECT_LT(std::abs(r->antiresonance_zeta.value / za - 1), 1e-8);
    EXPECT_LT(std::abs(r->antiresonance_hz.value * 2 * kPi / std::sqrt(wa2) - 1), 1e-9);
  }
  // Sampled, the ratio formed from the motor and load channels (with a delay, which cancels):
  // aliasing makes the sampled ratio depend slightly on J_L itself.
  {
    auto r = fitFrf(makeData(truth, 1.5), p);
    ASSERT_TRUE(r) << r.error().message;
    const double e_wa = std::abs(r->params.K_L / r->params.J_L / wa2 - 1);
    const double e_za = std::abs(r->antiresonance_zeta.value / za - 1);
    std::cout << "[ figures  ] sampled ratio, J_L 25 % off: K_L/J_L off by " << e_wa << ", ζ_a by "
              << e_za << "\n";
    EXPECT_LT(e_wa, 1e-3);
    EXPECT_LT(e_za, 1e-2);
  }
  // Kp, Kv (and J_M) do not enter the ratio: refused by name.
  for (auto extra : {std::vector<BeltParam>{BeltParam::kKp},
                     std::vector<BeltParam>{BeltParam::kKp, BeltParam::kKv},
                     std::vector<BeltParam>{BeltParam::kJ_M}}) {
    FitFrfParams q = p;
    q.free.insert(q.free.end(), extra.begin(), extra.end());
    auto r = fitFrf(makeData(truth), q);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::kInfeasible);
    for (BeltParam e : extra) {
      EXPECT_NE(r.error().message.find(std::string(beltParamName(e))), std::string::npos)
          << r.error().message;
    }
    EXPECT_NE(r.error().message.find("ratio"), std::string::npos);
  }
  FitFrfParams all = p;
  all.free = {BeltParam::kJ_L, BeltParam::kK_L, BeltParam::kD_L};
  auto r = fitFrf(makeData(truth), all);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("J_L, K_L, D_L"), std::string::npos) << r.error().message;
}

TEST(FitFrf, BandLimitsTheLinesUsed) {
  const BeltParams truth = softBelt();
  FitFrfParams p;
  p.initial = startFrom(truth);
  p.f_min_hz = 20.0;
  p.f_max_hz = 600.0;
  auto r = fitFrf(makeData(truth, 1.5), p);
  ASSERT_TRUE(r) << r.error().message;
  expectRecovers(*r, truth, 1e-6);
  std::size_t in_band = 0;
  for (Eigen::Index i = 0; i < r->f_hz.size(); ++i) {
    const bool in = r->f_hz[i] >= 20.0 && r->f_hz[i] <= 600.0;
    in_band += in ? 1 : 0;
    EXPECT_EQ(r->channels[0].weight[i] > 0, in) << i;
  }
  EXPECT_EQ(r->band_lines, in_band);
  EXPECT_EQ(r->residuals, 2 * 2 * in_band);
  EXPECT_EQ(r->channels[0].model.size(), r->f_hz.size());  // the overlay covers every line
}

}  // namespace
}  // namespace flexteach::identification
