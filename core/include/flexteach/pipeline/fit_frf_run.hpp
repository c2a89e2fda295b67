#pragma once
// Fit of the belt model to an estimated FRF (issue: "FRF fit of an excitation run, compared with
// the time-domain identify on the same run"): the one mapping from excitation's estimate
// (excitation/frf.hpp) to identification's fit input (identification/fit_frf.hpp, whose header
// states the method and its accuracy), the fit's JSON (parameters, intervals, modes, noise-band
// check, per-line overlays) and a side-by-side table of the FRF fit and identifyBelt's
// time-domain fit of the same parameters. Pure functions of their inputs; any thread.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/excitation/frf.hpp"
#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::pipeline {

// Which of the estimate's channels is which: indices into excitation::Frf::channels (the order of
// the channel list given to the estimator). The defaults are the excitation convention: channel
// 0 the motor, 1 the load, and Frf::ratio (when estimated) = load/motor (RatioSpec's defaults).
struct FrfChannelRoles {
  std::optional<std::size_t> motor = 0;
  std::optional<std::size_t> load = 1;
  // Map Frf::ratio to FrfData::ratio. Note: the estimator's ratio is H1 with the motor as the
  // reference, S_ML/S_MM, which noise on the motor biases towards 0 by ≈ 1 − γ²_M (errors in
  // variables, not reduced by averaging); with noisy motor data fit the motor and load channels
  // (fitFrf forms an unbiased ratio from them when asked) rather than this ratio.
  bool ratio = true;
  // Periodic estimates (FrfChannel::std_dev present, averages >= 2): give fitFrf the measured
  // absolute noise σ_H from the per-period spread (FrfChannelData::std_dev; the fit divides it
  // by the model's |H|) instead of the coherence formula.
  // The coherence formula saturates on noise-dominated lines (γ̂² ≥ ~1/n_d, so ε ≤ ≈ 0.66 for
  // n_d = 8, while the true relative error grows without bound): on the soft-belt acceptance
  // test it underestimated the error of the load's weak high-frequency lines 3–10×, which
  // biased K_L and J_L by −0.5 % and left K_L's truth outside its interval in 20 of 20 seeds.
  bool period_spread = true;
  // σ_H² is averaged over ±noise_half_width lines (fit_frf_run.cpp, smoothedStdDev): one line's
  // spread has only 2(M − 1) degrees of freedom, and a weight from it is correlated with that
  // line's error, which biases the fit. Additive output noise makes σ_H smooth in f (it follows
  // 1/|U|, flat for a multisine), so the average loses nothing. Dividing by the model's |H|
  // rather than by an average of |Ĥ| keeps a deep anti-resonance dip right: an earlier average
  // of ln|Ĥ| over the lines overweighted the dip's lines ~30× (σ = 1.6–2.2 instead of 1, D_L
  // 40 % off on the soft belt example). [0, 1000].
  int noise_half_width = 10;
};

// FrfData on the estimate's lines: H, coherence γ² and the number of averages n_d
// (Frf::averages: periods or Welch segments) of each mapped channel, the absolute noise σ_H
// from the per-period spread averaged over neighbouring lines (periodic estimates, see
// period_spread),
// T as given. A channel index
// beyond the estimate is skipped when it is a default role (a one-channel estimate maps only the
// motor) and an error when the caller named it. Errors (kInvalidArgument): T not finite > 0
// ("T"), noise_half_width outside [0, 1000], a named index out of range
// ("roles.motor"/"roles.load"), an estimate without lines or whose channels' lengths differ from
// f_hz ("frf.f_hz"), averages < 1 ("frf.averages"), no channel mapped. The data's own checks
// (zeros, NaN, Nyquist) are fitFrf's.
Result<identification::FrfData> frfDataFromEstimate(const excitation::Frf& frf, double T,
                                                    const FrfChannelRoles& roles = {});

// {"parameters": [{"name", "unit", "initial", "value", "std_error", "ci95": [lo, hi],
//   "at_bound"}], "delay": {"s", "initial_s", "std_error", "fitted"},
//  "resonance": {"has", "hz": {"value", "std_error", "ci95"}, "zeta": {…}},
//  "antiresonance": {"hz": {…}, "zeta": {…}}, "noise_band": {"within_2_bands", "channels":
//  {name: fraction}}, "channels": [{"channel", "rms_log_magnitude", "rms_phase_rad",
//  "within_noise_band", "lines": {"f_hz", "measured_magnitude", "measured_phase_deg",
//  "model_magnitude", "model_phase_deg", "noise_band", "weight"}}], "correlation": {"names",
//  "matrix"}, "band_lines", "condition_number", "sigma", "t_quantile", "residuals", "starts",
//  "iterations", "evaluations", "converged", "stop_reason", "drive": {Kp, Kv, J_M, J_L, K_L,
//  D_L}, "warnings": [{"code", "message"}]}.
// SI units (frequencies Hz, phases degrees, unwrapped along f per channel); magnitudes rad/rad.
// NaN (no noise band, no resonance) is written as null.
nlohmann::json toJson(const identification::FitFrfResult& fit);

// One row of the comparison: a quantity estimated by both fits (or by one: the other side NaN).
struct FitComparisonRow {
  std::string name;  // "J_M" … "Kv", "delay", "antiresonance_hz", "resonance_hz"
  std::string unit;
  double frf_value = 0.0, frf_std_error = 0.0, frf_ci_low = 0.0, frf_ci_high = 0.0;
  double time_value = 0.0, time_std_error = 0.0, time_ci_low = 0.0, time_ci_high = 0.0;
  double relative_difference = 0.0;  // (frf − time)/|time|; NaN when a side is missing or 0
  bool intervals_overlap = false;    // the two 95 % intervals intersect
};

struct FitComparison {
  std::vector<FitComparisonRow> rows;
  double max_relative_difference = 0.0;  // over the parameters estimated by both (not the delay)
};

// The rows: every parameter free in either fit (a parameter fixed in one fit shows that fit's
// fixed value with SE 0 and its interval [value, value]), the delay (fitFrf's τ against
// identifyBelt's offset τ, the same convention: measured ≈ model delayed by τ), the
// anti-resonance √(K_L/J_L)/2π (time side: delta method from K_L, J_L, their SEs and
// correlation; only when both are free there, else from the values with SE 0) and the
// resonance (time side: belt::BeltModel's resonance_hz of the identified model, SE NaN).
// Errors (kInvalidArgument): an identified parameters model that belt::makeBeltModel rejects.
Result<FitComparison> compareFits(const identification::FitFrfResult& frf,
                                  const identification::IdentifyResult& time);

// {"rows": [{"name", "unit", "frf": {"value", "std_error", "ci95"}, "time": {…},
//   "relative_difference", "intervals_overlap"}], "max_relative_difference"}; NaN as null.
nlohmann::json toJson(const FitComparison& comparison);

// The comparison as a plain-text table for a terminal (one line per row, %.6g values).
std::string formatComparison(const FitComparison& comparison);

}  // namespace flexteach::pipeline
