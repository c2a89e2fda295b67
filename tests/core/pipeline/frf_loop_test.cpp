// Acceptance test of the FRF chain against theory: a simulated measurement of the soft belt
// (the paper's drive with K_L/5) excited by a Schroeder multisine through the ZOH simulation,
// with white noise, 10,000-count encoder quantisation and a 1–2 sample delay of the measured
// positions → excitation::estimateFrfPeriodic → pipeline::frfDataFromEstimate →
// identification::fitFrf (delay fitted). The truth: the simulated model's parameters and its
// modes (belt::BeltModel's resonance, √(K_L/J_L)/2π).
//
// What this test found (first version: K_L's truth outside its interval in 20 of 20 seeds, σ ≈
// 1.9, K_L −0.6 %): (1) the coherence noise band √((1 − γ̂²)/(2γ̂²N)) saturates on noise-
// dominated lines (γ̂² ≥ ~1/N), underestimating the load's weak high-frequency lines' error
// 3–10×; (2) weights from a line's own |Ĥ| grow with that line's error (a +2ε² bias of ln|H|).
// Fixed in the method: frfDataFromEstimate now passes the per-period spread averaged over ±10
// lines as FrfChannelData::std_dev (fitFrf divides it by the model's |H|), and fitFrf drops
// lines with ε > max_noise_band (0.2).
// Quantisation without enough noise is periodic, invisible to both noise bands (σ = 1 µrad:
// errors 30–5000× the band); the noise here (0.3 mrad ≈ half a count) dithers it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/excitation/frf.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/identification/identify_belt.hpp"
#include "flexteach/pipeline/fit_frf_run.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline {
namespace {

using identification::BeltParam;
using identification::FrfChannel;
constexpr double kT = 0.25e-3;
constexpr double kCountsPerRev = 10000.0;
constexpr double kPi = std::numbers::pi;

belt::BeltParams softLoopBelt() {
  belt::BeltParams p;
  p.K_L /= 5.0;
  return p;
}

// The project's values the fit starts from: 20–30 % off the truth.
belt::BeltParams startFrom(belt::BeltParams p) {
  p.J_M *= 1.2;
  p.J_L *= 0.8;
  p.K_L *= 1.25;
  p.D_L *= 1.3;
  return p;
}

#ifdef FLEXTEACH_SANITIZED
constexpr bool kSanitized = true;
constexpr int kDefaultSeeds = 3;
#else
constexpr bool kSanitized = false;
constexpr int kDefaultSeeds = 20;
#endif

double quantise(double theta) {
  const double q = 2 * kPi / kCountsPerRev;
  return std::round(theta / q) * q;
}

struct Excitation {
  double amplitude = 0.5;   // rad, peak of the commanded multisine
  double noise_rad = 3e-4;  // rad, standard deviation of the white noise on each position
  std::int64_t period = 8192;
  int periods = 9;  // the first is discarded
  bool quantised = true;
  double f_low_hz = 0.0, f_high_hz = 0.0;  // Hz; 0: excitation::defaultBand of the model
};

struct Measurement {
  Eigen::VectorXd u, motor, load;
  std::int64_t period = 0;
};

// The measured positions: θ(k − delay) + noise, quantised to the encoder's counts (0 before
// the log starts).
Measurement measure(const belt::BeltModel& model, const Excitation& s, unsigned seed, int delay) {
  excitation::SignalParams sp;
  sp.kind = excitation::SignalKind::kMultisine;
  sp.T = kT;
  sp.amplitude = s.amplitude;
  auto band = excitation::defaultBand(model, kT);
  EXPECT_TRUE(band);
  sp.f_low_hz = s.f_low_hz > 0.0 ? s.f_low_hz : band->f_low_hz;
  sp.f_high_hz = s.f_high_hz > 0.0 ? s.f_high_hz : band->f_high_hz;
  sp.period_samples = s.period;
  sp.periods = s.periods;
  auto sig = excitation::makeSignal(sp);
  EXPECT_TRUE(sig) << sig.error().message;
  auto y = simulation::simulateNumeric(model, sig->e, kT);
  EXPECT_TRUE(y) << y.error().message;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, s.noise_rad);
  const Eigen::Index n = sig->e.size();
  Measurement m{sig->e, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), s.period};
  for (Eigen::Index k = 0; k < n; ++k) {
    const bool logged = k >= delay;
    m.motor[k] = (logged ? y->motor_pos[k - delay] : 0.0) + noise(rng);
    m.load[k] = (logged ? y->load_pos[k - delay] : 0.0) + noise(rng);
    if (s.quantised) {
      m.motor[k] = quantise(m.motor[k]);
      m.load[k] = quantise(m.load[k]);
    }
  }
  return m;
}

Result<excitation::Frf> estimate(const Measurement& m) {
  excitation::PeriodicFrfParams fp;
  fp.T = kT;
  fp.period_samples = m.period;
  fp.transient_periods = 1;
  fp.ratio = excitation::RatioSpec{};
  return excitation::estimateFrfPeriodic(fp, m.u, {m.motor, m.load});
}

identification::FitFrfParams fitParams(const belt::BeltParams& truth) {
  identification::FitFrfParams p;
  p.initial = startFrom(truth);
  p.channels = {FrfChannel::kMotor, FrfChannel::kLoad};
  p.fit_delay = true;
  return p;
}

// Lowest coherence of a channel within ±5 % of f.
double coherenceNear(const excitation::Frf& frf, std::size_t channel, double f) {
  double lowest = 1.0;
  for (Eigen::Index i = 0; i < frf.f_hz.size(); ++i) {
    if (std::abs(frf.f_hz[i] / f - 1.0) <= 0.05) {
      lowest = std::min(lowest, frf.channels[channel].coherence[i]);
    }
  }
  return lowest;
}

TEST(FrfLoop, SimulatedSoftBeltMeasurementRecoversModesAndParameters) {
  const belt::BeltParams truth = softLoopBelt();
  auto model = belt::makeBeltModel(truth);
  ASSERT_TRUE(model);
  const double fr_true = model->resonance_hz;
  const double fa_true = std::sqrt(truth.K_L / truth.J_L) / (2 * kPi);
  const Excitation setup;
  // Under the sanitizers (-O1, instrumented Eigen) 20 seeds take minutes: the sanitizer tree runs
  // 3 for memory and UB checking; the statistical assertions need the 20 of the optimised tree.
  const int kSeeds = std::getenv("SEEDS") ? std::atoi(std::getenv("SEEDS")) : kDefaultSeeds;
  double z2[6] = {};
  int in_jm = 0, in_jl = 0, in_kl = 0, in_dl = 0, in_fr = 0, in_fa = 0;
  double worst_kl = 0, worst_jl = 0, worst_fr = 0, worst_fa = 0, gamma_min = 1, sigma_max = 0;
  double sigma_min = 1e9, band_sum = 0;
  for (unsigned seed = 1; seed <= static_cast<unsigned>(kSeeds); ++seed) {
    const int delay = 1 + static_cast<int>(seed % 2);
    const Measurement m = measure(*model, setup, seed, delay);
    auto frf = estimate(m);
    ASSERT_TRUE(frf) << frf.error().message;
    gamma_min =
        std::min({gamma_min, coherenceNear(*frf, 0, fr_true), coherenceNear(*frf, 1, fr_true)});
    auto data = frfDataFromEstimate(*frf, kT);
    ASSERT_TRUE(data) << data.error().message;
    auto r = identification::fitFrf(*data, fitParams(truth));
    ASSERT_TRUE(r) << r.error().message;
    auto inside = [](double v, double lo, double hi) { return lo <= v && v <= hi ? 1 : 0; };
    const auto& id = r->identified;
    in_jm += inside(truth.J_M, id[0].ci_low, id[0].ci_high);
    in_jl += inside(truth.J_L, id[1].ci_low, id[1].ci_high);
    in_kl += inside(truth.K_L, id[2].ci_low, id[2].ci_high);
    in_dl += inside(truth.D_L, id[3].ci_low, id[3].ci_high);
    in_fr += inside(fr_true, r->resonance_hz.ci_low, r->resonance_hz.ci_high);
    in_fa += inside(fa_true, r->antiresonance_hz.ci_low, r->antiresonance_hz.ci_high);
    worst_kl = std::max(worst_kl, std::abs(r->params.K_L / truth.K_L - 1));
    worst_jl = std::max(worst_jl, std::abs(r->params.J_L / truth.J_L - 1));
    worst_fr = std::max(worst_fr, std::abs(r->resonance_hz.value / fr_true - 1));
    worst_fa = std::max(worst_fa, std::abs(r->antiresonance_hz.value / fa_true - 1));
    const double zs[6] = {(id[0].value - truth.J_M) / id[0].std_error,
                          (id[1].value - truth.J_L) / id[1].std_error,
                          (id[2].value - truth.K_L) / id[2].std_error,
                          (id[3].value - truth.D_L) / id[3].std_error,
                          (r->resonance_hz.value - fr_true) / r->resonance_hz.std_error,
                          (r->antiresonance_hz.value - fa_true) / r->antiresonance_hz.std_error};
    for (int q = 0; q < 6; ++q) z2[q] += zs[q] * zs[q];
    sigma_min = std::min(sigma_min, r->sigma);
    sigma_max = std::max(sigma_max, r->sigma);
    band_sum += r->within_noise_band;
    EXPECT_NEAR(r->delay_s / kT, delay, 0.05) << "seed " << seed;
    std::printf(
        "[ seed %2u  ] delay %d: K_L %+.4f%% J_L %+.4f%% f_r %+.4f%% f_a %+.4f%%  sigma %.3f"
        "  in2band %.3f\n",
        seed, delay, 100 * (r->params.K_L / truth.K_L - 1), 100 * (r->params.J_L / truth.J_L - 1),
        100 * (r->resonance_hz.value / fr_true - 1),
        100 * (r->antiresonance_hz.value / fa_true - 1), r->sigma, r->within_noise_band);
  }
  std::cout << "[ figures  ] f_r " << fr_true << " Hz, f_a " << fa_true << " Hz; lowest γ² within"
            << " ±5 % of f_r " << gamma_min << "\n[ figures  ] inside 95 % intervals of " << kSeeds
            << " seeds: J_M " << in_jm << ", J_L " << in_jl << ", K_L " << in_kl << ", D_L "
            << in_dl << ", f_r " << in_fr << ", f_a " << in_fa
            << "\n[ figures  ] worst relative error: K_L " << worst_kl << ", J_L " << worst_jl
            << ", f_r " << worst_fr << ", f_a " << worst_fa << "; σ " << sigma_min << " … "
            << sigma_max << "; within 2 noise bands, mean " << band_sum / kSeeds << "\n";
  std::printf(
      "[ figures  ] rms of (estimate − truth)/SE: J_M %.2f J_L %.2f K_L %.2f D_L %.2f "
      "f_r %.2f f_a %.2f\n",
      std::sqrt(z2[0] / kSeeds), std::sqrt(z2[1] / kSeeds), std::sqrt(z2[2] / kSeeds),
      std::sqrt(z2[3] / kSeeds), std::sqrt(z2[4] / kSeeds), std::sqrt(z2[5] / kSeeds));
  EXPECT_GE(gamma_min, 0.9);
  EXPECT_LT(worst_fr, 0.01);
  EXPECT_LT(worst_fa, 0.01);
  EXPECT_LT(worst_kl, 0.03);
  EXPECT_LT(worst_jl, 0.03);
  // A calibrated 95 % interval covers the truth in X ~ Binomial(20, 0.95) of 20 seeds:
  // P(X >= 19) = 0.74, P(X >= 17) = 0.984; so ">= 19 of 20" for each of six correlated quantities
  // fails often for a right method. Asserted: >= 17 of 20 each, and the calibration itself, the
  // RMS of (estimate − truth)/SE within 0.75 … 1.25 (≈ 1 for right intervals). Figures of seeds
  // 1–60 (SEEDS=60): 56–59 of 60 inside, RMS 0.89–1.03. For other seed counts the coverage bound
  // is the mean minus 2.3 standard deviations of Binomial(n, 0.95) (17 of 20, 54 of 60).
  if (kSeeds < 20) return;  // too few seeds for the coverage statistics (sanitizer tree)
  const double n = kSeeds;
  const double least = 0.95 * n - 2.3 * std::sqrt(n * 0.05 * 0.95);
  for (int in : {in_jm, in_jl, in_kl, in_dl, in_fr, in_fa}) EXPECT_GE(in, least);
  for (double z : z2) {
    EXPECT_GT(std::sqrt(z / kSeeds), 0.75);
    EXPECT_LT(std::sqrt(z / kSeeds), 1.25);
  }
}

// resources/examples/soft-belt-excitation.json measured on a drive 15–30 % off its project:
// Kp = 15 1/s, f_a ≈ 30 Hz with ζ_a ≈ 0.002, so |H_M| falls by ~50 dB within a line of the
// anti-resonance; 3 averaged periods, white noise only. An earlier relative noise band from the
// average of ln|Ĥ| over ±10 lines overweighted the dip's lines ~30×: here σ 1.09–1.25 and D_L
// up to 16 % off (σ 2.15, D_L −54 % and 77 % within 2 noise bands on the GUI test's noise).
// With the absolute per-period spread divided by the model's |H| (iteratively reweighted):
// σ 0.96–1.04, D_L within 3 %, 84–88 % within 2 noise bands.
TEST(FrfLoop, DeepAntiResonanceDipOfTheSoftBeltExampleIsWeightedByTheModel) {
  belt::BeltParams truth;
  truth.Kp = 15.0;
  truth.Kv = 0.0023;
  truth.J_M = 1.5e-5;
  truth.J_L = 1.7e-5;
  truth.K_L = 0.6;
  truth.D_L = 2.6e-5;
  auto model = belt::makeBeltModel(truth);
  ASSERT_TRUE(model);
  Excitation setup;
  setup.amplitude = 0.43;
  setup.noise_rad = 2e-3 * setup.amplitude;
  setup.periods = 4;
  setup.quantised = false;
  setup.f_low_hz = 5.0;
  setup.f_high_hz = 120.0;
  const int seeds = kSanitized ? 1 : 6;
  double band_sum = 0.0;
  for (unsigned seed = 1; seed <= static_cast<unsigned>(seeds); ++seed) {
    const Measurement m = measure(*model, setup, seed, 0);
    auto frf = estimate(m);
    ASSERT_TRUE(frf) << frf.error().message;
    auto data = frfDataFromEstimate(*frf, kT);
    ASSERT_TRUE(data) << data.error().message;
    auto r = identification::fitFrf(*data, fitParams(truth));
    ASSERT_TRUE(r) << r.error().message;
    std::printf("[ seed %2u  ] sigma %.3f D_L %+.2f%% K_L %+.3f%% in2band %.3f\n", seed, r->sigma,
                100 * (r->params.D_L / truth.D_L - 1), 100 * (r->params.K_L / truth.K_L - 1),
                r->within_noise_band);
    EXPECT_GT(r->sigma, 0.85) << "seed " << seed;
    EXPECT_LT(r->sigma, 1.15) << "seed " << seed;
    EXPECT_NEAR(r->params.D_L, truth.D_L, 0.12 * truth.D_L) << "seed " << seed;
    EXPECT_NEAR(r->params.K_L, truth.K_L, 0.005 * truth.K_L) << "seed " << seed;
    EXPECT_NEAR(r->delay_s / kT, 0.0, 0.05) << "seed " << seed;
    EXPECT_GT(r->within_noise_band, 0.7) << "seed " << seed;
    band_sum += r->within_noise_band;
  }
  EXPECT_GT(band_sum / seeds, 0.8);
}

// The same run identified in the time domain (identifyBelt on u and the measured positions): the
// two fits agree within their intervals' scale, and the comparison's rows and JSON are complete.
TEST(FrfLoop, ComparedWithTheTimeDomainFitOfTheSameRun) {
  const belt::BeltParams truth = softLoopBelt();
  auto model = belt::makeBeltModel(truth);
  ASSERT_TRUE(model);
  Excitation setup;
  setup.periods =
      kSanitized ? 3 : setup.periods;  // identifyBelt on 73k samples: minutes under ASan
  const Measurement m = measure(*model, setup, 101, 1);
  auto frf = estimate(m);
  ASSERT_TRUE(frf) << frf.error().message;
  auto data = frfDataFromEstimate(*frf, kT);
  ASSERT_TRUE(data);
  auto f = identification::fitFrf(*data, fitParams(truth));
  ASSERT_TRUE(f) << f.error().message;
  identification::IdentifyData td;
  td.u = m.u;
  td.T = kT;
  td.t = Eigen::VectorXd::LinSpaced(m.u.size(), 0.0, kT * static_cast<double>(m.u.size() - 1));
  td.motor = m.motor;
  td.load = m.load;
  identification::IdentifyParams tp;
  tp.initial = startFrom(truth);
  auto t = identification::identifyBelt(td, tp);
  ASSERT_TRUE(t) << t.error().message;
  auto c = compareFits(*f, *t);
  ASSERT_TRUE(c) << c.error().message;
  std::cout << formatComparison(*c);
  ASSERT_EQ(c->rows.size(), 7u);         // J_M, J_L, K_L, D_L, delay, f_a, f_r
  for (std::size_t i = 0; i < 3; ++i) {  // J_M, J_L, K_L
    EXPECT_LT(std::abs(c->rows[i].relative_difference), 0.03) << c->rows[i].name;
  }
  EXPECT_NEAR(c->rows[4].frf_value / kT, 1.0, 0.05);
  EXPECT_NEAR(c->rows[4].time_value / kT, 1.0, 0.05);
  EXPECT_LT(std::abs(c->rows[5].relative_difference), 0.01);  // f_a
  EXPECT_LT(std::abs(c->rows[6].relative_difference), 0.01);  // f_r
  const nlohmann::json j = toJson(*f);
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][0]["lines"]["model_magnitude"].size(),
            static_cast<std::size_t>(frf->f_hz.size()));
  EXPECT_EQ(j["parameters"].size(), 4u);
  EXPECT_TRUE(j["noise_band"]["channels"].contains("load"));
}

}  // namespace
}  // namespace flexteach::pipeline
