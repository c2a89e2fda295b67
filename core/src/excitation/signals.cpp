#include "flexteach/excitation/signals.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "fft.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::excitation {

namespace {
constexpr double kPi = std::numbers::pi;

// Feedback taps (1-based register positions) of maximum-length LFSRs, Xilinx XAPP052 table 3
// (orders 3 … 24); order 2 is x² + x + 1. Unused entries are 0.
constexpr std::array<std::array<int, 4>, kMaxPrbsOrder + 1> kTaps = {{
    {0, 0, 0, 0},   {0, 0, 0, 0},    {2, 1, 0, 0},   {3, 2, 0, 0},   {4, 3, 0, 0},
    {5, 3, 0, 0},   {6, 5, 0, 0},    {7, 6, 0, 0},   {8, 6, 5, 4},   {9, 5, 0, 0},
    {10, 7, 0, 0},  {11, 9, 0, 0},   {12, 6, 4, 1},  {13, 4, 3, 1},  {14, 5, 3, 1},
    {15, 14, 0, 0}, {16, 15, 13, 4}, {17, 14, 0, 0}, {18, 11, 0, 0}, {19, 6, 2, 1},
    {20, 17, 0, 0}, {21, 19, 0, 0},  {22, 21, 0, 0}, {23, 18, 0, 0}, {24, 23, 22, 17},
}};

// Raised-cosine fade factor at time t for a fade of length `fade` (1 when fade = 0).
double fadeIn(double t, double fade) {
  if (fade <= 0.0 || t >= fade) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * std::max(t, 0.0) / fade));
}

Eigen::VectorXd chirp(const SignalParams& p) {
  const auto n = static_cast<Eigen::Index>(p.samples());
  const double f0 = p.f_low_hz, f1 = p.f_high_hz, D = p.duration_s;
  const double end = static_cast<double>(n - 1) * p.T;
  const double log_ratio = std::log(f1 / f0);
  Eigen::VectorXd e(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * p.T;
    const double phase = p.kind == SignalKind::kChirpLinear
                             ? 2.0 * kPi * (f0 * t + (f1 - f0) * t * t / (2.0 * D))
                             : 2.0 * kPi * f0 * D / log_ratio * std::expm1(log_ratio * t / D);
    e[k] = std::sin(phase) * fadeIn(t, p.fade_s) * fadeIn(end - t, p.fade_s);
  }
  return e;
}

Eigen::VectorXd prbs(const SignalParams& p, const std::vector<int>& bits) {
  const auto period = static_cast<Eigen::Index>(p.periodLength());
  Eigen::VectorXd e(period * p.periods);
  for (Eigen::Index k = 0; k < e.size(); ++k) {
    e[k] = bits[static_cast<std::size_t>((k % period) / p.divider)];
  }
  return e;
}

// One period of the Schroeder multisine, normalised afterwards by the caller.
Eigen::VectorXd multisinePeriod(const SignalParams& p, std::vector<std::int64_t>& lines) {
  const auto N = static_cast<std::size_t>(p.period_samples);
  const double NT = static_cast<double>(p.period_samples) * p.T;
  const auto k_lo =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(p.f_low_hz * NT)));
  auto k_hi = static_cast<std::int64_t>(std::floor(p.f_high_hz * NT));
  k_hi = std::min<std::int64_t>(k_hi, (p.period_samples - 1) / 2);  // below the Nyquist line
  lines.clear();
  for (std::int64_t k = k_lo; k <= k_hi; ++k) lines.push_back(k);
  const auto K = static_cast<double>(lines.size());
  std::vector<std::complex<double>> X(N / 2 + 1, 0.0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // Schroeder 1970: φ_i = −π i(i − 1)/K for the i-th line, i = 1 … K. i(i−1) is reduced
    // modulo 2K in integers so that the phase keeps its digits for large K.
    const auto ii = static_cast<std::int64_t>(i) + 1;
    const auto K2 = 2 * static_cast<std::int64_t>(lines.size());
    const auto m = static_cast<double>(((ii % K2) * ((ii - 1) % K2)) % K2);
    X[static_cast<std::size_t>(lines[i])] = std::polar(0.5, -kPi * m / K);
  }
  Eigen::VectorXd e(static_cast<Eigen::Index>(N));
  detail::inverseRealDft(X.data(), e.data(), N);
  return e;
}

double crestFactor(const Eigen::VectorXd& x) {
  const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(x.size()));
  return rms > 0.0 ? x.cwiseAbs().maxCoeff() / rms : 0.0;
}
}  // namespace

Result<std::vector<int>> maximumLengthSequence(int order) {
  if (order < kMinPrbsOrder || order > kMaxPrbsOrder) {
    return failAt(ErrorCode::kInvalidArgument, "excitation.prbs_order",
                  "excitation.prbs_order must be in [" + std::to_string(kMinPrbsOrder) + ", " +
                      std::to_string(kMaxPrbsOrder) + "], got " + std::to_string(order));
  }
  const std::uint32_t mask = (std::uint32_t{1} << order) - 1u;
  std::uint32_t tap_mask = 0;
  for (int t : kTaps[static_cast<std::size_t>(order)]) {
    if (t > 0) tap_mask |= std::uint32_t{1} << (t - 1);
  }
  std::uint32_t state = mask;  // all ones: any non-zero seed gives the same sequence, shifted
  std::vector<int> bits(mask);
  for (std::uint32_t k = 0; k < mask; ++k) {
    bits[k] = (state >> (order - 1)) & 1u ? 1 : -1;
    const auto feedback = static_cast<std::uint32_t>(std::popcount(state & tap_mask) & 1);
    state = ((state << 1) | feedback) & mask;
  }
  return bits;
}

Result<ExcitationSignal> makeSignal(const SignalParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  ExcitationSignal s;
  s.T = params.T;
  s.periodic = params.kind == SignalKind::kPrbs || params.kind == SignalKind::kMultisine;
  s.period_samples = params.periodLength();
  s.periods = s.periodic ? params.periods : 1;
  if (params.kind == SignalKind::kPrbs) {
    auto bits = maximumLengthSequence(params.prbs_order);
    if (!bits) return fail(bits.error());
    s.e = prbs(params, *bits);
  } else if (params.kind == SignalKind::kMultisine) {
    const Eigen::VectorXd one = multisinePeriod(params, s.lines);
    const double peak = one.cwiseAbs().maxCoeff();
    s.e = one.replicate(params.periods, 1) / peak;  // unit peak, then the amplitude below
  } else {
    s.e = chirp(params);
  }
  const Eigen::Index P = static_cast<Eigen::Index>(s.period_samples);
  s.crest_factor = crestFactor(s.periodic ? Eigen::VectorXd(s.e.tail(P)) : s.e);
  if (s.periodic && params.fade_s > 0.0) {
    for (Eigen::Index k = 0; k < P; ++k)
      s.e[k] *= fadeIn(static_cast<double>(k) * s.T, params.fade_s);
  }
  s.e *= params.amplitude;
  return s;
}

AmplitudeSpectrum amplitudeSpectrum(const Eigen::VectorXd& x, double T) {
  AmplitudeSpectrum out;
  const auto n = static_cast<std::size_t>(x.size());
  if (n == 0 || !(T > 0.0)) return out;
  detail::RealFft fft(n);
  fftw_complex* X = fft.allocateSpectrum();
  std::copy(x.data(), x.data() + x.size(), fft.input());
  fft.run(X);
  const auto bins = static_cast<Eigen::Index>(fft.bins());
  out.f_hz.resize(bins);
  out.amplitude.resize(bins);
  const double N = static_cast<double>(n);
  for (Eigen::Index k = 0; k < bins; ++k) {
    const bool single = k == 0 || (n % 2 == 0 && k == bins - 1);
    out.f_hz[k] = static_cast<double>(k) / (N * T);
    out.amplitude[k] =
        std::abs(detail::bin(X, static_cast<std::size_t>(k))) * (single ? 1.0 : 2.0) / N;
  }
  detail::freeSpectrum(X);
  return out;
}

Result<Band> defaultBand(const belt::BeltModel& model, double T) {
  if (auto r = requirePositive("excitation.T", T, "s"); !r) return fail(r.error());
  if (!model.has_belt_mode || !(model.resonance_hz > 0.0)) {
    return fail(ErrorCode::kInvalidArgument,
                "model.resonance_hz must be > 0 Hz for a default band (the model has no belt "
                "mode: all four poles are real), got " +
                    formatNumber(model.resonance_hz) + " Hz");
  }
  Band b{model.resonance_hz / 5.0, std::min(3.0 * model.resonance_hz, 0.4 / T)};
  if (!(b.f_low_hz < b.f_high_hz)) {
    return fail(ErrorCode::kInvalidArgument,
                "excitation.T must be < 2/resonance = " + formatNumber(2.0 / model.resonance_hz) +
                    " s for a band [f_r/5, 0.4/T] around the resonance " +
                    formatNumber(model.resonance_hz) + " Hz, got " + formatNumber(T) + " s");
  }
  return b;
}

}  // namespace flexteach::excitation
