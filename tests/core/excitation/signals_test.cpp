// Excitation signals against their defining properties (m-sequence windows and autocorrelation,
// multisine line content by a direct DFT, Schroeder's crest factor, chirp formulas).

#include "flexteach/excitation/signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace flexteach::excitation {
namespace {

using C = std::complex<double>;

// Every cyclic window of n consecutive bits of a sequence of length 2^n − 1 is a distinct
// non-zero n-bit word: the defining property of an m-sequence (so its period is 2^n − 1).
TEST(Prbs, EveryOrderIsAMaximumLengthSequence) {
  for (int n = kMinPrbsOrder; n <= kMaxPrbsOrder; ++n) {
    auto bits = maximumLengthSequence(n);
    ASSERT_TRUE(bits) << bits.error().message;
    const std::size_t N = (std::size_t{1} << n) - 1;
    ASSERT_EQ(bits->size(), N) << n;
    std::vector<bool> seen(N + 1, false);
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < N + static_cast<std::size_t>(n) - 1; ++k) {
      word = ((word << 1) | ((*bits)[k % N] > 0 ? 1u : 0u)) & static_cast<std::uint32_t>(N);
      if (k + 1 < static_cast<std::size_t>(n)) continue;
      ASSERT_NE(word, 0u) << "order " << n;
      ASSERT_FALSE(seen[word]) << "order " << n << " repeats a window at " << k;
      seen[word] = true;
    }
  }
}

// Periodic autocorrelation R(τ) = Σ_k b_k b_{(k+τ) mod N}: N at τ = 0, −1 elsewhere (integers).
TEST(Prbs, PeriodicAutocorrelationIsNAtZeroAndMinusOneElsewhere) {
  for (int n : {2, 3, 5, 7, 9, 10, 11, 12}) {
    const auto bits = maximumLengthSequence(n).value();
    const auto N = static_cast<long>(bits.size());
    for (long tau = 0; tau < N; ++tau) {
      long r = 0;
      for (long k = 0; k < N; ++k) r += bits[k] * bits[(k + tau) % N];
      ASSERT_EQ(r, tau == 0 ? N : -1) << "order " << n << " lag " << tau;
    }
  }
}

TEST(Prbs, SignalHoldsEachBitForTheDividerAndRepeatsWholePeriods) {
  SignalParams p;
  p.kind = SignalKind::kPrbs;
  p.prbs_order = 6;
  p.divider = 3;
  p.periods = 2;
  p.amplitude = 2e-3;
  p.f_low_hz = 25.0;
  p.f_high_hz = 600.0;
  auto s = makeSignal(p);
  ASSERT_TRUE(s) << s.error().message;
  const auto bits = maximumLengthSequence(6).value();
  ASSERT_EQ(s->period_samples, 63 * 3);
  ASSERT_EQ(s->e.size(), 2 * 63 * 3);
  for (Eigen::Index k = 0; k < s->e.size(); ++k) {
    ASSERT_EQ(s->e[k], 2e-3 * bits[static_cast<std::size_t>((k % 189) / 3)]) << k;
  }
  EXPECT_DOUBLE_EQ(s->crest_factor, 1.0);
}

// Direct DFT of one period (O(N²), independent of FFTW).
std::vector<C> naiveDft(const Eigen::VectorXd& x) {
  const auto N = x.size();
  std::vector<C> X(static_cast<std::size_t>(N));
  for (Eigen::Index k = 0; k < N; ++k) {
    C acc = 0.0;
    for (Eigen::Index j = 0; j < N; ++j) {
      acc += x[j] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>((j * k) % N) /
                                        static_cast<double>(N));
    }
    X[static_cast<std::size_t>(k)] = acc;
  }
  return X;
}

TEST(Multisine, DftOfOnePeriodIsNonZeroExactlyAtTheChosenLines) {
  SignalParams p;
  p.kind = SignalKind::kMultisine;
  p.period_samples = 1000;
  p.T = 1e-3;  // lines every 1 Hz
  p.f_low_hz = 20.5;
  p.f_high_hz = 180.0;
  p.periods = 3;
  p.amplitude = 1e-3;
  auto s = makeSignal(p);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->lines.size(), 160u);  // 21 … 180
  EXPECT_EQ(s->lines.front(), 21);
  EXPECT_EQ(s->lines.back(), 180);
  EXPECT_NEAR(s->e.cwiseAbs().maxCoeff(), 1e-3, 1e-18);
  const Eigen::VectorXd one = s->e.segment(1000, 1000);
  EXPECT_EQ((one - s->e.head(1000)).cwiseAbs().maxCoeff(), 0.0);  // whole periods
  const auto X = naiveDft(one);
  std::vector<bool> chosen(1000, false);
  for (auto k : s->lines)
    chosen[static_cast<std::size_t>(k)] = chosen[1000 - static_cast<std::size_t>(k)] = true;
  const double line = std::abs(X[21]);
  for (std::size_t k = 0; k < 1000; ++k) {
    if (chosen[k]) {
      EXPECT_NEAR(std::abs(X[k]), line, 1e-12 * line) << k;  // equal amplitudes
    } else {
      EXPECT_LT(std::abs(X[k]), 1e-12 * line) << k;
    }
  }
  // Schroeder phases, relative to the first line: φ_i − φ_1 = −π i(i−1)/K.
  for (std::size_t i = 1; i <= 160; i += 17) {
    const C ratio = X[20 + i] / X[21];
    const double expected = -std::numbers::pi * static_cast<double>(i * (i - 1)) / 160.0;
    EXPECT_NEAR(std::abs(ratio - std::polar(1.0, expected)), 0.0, 1e-11) << i;
  }
}

TEST(Multisine, SchroederCrestFactorIsFarBelowZeroPhases) {
  SignalParams p;
  p.kind = SignalKind::kMultisine;
  p.period_samples = 4096;
  p.f_low_hz = 10.0;
  p.f_high_hz = 1000.0;
  auto s = makeSignal(p);
  ASSERT_TRUE(s) << s.error().message;
  const double K = static_cast<double>(s->lines.size());
  // Zero phases: all cosines peak together at j = 0, max = K, rms = √(K/2): crest √(2K).
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(4096);
  for (auto k : s->lines) {
    for (Eigen::Index j = 0; j < 4096; ++j) {
      zero[j] += std::cos(2.0 * std::numbers::pi * static_cast<double>((k * j) % 4096) / 4096.0);
    }
  }
  const double zero_crest = zero.cwiseAbs().maxCoeff() / std::sqrt(zero.squaredNorm() / 4096.0);
  EXPECT_NEAR(zero_crest, std::sqrt(2.0 * K), 1e-9 * zero_crest);
  EXPECT_LT(s->crest_factor, 2.0);
  EXPECT_LT(s->crest_factor, 0.2 * zero_crest);
}

TEST(Chirp, FollowsTheSweepFormulasAndFadesToRest) {
  for (SignalKind kind : {SignalKind::kChirpLinear, SignalKind::kChirpLog}) {
    SignalParams p;
    p.kind = kind;
    p.T = 1e-3;
    p.duration_s = 2.0;
    p.f_low_hz = 2.0;
    p.f_high_hz = 100.0;
    p.fade_s = 0.1;
    p.amplitude = 0.5;
    auto s = makeSignal(p);
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_EQ(s->e.size(), 2001);
    EXPECT_EQ(s->e[0], 0.0);
    EXPECT_NEAR(s->e[2000], 0.0, 1e-15);
    EXPECT_LE(s->e.cwiseAbs().maxCoeff(), 0.5);
    for (Eigen::Index k : {150, 777, 1500}) {  // outside the fades
      const double t = static_cast<double>(k) * 1e-3;
      const double phase = kind == SignalKind::kChirpLinear
                               ? 2.0 * std::numbers::pi * (2.0 * t + 98.0 * t * t / 4.0)
                               : 2.0 * std::numbers::pi * 2.0 * 2.0 / std::log(50.0) *
                                     (std::pow(50.0, t / 2.0) - 1.0);
      EXPECT_NEAR(s->e[k], 0.5 * std::sin(phase), 1e-12) << k;
    }
    const double t = 0.05;  // inside the fade-in: half of the raised cosine
    const double phase =
        kind == SignalKind::kChirpLinear
            ? 2.0 * std::numbers::pi * (2.0 * t + 98.0 * t * t / 4.0)
            : 2.0 * std::numbers::pi * 2.0 * 2.0 / std::log(50.0) * (std::pow(50.0, t / 2.0) - 1.0);
    EXPECT_NEAR(s->e[50], 0.5 * 0.5 * std::sin(phase), 1e-12);
  }
}

void expectInvalid(const SignalParams& p, const std::string& field) {
  const auto r = p.validate();
  ASSERT_FALSE(r) << field;
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find(field), std::string::npos) << r.error().message;
}

TEST(SignalParams, ErrorsNameTheField) {
  SignalParams ok;
  ASSERT_TRUE(ok.validate());
  SignalParams p = ok;
  p.f_high_hz = 2500.0;  // Nyquist 2000 Hz at T = 0.25 ms
  expectInvalid(p, "excitation.f_high_hz must be < the Nyquist frequency 2000 Hz, got 2500 Hz");
  p = ok;
  p.f_low_hz = 0.0;
  expectInvalid(p, "excitation.f_low_hz");
  p = ok;
  p.f_low_hz = 1500.0;
  expectInvalid(p, "excitation.f_low_hz must be < excitation.f_high_hz");
  p = ok;
  p.f_low_hz = 0.1;  // one period is 2.048 s
  expectInvalid(p, "excitation.f_low_hz must be >= 1/period");
  p = ok;
  p.kind = SignalKind::kChirpLog;
  p.duration_s = 0.05;
  expectInvalid(p, "excitation.duration_s must be >= one period of f_low_hz");
  p.duration_s = 1e5;
  expectInvalid(p, "excitation.duration_s must give <= 1e+08 samples");
  p = ok;
  p.periods = 20000;
  expectInvalid(p, "excitation.periods must give <= 1e+08 samples");
  p = ok;
  p.amplitude = -1.0;
  expectInvalid(p, "excitation.amplitude");
  p = ok;
  p.T = 0.0;
  expectInvalid(p, "excitation.T");
  p = ok;
  p.kind = SignalKind::kPrbs;
  p.prbs_order = 25;
  expectInvalid(p, "excitation.prbs_order must be in [2, 24], got 25");
  p.prbs_order = 10;
  p.divider = 4;  // 1/(2·4·T) = 500 Hz
  expectInvalid(p, "excitation.f_high_hz must be <= 1/(2·divider·T) = 500 Hz");
  p = ok;
  p.fade_s = 3.0;
  expectInvalid(p, "excitation.fade_s");
  EXPECT_FALSE(parseSignalKind("sweep"));
  EXPECT_EQ(parseSignalKind("chirp_log").value(), SignalKind::kChirpLog);
}

TEST(AmplitudeSpectrum, ShowsASinusoidOnALineAsItsAmplitude) {
  Eigen::VectorXd x(400);
  for (Eigen::Index k = 0; k < 400; ++k)
    x[k] = 0.3 * std::sin(2.0 * std::numbers::pi * 7.0 * static_cast<double>(k) / 400.0) + 0.1;
  const auto s = amplitudeSpectrum(x, 1e-3);
  ASSERT_EQ(s.f_hz.size(), 201);
  EXPECT_NEAR(s.f_hz[7], 7.0 / 0.4, 1e-12);
  EXPECT_NEAR(s.amplitude[7], 0.3, 1e-14);
  EXPECT_NEAR(s.amplitude[0], 0.1, 1e-14);
  EXPECT_LT(s.amplitude[8], 1e-14);
}

}  // namespace
}  // namespace flexteach::excitation
