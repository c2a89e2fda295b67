#pragma once
// Frequency-response (FRF) estimation from a measured log: the commanded input u_k (rad) and one
// or more output channels y_k (rad, e.g. motor and load angle) on the same time base, period T
// (s). DFTs by FFTW3 (one plan per call and length, created under a mutex, FFTW_ESTIMATE).
//
// Spectral conventions (J. S. Bendat, A. G. Piersol, "Random Data: Analysis and Measurement
// Procedures", 4th ed., Wiley 2010, §5.2 and §9): X_k = Σ_j w_j x_j e^{−2πi jk/L};
// S_xy = E[X* Y]; H1 = S_uy/S_uu, H2 = S_yy/S_yu, γ² = |S_uy|²/(S_uu S_yy). The random error of
// |H| (and, in rad, of arg H) from n_d averages is ε ≈ √((1 − γ²)/(2 γ² n_d)) (BP ch. 9, random
// error of the gain factor): the `noise_band`, relative, 1 σ per component of H. With output noise
// only, |Ĥ − H| is then about Rayleigh with scale ε|H| (P(|Ĥ − H| < 3ε|H|) ≈ 0.99).
//
// Ratio of two channels (e.g. load/motor): the denominator channel as the reference,
// H = S_dn/S_dd (H1 with the reference d), H2 = S_nn/S_nd and γ² between the two channels;
// noise on d biases H (errors in variables), noise on n does not.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"

namespace flexteach::excitation {

struct RatioSpec {
  std::size_t numerator = 1;    // channel index, e.g. the load
  std::size_t denominator = 0;  // channel index, e.g. the motor (the reference)
};

// One estimated response on the lines of Frf::f_hz.
struct FrfChannel {
  Eigen::VectorXcd H;         // output/input (rad/rad): H1 (Welch), Ȳ/Ū (periodic)
  Eigen::VectorXcd H2;        // Welch and ratios: S_yy/S_yu; empty for periodic channels
  Eigen::VectorXd magnitude;  // |H|
  Eigen::VectorXd phase_deg;  // arg H in degrees, unwrapped along f when asked (else (−180, 180])
  Eigen::VectorXd coherence;  // γ² in [0, 1]
  Eigen::VectorXd noise_band;  // ε = √((1 − γ²)/(2 γ² n_d)), relative (BP)
  // Periodic method only: the standard deviation of H (absolute) from the spread of the
  // per-period H_p = Y_p/U_p over the M periods used, of their mean: √(Σ|H_p − H̄|²/(M(M − 1))).
  // NaN for M = 1; empty for Welch.
  Eigen::VectorXd std_dev;
};

struct Frf {
  Eigen::VectorXd f_hz;              // Hz, line k at k/(L T) (L: segment or period length)
  std::vector<std::int64_t> lines;   // the DFT line indices k
  std::vector<FrfChannel> channels;  // one per input channel, same order
  std::optional<FrfChannel> ratio;   // when asked
  int averages = 0;                  // n_d: periods (periodic) or segments (Welch)
  // Welch only: the one-sided input density S_uu at the lines, rad²/Hz (scaling below).
  Eigen::VectorXd input_psd;
};

// --- Periodic method (multisine, PRBS: a whole number of periods of length P) ---------------
// Periods m = transient_periods … ⌊N/P⌋ − 1 are DFT'd (a trailing partial period is ignored),
// their complex spectra averaged: H = Ȳ/Ū at the excited lines k = 1 … ⌊P/2⌋ with
// |Ū_k| ≥ line_threshold·max|Ū|, γ² = |Σ_p U_p* Y_p|²/(Σ|U_p|² Σ|Y_p|²), n_d = M.
// Accuracy: leakage-free; noise-free data of a linear system in periodic steady state give its
// G_d(e^{jωT}) up to the simulation's rounding (belt model, θ_M, θ_L and their ratio on 3062
// lines 5–1500 Hz: worst 2e-11 relative; the test requires 1e-9).
struct PeriodicFrfParams {
  double T = 0.00025;               // s
  std::int64_t period_samples = 0;  // P (ExcitationSignal::period_samples), ≥ 2
  int transient_periods = 1;        // discarded at the start, ≥ 0
  double line_threshold = 1e-3;     // (0, 1): relative |Ū| of an excited line
  bool unwrap_phase = true;
  std::optional<RatioSpec> ratio;
  // kInvalidArgument naming the field (prefix `frf.`).
  [[nodiscard]] Result<void> validate() const;
};

// Errors: those of validate(); kInvalidArgument naming frf.channels[i] for an empty list, a
// length other than u's or non-finite samples, frf.u for non-finite u, frf.period_samples when
// fewer than transient_periods + 1 whole periods are present, frf.ratio for bad indices;
// kInfeasible when u excites no line.
Result<Frf> estimateFrfPeriodic(const PeriodicFrfParams& params, const Eigen::VectorXd& u,
                                const std::vector<Eigen::VectorXd>& channels);

// --- Welch H1/H2 (non-periodic excitation, e.g. chirps) --------------------------------------
// Window definitions (periodic, "DFT-even", n = 0 … L−1): Hann w_n = ½ − ½ cos(2πn/L),
// Hamming w_n = 0.54 − 0.46 cos(2πn/L), rectangular w_n = 1.
enum class Window { kHann, kHamming, kRectangular };
enum class Detrend { kNone, kMean };  // per segment, before the window
std::string_view windowName(Window w);

// Segments of L samples start every L − round(overlap·L) samples (K = ⌊(N − L)/step⌋ + 1, the
// rest ignored); modified periodograms averaged; one-sided density S_xy,k = c_k T/(K Σw²) Σ_s
// X_s,k* Y_s,k with c_k = 2 except c_0 = c_{L/2} = 1. Lines k = 1 … ⌊L/2⌋ (no DC). n_d = K
// (with overlap the segments are correlated, so the noise band is somewhat optimistic).
// Accuracy: the ratios equal their definitions to ~1e-13 (test: a direct DFT to 1e-12). On a
// linear system without noise, the bias is the window's smoothing of H, leading term
// (Δf²/6)·H″(f) for Hann (Δf = 1/(L T)), plus leakage of the response from one segment into the
// next; γ² < 1 marks where it matters.
struct WelchParams {
  double T = 0.00025;                   // s
  std::int64_t segment_samples = 4096;  // L ≥ 8 (≤ N, checked by the estimator)
  double overlap = 0.5;                 // [0, 1)
  Window window = Window::kHann;
  Detrend detrend = Detrend::kMean;
  bool unwrap_phase = true;
  std::optional<RatioSpec> ratio;
  [[nodiscard]] Result<void> validate() const;
};

// Cost O(N/step · (1 + channels) · L log L), every buffer made once per call. Errors: those of
// validate(); as estimateFrfPeriodic for the data; frf.segment_samples when L > N.
Result<Frf> estimateFrfWelch(const WelchParams& params, const Eigen::VectorXd& u,
                             const std::vector<Eigen::VectorXd>& channels);

}  // namespace flexteach::excitation
