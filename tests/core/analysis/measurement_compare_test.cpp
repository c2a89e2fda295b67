// Measured vs simulated against analytic signals: a quintic rest-to-rest move and a sine, shifted
// by a known offset (1.37 ms at dt = 0.25 ms, 5.48 samples), with and without seeded noise, a
// constant bias and a velocity spike of known height.
#include "flexteach/analysis/measurement_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace flexteach::analysis {
namespace {

constexpr double kDt = 0.25e-3;     // s
constexpr double kShift = 1.37e-3;  // s, the measurement is late by this
constexpr double kSpan = 0.4;       // s, simulated horizon
constexpr double kD = 6.28;         // rad, move distance
constexpr double kStart = 0.05;     // s, move start
constexpr double kMove = 0.25;      // s, move duration

// Quintic rest-to-rest move from kStart over kMove.
double quintic(double t) {
  const double x = std::clamp((t - kStart) / kMove, 0.0, 1.0);
  return kD * x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
}

struct Signals {
  std::vector<double> sim, t, meas;
  [[nodiscard]] UniformSignal simulated() const { return {0.0, kDt, sim}; }
  [[nodiscard]] SampledSignal measured() const { return {t, meas}; }
};

// sim on k·dt over [0, kSpan]; measured f(t − shift) + bias (+ noise) on the times given.
template <typename F>
Signals make(F f, const std::vector<double>& times, double shift, double bias = 0.0,
             double noise = 0.0, unsigned seed = 1) {
  Signals s;
  const auto n = static_cast<std::size_t>(std::lround(kSpan / kDt)) + 1;
  for (std::size_t k = 0; k < n; ++k) s.sim.push_back(f(static_cast<double>(k) * kDt));
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  s.t = times;
  for (double ti : times) s.meas.push_back(f(ti - shift) + bias + noise * normal(rng));
  return s;
}

std::vector<double> grid(double t0, double t1, double dt) {
  std::vector<double> t;
  for (double k = 0; t0 + k * dt <= t1 + 1e-12; k += 1.0) t.push_back(t0 + k * dt);
  return t;
}

TEST(MeasurementCompare, QuinticShiftIsRecoveredNoiseFree) {
  const Signals s = make(quintic, grid(0.0, kSpan, kDt), kShift);
  auto c = compareChannel(s.simulated(), s.measured());
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c->offset_estimated);
  EXPECT_FALSE(c->offset_at_limit);
  EXPECT_NEAR(c->offset_s, kShift, 1e-6 * kDt);
  EXPECT_GT(c->correlation, 0.999999);
  // After aligning only the spline's interpolation error remains (x⁗ ≈ 360 D/T⁴ ≈ 6e5 rad/s⁴:
  // dt⁴·x⁗/384 ≈ 6e-12 rad) plus |v|·|τ error|.
  EXPECT_LT(c->aligned.max, 1e-6);
  EXPECT_NEAR(c->aligned.mean, 0.0, 1e-7);
  // Not aligned: max |x(t) − x(t − τ)| ≈ v_max·τ, v_max = 1.875 D/T (the quintic's peak).
  const double v_max = 1.875 * kD / kMove;
  EXPECT_NEAR(c->unaligned.max, v_max * kShift, 1e-3 * v_max * kShift);
  EXPECT_GT(c->unaligned.rms, 0.3 * c->unaligned.max);
  // The overlap: every measured sample whose aligned time is in [0, kSpan].
  EXPECT_EQ(c->aligned.samples, s.t.size() - 6);  // the first 6 samples are before t = 0
  EXPECT_NEAR(c->aligned.overlap_s, kSpan - 6 * kDt, 1e-12);
  EXPECT_EQ(c->unaligned.samples, s.t.size());
  // Peak velocities: the quintic's, both sides, at mid-move on the simulation's time axis.
  EXPECT_NEAR(c->simulated_peak_velocity.value, v_max, 1e-4 * v_max);
  EXPECT_NEAR(c->measured_peak_velocity.value, v_max, 1e-4 * v_max);
  EXPECT_NEAR(c->measured_peak_velocity.t, kStart + kMove / 2, 2 * kDt);
  EXPECT_FALSE(c->simulated_spike.has_value());
}

TEST(MeasurementCompare, IntegerShiftOfTheSameSamplesIsExact) {
  // What a logged run shifted by two servo periods looks like: the same samples, relabelled.
  const Signals s = make(quintic, grid(0.0, kSpan, kDt), 2 * kDt, 1e-6);
  auto c = compareChannel(s.simulated(), s.measured());
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(c->offset_s, 2 * kDt, 1e-6 * kDt);
  EXPECT_NEAR(c->aligned.mean, 1e-6, 1e-9);
  EXPECT_NEAR(c->aligned.rms, 1e-6, 1e-9);
  EXPECT_NEAR(c->aligned.max, 1e-6, 1e-9);
}

TEST(MeasurementCompare, SineWithBiasOnJitteredTimes) {
  // A 5 Hz sine measured on non-uniform times (±30 % jitter of a 0.3 ms period), with a bias b:
  // after aligning e = b exactly, so rms = max = |mean| = |b| up to the spline's error.
  const double A = 0.5, w = 2.0 * std::numbers::pi * 5.0, b = -2.5e-4;
  auto f = [&](double t) { return A * std::sin(w * t); };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<double> t;
  for (double ti = 0.0; ti <= kSpan; ti += 0.3e-3 * (1.0 + jitter(rng))) t.push_back(ti);
  const Signals s = make(f, t, -kShift, b);  // measured early this time: τ = −1.37 ms
  auto c = compareChannel(s.simulated(), s.measured());
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(c->offset_s, -kShift, 1e-3 * kDt);
  EXPECT_NEAR(c->aligned.mean, b, 1e-8);
  EXPECT_NEAR(c->aligned.rms, std::abs(b), 1e-8);
  EXPECT_NEAR(c->aligned.max, std::abs(b), 1e-7);
  // Without aligning: the sine's shift error adds A·ω·τ at most.
  EXPECT_NEAR(c->unaligned.max, std::abs(b) + A * w * kShift, 0.01 * A * w * kShift);
}

TEST(MeasurementCompare, SeededNoiseGivesTheOffsetAndTheNoiseLevel) {
  const double sigma = 1e-5;  // rad, encoder noise
  for (unsigned seed : {1u, 2u, 3u}) {
    const Signals s = make(quintic, grid(0.0, kSpan, kDt), kShift, 0.0, sigma, seed);
    auto c = compareChannel(s.simulated(), s.measured());
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_NEAR(c->offset_s, kShift, 2e-3 * kDt) << "seed " << seed;  // 1.5e-4·dt seen
    EXPECT_NEAR(c->aligned.rms, sigma, 0.06 * sigma) << "seed " << seed;
    EXPECT_NEAR(c->aligned.mean, 0.0, 5.0 * sigma / std::sqrt(1600.0)) << "seed " << seed;
  }
}

TEST(MeasurementCompare, OffsetBeyondTheBoundIsClampedAndFlagged) {
  const Signals s = make(quintic, grid(0.0, kSpan, kDt), 0.03);
  CompareParams p;
  p.max_offset_s = 0.02;
  auto c = compareChannel(s.simulated(), s.measured(), p);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c->offset_at_limit);
  EXPECT_NEAR(c->offset_s, 0.02, 1e-12);
  p.max_offset_s = 0.04;
  c = compareChannel(s.simulated(), s.measured(), p);
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->offset_at_limit);
  EXPECT_NEAR(c->offset_s, 0.03, 1e-6 * kDt);
  // max_offset 0: no search, τ = 0.
  p.max_offset_s = 0.0;
  c = compareChannel(s.simulated(), s.measured(), p);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->offset_s, 0.0);
}

TEST(MeasurementCompare, NoMotionMeansNoOffsetEstimate) {
  const Signals s = make([](double) { return 1.0; }, grid(0.0, kSpan, kDt), 0.0, 0.5);
  auto c = compareChannel(s.simulated(), s.measured());
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_FALSE(c->offset_estimated);
  EXPECT_EQ(c->offset_s, 0.0);
  EXPECT_NEAR(c->aligned.max, 0.5, 1e-12);
}

TEST(MeasurementCompare, SpikesOnTopOfTheObjectiveVelocity) {
  // v = ṙ + p·exp(−((t − ts)/w)²): position x = r + p·w·√π/2·(erf((t − ts)/w) + 1), with the
  // quintic r as the reference trajectory.
  const double ts = 0.1, w = 2e-3, p_sim = 0.02, p_meas = 0.025;
  auto with_spike = [&](double p) {
    return [=](double t) {
      return quintic(t) + p * w * std::sqrt(std::numbers::pi) / 2 * (std::erf((t - ts) / w) + 1);
    };
  };
  Signals s = make(with_spike(p_sim), grid(0.0, kSpan, kDt), 0.0);
  const Signals m = make(with_spike(p_meas), grid(0.0, kSpan, kDt), kShift);
  s.t = m.t;
  s.meas = m.meas;
  std::vector<double> r;  // the trajectory without the spike
  for (std::size_t k = 0; k < s.sim.size(); ++k) r.push_back(quintic(static_cast<double>(k) * kDt));
  SpikeReference ref{{0.0, kDt, r}, {{ts - 0.01, 1.0}, {0.3, -1.0}}, 0.05};
  auto c = compareChannel(s.simulated(), s.measured(), {}, &ref);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(c->offset_s, kShift, 0.01 * kDt);
  // Peaks are sample values: central differences lower a Gaussian of width w = 8·dt by
  // (dt/w)²/3 ≈ 0.5 %, and the measured peak lies half a sample off the nearest sample (−0.4 %).
  ASSERT_TRUE(c->simulated_spike && c->measured_spike);
  EXPECT_NEAR(c->simulated_spike->value, p_sim, 0.01 * p_sim);
  EXPECT_NEAR(c->measured_spike->value, p_meas, 0.02 * p_meas);
  EXPECT_NEAR(c->simulated_spike->t, ts, kDt);
  EXPECT_NEAR(c->measured_spike->t, ts, kDt);  // on the simulation's time axis
  ASSERT_EQ(c->spikes.size(), 2u);
  EXPECT_NEAR(c->spikes[0].simulated.value, p_sim, 0.01 * p_sim);
  EXPECT_NEAR(c->spikes[0].measured.value, p_meas, 0.02 * p_meas);
  EXPECT_NEAR(std::abs(c->spikes[1].measured.value), 0.0, 1e-3 * p_meas);
}

TEST(MeasurementCompare, BadInputIsAnErrorNamingFieldAndValue) {
  const Signals s = make(quintic, grid(0.0, kSpan, kDt), kShift);
  auto message = [](const Result<ChannelComparison>& r) {
    EXPECT_FALSE(r);
    if (r) return std::string();
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    return r.error().message;
  };
  auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  // Non-increasing time.
  Signals bad = s;
  bad.t[3] = bad.t[2];
  std::string e = message(compareChannel(bad.simulated(), bad.measured()));
  EXPECT_TRUE(has(e, "measured.t must be strictly increasing: t[3] = 0.0005 s <= t[2]")) << e;
  // Non-finite values.
  bad = s;
  bad.meas[2] = std::nan("");
  e = message(compareChannel(bad.simulated(), bad.measured()));
  EXPECT_TRUE(has(e, "measured.values[2] must be finite, got NaN")) << e;
  bad = s;
  bad.sim[5] = INFINITY;
  e = message(compareChannel(bad.simulated(), bad.measured()));
  EXPECT_TRUE(has(e, "simulated.values[5] must be finite, got inf")) << e;
  // No overlap: a measurement after the simulation.
  bad = s;
  for (double& t : bad.t) t += 10.0;
  e = message(compareChannel(bad.simulated(), bad.measured()));
  EXPECT_TRUE(has(e, "does not overlap [0.02, 0.38] s")) << e;
  EXPECT_TRUE(has(e, "covers [10, 10.4] s")) << e;
  // Too few samples in the overlap.
  bad = s;
  bad.t.resize(90);
  bad.meas.resize(90);
  e = message(compareChannel(bad.simulated(), bad.measured()));
  EXPECT_TRUE(has(e, "has 10 samples in [0.02, 0.38] s")) << e;
  EXPECT_TRUE(has(e, "fewer than compare.min_samples = 16")) << e;
  // Parameters and shapes.
  CompareParams p;
  p.max_offset_s = -1.0;
  e = message(compareChannel(s.simulated(), s.measured(), p));
  EXPECT_TRUE(has(e, "compare.max_offset_s")) << e;
  EXPECT_TRUE(has(e, "-1")) << e;
  p = {};
  p.min_samples = 2;
  e = message(compareChannel(s.simulated(), s.measured(), p));
  EXPECT_TRUE(has(e, "compare.min_samples must be >= 4, got 2")) << e;
  e = message(compareChannel({0.0, 0.0, s.sim}, s.measured()));
  EXPECT_TRUE(has(e, "simulated.dt")) << e;
  e = message(compareChannel(s.simulated(), {s.t, std::span(s.meas).first(10)}));
  EXPECT_TRUE(has(e, "same length, got 1601 and 10")) << e;
  SpikeReference ref{{0.0, kDt, std::span(s.sim).first(10)}, {}, 0.0};
  e = message(compareChannel(s.simulated(), s.measured(), {}, &ref));
  EXPECT_TRUE(has(e, "reference.position must be on the simulation's grid")) << e;
}

}  // namespace
}  // namespace flexteach::analysis
