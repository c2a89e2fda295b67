#pragma once
// Fit of the belt model (docs/design.md §4) to a measured frequency response (FRF): J_M, J_L, K_L,
// D_L (and optionally the servo gains Kp, Kv) and a pure delay τ, by nonlinear least squares on the
// complex logarithm of the FRF. The FRF itself is estimated elsewhere; here it is plain data.
// Pure numerics, any thread; cancellable. No JSON here (see the io layer for serialisation).
//
// Method
// - Channels: H_M = θ_M/u, H_L = θ_L/u (commanded position u to measured positions, rad/rad)
//   and the ratio H_L/H_M = θ_L/θ_M, which in continuous time is K_L/(J_L s² + D_L s + K_L),
//   independent of Kp, Kv, J_M and of the delay. The ratio is either given or formed from the
//   motor and load channels.
// - Model: by default the ZOH-sampled response G_d(e^{jωT}) of belt::BeltModel::physical
//   (lti::discretize with Hold::kZoh, lti::discreteResponse: what a periodic measurement of the
//   sampled positions with a held input gives), or with FrfModel::kContinuous G(jω)
//   (lti::continuousResponse); times e^{−jωτ} for the motor and load channels (1–2 samples of
//   drive and scope delay). The ratio is the ratio of the modelled motor and load responses.
// - Residuals, per channel and per line in f_min_hz … f_max_hz: the real and imaginary parts of
//   w·log(H_meas/H_model) = w·(ln|H_meas| − ln|H_model|) + j·w·wrap(arg H_meas − arg H_model),
//   wrap into (−π, π].
// - Weights (Bendat & Piersol, Random Data, §9.2.4: normalised random error of the H₁ gain
//   estimate, and the phase standard deviation in rad, both ≈ ε): with the magnitude-squared
//   coherence γ² and the number of averages N,
//       ε = √((1 − γ²)/(2 γ² N)),   w = 1/ε = √(2 N γ²/(1 − γ²)),
//   i.e. w² is the inverse variance of ln|H| and of arg H. 1 − γ² is floored at 1e-12; γ² = 0
//   gives w = 0 (the line is dropped). Without N the weight uses N = 1 (relative weights only;
//   the scale goes into σ); without coherence w = 1 on every line. A ratio formed from the
//   motor and load channels has ε_ratio = √(ε_M² + ε_L²) (independent errors). Coherence and N
//   (or a direct noise band, FrfChannelData::noise_band, which replaces them) must be given for
//   every fitted channel or for none (mixing weighted and unweighted channels has no common
//   scale). Lines with ε > max_noise_band are dropped (the log-linear error model fails there).
// - Absolute noise (FrfChannelData::std_dev, σ per line): additive noise on Ĥ has the relative
//   size σ/(√2|H|) of the *true* |H|, unknown before the fit. The first solve uses σ/(√2|Ĥ|);
//   then the weights are re-evaluated with the model's |H| at the optimum and the problem solved
//   again from there (iteratively reweighted least squares, at most kFrfReweightRounds rounds,
//   until x moves < 1e-7; the weights are constants within a solve, so the fit gains nothing by
//   shrinking |H_model|). The set of lines is fixed by the first round.
// - Free parameters through the bounded maps of identifyBelt (identify_belt.hpp, Method); τ
//   unbounded, fitted in samples. Minimiser: Eigen's Levenberg–Marquardt with a central-
//   difference Jacobian in θ (the delay's column is exact: w·ω·T on the phase rows).
// - Evaluation: per parameter vector one complex Schur decomposition of the balanced A_d (or A),
//   then per line a triangular 4×4 solve; agrees with lti::discreteResponse (continuousResponse)
//   to ~1e-12 relative up to 0.45/T, ~2e-11 up to 1/(2T) near the load's sampling zero
//   (tests/core/identification/fit_frf_model_test.cpp). 2000 lines, 4 parameters and τ: ~0.1 s
//   (bench/README.md, sixth round).
// - Starts: the project's values and data-driven starts: the anti-resonance ω_a (the dip of
//   |H_M| relative to the rigid-body response of the project's total inertia, or the peak of the
//   ratio) gives K_L/J_L = ω_a², the resonance ω_r (the peak of |H_M| or |H_L| relative to the
//   rigid body, above ω_a) gives K_L(1/J_M + 1/J_L) ≈ ω_r²; three starts keep J_L, J_M or K_L at
//   the project's value and solve for the others (ζ_a kept). For each start the delay is scanned
//   over 0 … max_delay_samples in quarter samples. The lowest final cost wins.
// - Statistics at the optimum, as identifyBelt: Cov_x = σ²(JᵀJ)⁻¹, σ² = SSR/(n − p) of the
//   weighted residuals (≈ 1 when coherence and N are right); parameters by the delta method;
//   95 % intervals with Student t; correlation; condition number of the unit-column Jacobian;
//   relative singular value < rank_tolerance: "not identifiable", naming the parameters.
// - Modes of the fitted model: resonance = the lightly damped pole pair of Q (f_r = |p|/2π,
//   ζ_r = −Re p/|p|, as belt::BeltModel); anti-resonance = the zeros of J_L s² + D_L s + K_L
//   (f_a = √(K_L/J_L)/2π, ζ_a = D_L/(2√(K_L J_L))). Their standard errors by the delta method:
//   central-difference gradient in x times Cov_x.
// - Noise-band check (when coherence and N, or σ, are given): the fraction of band lines with
//   |H_meas − H_model| ≤ 2·b, b = ε·|H_meas| (b = σ/√2 with std_dev). For a correct model and
//   circular Gaussian errors of standard deviation ε per component, |δH|/(ε|H|) is Rayleigh: the
//   expected fraction is 1 − e⁻² = 86.5 %, hence the default warning threshold of 80 %.
//
// Accuracy (tests/core/identification/fit_frf_test.cpp, FRFs from the closed-form ZOH
// partial fractions): noise-free sampled FRFs of the paper's belt and a soft belt (K_L/5; 200
// log-spaced lines 1 Hz … 0.45/T, T = 0.25 ms) give J_M, J_L, K_L, D_L (and Kp) to 1e-6
// relative and a delay of 1.5 samples to 1e-6 samples, from starts 20–30 % off; the modal
// figures equal their closed forms to 1e-9. With relative noise ε of γ² = 0.85 … 0.99, N = 8
// (20 seeds): K_L, J_L within 0.75 %, f_r, f_a within 0.25 %, the truth inside the 95 %
// intervals in 19–20 of 20 seeds, σ ≈ 1, and 87 % of the lines within 2 noise bands on average.
// The ratio alone, sampled, with J_L held 25 % off: K_L/J_L to 5e-5 (aliasing makes the sampled
// ratio depend slightly on J_L itself); continuous: to 1e-9.
// End to end (tests/core/pipeline/frf_loop_test.cpp: the soft belt simulated with a Schroeder
// multisine, white noise, 10,000-count quantisation and a 1–2 sample delay, estimated by
// excitation::estimateFrfPeriodic, mapped by pipeline::frfDataFromEstimate with the per-period
// noise band): f_r within 0.04 %, f_a within 0.2 %, K_L, J_L within 0.4 % over 20 seeds, σ ≈ 1,
// 86 % of the lines within 2 noise bands; truth inside the 95 % intervals in 56–59 of 60 seeds.
// Kv is not identifiable together with J_M, J_L, K_L, D_L from position FRFs: scaling all five
// together leaves H_M and H_L unchanged (no torque is measured); the rank check names them.

#include <atomic>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "flexteach/belt/belt_params.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::identification {

enum class FrfChannel { kMotor, kLoad, kRatio };

// Reweighting rounds of the fit with absolute noise (FrfChannelData::std_dev, see Method).
inline constexpr int kFrfReweightRounds = 5;
std::string_view frfChannelName(FrfChannel c);  // "motor", "load", "ratio"

// One measured FRF channel at the lines FrfData::f_hz.
struct FrfChannelData {
  Eigen::VectorXcd H;                        // rad/rad, every entry finite and non-zero
  std::optional<Eigen::VectorXd> coherence;  // magnitude-squared coherence γ², in [0, 1]
  std::optional<double> averages;            // N, the number of averaged periods/blocks, >= 1
  // The relative noise ε per line directly (1 σ of ln|H| and of arg H, i.e. per component of
  // H/|H|), e.g. from a periodic measurement's per-period spread: ε = σ_H/(√2 |H|). When given
  // it replaces the coherence formula (which saturates: with N averages γ̂² ≥ ~1/N, so ε from γ̂²
  // never exceeds ≈ √((N − 1)/(2N)) however noisy the line). Entries >= 0 or +inf (weight 0).
  std::optional<Eigen::VectorXd> noise_band;
  // The absolute standard deviation σ of Ĥ per line (rad/rad, E|Ĥ − H|² = σ²), e.g. a periodic
  // measurement's per-period spread of the mean. When given it replaces noise_band and the
  // coherence formula: the relative noise is σ/(√2 |H|) of the *model* at the optimum (iteratively
  // reweighted, see Method), so a deep anti-resonance dip, where |Ĥ| varies by orders of magnitude
  // between neighbouring lines, is weighted by its own magnitude. Entries >= 0 or +inf.
  std::optional<Eigen::VectorXd> std_dev;
};

struct FrfData {
  Eigen::VectorXd f_hz;                 // Hz, the lines: strictly increasing, > 0, <= 1/(2T)
  std::optional<FrfChannelData> motor;  // θ_M/u
  std::optional<FrfChannelData> load;   // θ_L/u
  std::optional<FrfChannelData> ratio;  // θ_L/θ_M (else formed from motor and load if asked)
  double T = 0.0;                       // s, the sample period of the measurement, > 0
};

enum class FrfModel {
  kSampled,     // G_d(e^{jωT}) of the ZOH discretisation (the measured sampled data)
  kContinuous,  // G(jω)
};

struct FitFrfParams {
  belt::BeltParams initial{};                               // start; the fixed parameters' values
  std::vector<BeltParam> free = defaultFreeParams();        // 1…6 distinct parameters
  std::vector<std::pair<BeltParam, ParamBounds>> bounds{};  // user bounds (others (0, ∞))
  // Channels to fit, distinct; empty: every channel in the data, except a measured ratio when
  // the motor and load channels are both given (it repeats their information). kRatio without a
  // measured ratio is formed from the motor and load channels.
  std::vector<FrfChannel> channels{};
  FrfModel model = FrfModel::kSampled;
  bool fit_delay = true;         // fit τ (not with the ratio alone: it cancels there)
  double delay_initial_s = 0.0;  // s, the fixed τ (or, when fitted, one more start), in [0, 1]
  double max_delay_samples = 4;  // τ scanned over 0 … this (samples) for the starts, [0, 100]
  double f_min_hz = 0.0;         // Hz, band used by the fit, >= 0
  double f_max_hz = std::numeric_limits<double>::infinity();  // Hz, > f_min_hz
  double rank_tolerance = 1e-6;          // smallest accepted relative singular value, in (0, 1)
  double noise_band_min_fraction = 0.8;  // warn below this fraction inside 2 noise bands, [0, 1]
  // Lines whose relative noise ε exceeds this get weight 0, (0, ∞]: the log residual is
  // ≈ Gaussian with σ ε only for small ε; on noise-dominated lines noise raises |Ĥ| (a bias of
  // ln|Ĥ| upwards) and the phase is uniform. Ignored without a noise model (no coherence).
  double max_noise_band = 0.2;
  int max_evaluations = 0;                    // residual evaluations; 0: 400·(p + 1)
  const std::atomic<bool>* cancel = nullptr;  // checked at every evaluation: kCancelled
  // Errors (kInvalidArgument) name the field (prefix "fit_frf."), the value and the range;
  // also initial values outside their bounds.
  [[nodiscard]] Result<void> validate() const;
};

// A derived quantity with its delta-method standard error and 95 % interval.
struct ModalEstimate {
  double value = 0.0;
  double std_error = 0.0;
  double ci_low = 0.0, ci_high = 0.0;  // value ∓ t·SE
};

struct FrfChannelFit {
  FrfChannel channel = FrfChannel::kMotor;
  Eigen::VectorXcd measured;      // rad/rad at every line of f_hz
  Eigen::VectorXcd model;         // the fitted model (with e^{−jωτ}) at every line
  Eigen::VectorXcd log_residual;  // log(H_meas/H_model): ln-magnitude + j·wrapped phase (rad)
  Eigen::VectorXd weight;         // w per line; 0 outside the band
  Eigen::VectorXd noise_band;  // b per line (rad/rad, 1 σ per component): ε·|H_meas|, or σ/√2
                               // with std_dev; empty without a noise model
  double rms_log_magnitude = 0.0;  // RMS of Re log_residual over the band (unweighted)
  double rms_phase_rad = 0.0;      // RMS of Im log_residual over the band
  // Fraction of the band's lines with |H_meas − H_model| <= 2·noise_band; NaN without a band.
  double within_noise_band = std::numeric_limits<double>::quiet_NaN();
};

struct FitFrfResult {
  belt::BeltParams params;                  // identified (fixed parameters = initial)
  std::vector<IdentifiedParam> identified;  // in the order of FitFrfParams::free
  double delay_s = 0.0;                     // τ: H_meas ≈ H_model·e^{−jωτ}
  double delay_initial_s = 0.0;             // τ of the winning start
  double delay_std_error = 0.0;             // s, 0 when not fitted
  bool delay_fitted = false;
  bool has_resonance = false;  // false when Q has no complex pole pair (overdamped)
  ModalEstimate resonance_hz;  // f_r (NaN without a resonance)
  ModalEstimate resonance_zeta;
  ModalEstimate antiresonance_hz;       // f_a = √(K_L/J_L)/2π
  ModalEstimate antiresonance_zeta;     // ζ_a = D_L/(2√(K_L J_L))
  Eigen::VectorXd f_hz;                 // the data's lines
  std::size_t band_lines = 0;           // lines in f_min_hz … f_max_hz
  std::vector<FrfChannelFit> channels;  // in the order motor, load, ratio
  std::vector<std::string> names;       // rows/columns of correlation: free names, then "delay"
  Eigen::MatrixXd correlation;
  double condition_number = 0.0;  // of the weighted Jacobian with unit-norm columns
  double sigma = 0.0;       // √(SSR/(n − p)) of the weighted residuals (≈ 1 if weights right)
  double t_quantile = 0.0;  // Student t₀.₉₇₅ for n − p degrees of freedom
  double within_noise_band = std::numeric_limits<double>::quiet_NaN();  // over all channels
  std::size_t residuals = 0;  // n (2 per line and channel)
  std::size_t starts = 0;     // starting points tried
  int iterations = 0, evaluations = 0;
  bool converged = false;
  std::string stop_reason;
  std::vector<Warning> warnings;  // parameter_at_bound, poorly_determined, outside_noise_band,
                                  // no_resonance
};

// Errors
// - kInvalidArgument (bad data, named): params invalid; T not finite > 0; no channel to fit (or a
//   requested channel missing); a channel, its coherence or f_hz of another length; NaN/inf or
//   0 in H, NaN or a value outside [0, 1] in the coherence (channel, index); N < 1; f_hz not
//   strictly increasing, <= 0 or above the Nyquist frequency 1/(2T) (index, value); coherence
//   or N given for some fitted channels only; fewer band lines with w > 0 than 2 × (free
//   parameters + delay).
// - kInfeasible: not identifiable: Kp, Kv or J_M free with the ratio alone, or all of J_L, K_L,
//   D_L (the ratio fixes only K_L/J_L and D_L/J_L); a rank-deficient Jacobian (the parameters of
//   the null direction).
// - kNotConverged: Levenberg–Marquardt stopped at max_evaluations or ended on an invalid model.
// - kCancelled.
Result<FitFrfResult> fitFrf(const FrfData& data, const FitFrfParams& params = {});

}  // namespace flexteach::identification
