#pragma once
// Identification of the belt model (docs/design.md §4) from a measured log (issue 10): the model's
// J_M, J_L, K_L, D_L (and optionally the servo gains Kp, Kv) fitted to the measured motor and/or
// load position for a known taught-data input u, by nonlinear least squares. Pure numerics, any
// thread; cancellable.
//
// Method
// - Model: the project's own exact ZOH simulation (simulation::simulateNumeric) of the candidate
//   belt::BeltModel driven by u at the period T; no second simulator. Between samples the
//   simulated position is the cubic Hermite interpolant of position and velocity (C¹, error
//   ≈ T⁴·|θ⁗|/384); before t = 0 the axis is at rest at 0; after the last sample of u the input
//   is held at its last value (the servo holds its final reference).
// - Residuals e_i = measured(t_i) − model(t_i − τ) on every given channel (motor and/or load,
//   unweighted: both channels are taken to have the same noise level), τ the time offset of the
//   log (τ > 0: the log is late). The log's times are taken relative to its first sample.
// - τ starts from the cross-correlation estimate of analysis::compareChannel (starting model vs
//   the first channel) and is then fitted with the parameters (unless fit_offset is false).
// - Free parameters are fitted through a smooth map from an unbounded variable θ, so the
//   bounds always hold: (0, ∞): p = p₀·e^θ; (lo, ∞): p = lo + (p₀ − lo)·e^θ; (lo, hi):
//   p = lo + (hi − lo)·σ(θ + θ₀) with the logistic σ. Parameters not free keep their initial
//   values exactly.
// - Minimiser: Eigen's Levenberg–Marquardt (unsupported/Eigen/LevenbergMarquardt) with a
//   central-difference Jacobian in θ.
// - Statistics at the optimum: Cov_θ = σ²·(JᵀJ)⁻¹, σ² = SSR/(n − p), mapped to physical units by
//   the delta method (Cov_p = D·Cov_θ·D, D = diag(dp/dθ)); 95 % intervals p ± t₀.₉₇₅,ₙ₋ₚ·SE; the
//   correlation matrix; the condition number of the Jacobian with unit-norm columns (scale
//   free). A relative singular value below rank_tolerance is reported as "not identifiable",
//   naming the parameters of the null direction; so is a parameter whose 1 % change moves the
//   model by less than 3e-8 of the motion (RMS), which the difference Jacobian cannot separate
//   from the simulation's rounding (e.g. K_L of a very stiff belt seen on the motor). This
//   threshold is a heuristic: the paper belt's K_L sits ~3× above it.
// - Starts: the project's values, and the three best points of a scan of K_L over ×¼ … ×4 (the
//   belt frequency is the direction with many local minima) × whole-sample offsets; the lowest
//   final sum of squares wins.
//
// Accuracy (tests/core/identification/identify_belt_test.cpp): noise-free synthetic logs made
// by the simulator recover the parameters to ~1e-6 relative from a start 20–30 % off; with white
// noise the true values lie inside the 95 % intervals and within a few % of the truth.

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

namespace flexteach::identification {

// The parameters of belt::BeltParams that can be fitted.
enum class BeltParam { kJ_M, kJ_L, kK_L, kD_L, kKp, kKv };
inline constexpr std::size_t kBeltParamCount = 6;

std::string_view beltParamName(BeltParam p);  // "J_M", "J_L", "K_L", "D_L", "Kp", "Kv"
std::string_view beltParamUnit(BeltParam p);  // "kg·m²", "N·m/rad", "N·m·s/rad", "1/s"
// Parses a name (exact or case-insensitive). Errors: kInvalidArgument listing the names.
Result<BeltParam> parseBeltParam(std::string_view name);
// Parses a comma-separated list ("J_M,J_L,K_L"). Errors: unknown or repeated name, empty list.
Result<std::vector<BeltParam>> parseBeltParamList(std::string_view list);
double getParam(const belt::BeltParams& params, BeltParam p);
void setParam(belt::BeltParams& params, BeltParam p, double value);
std::vector<BeltParam> defaultFreeParams();  // J_M, J_L, K_L, D_L

// Bounds of one parameter in its unit. Defaults: (0, ∞) for every parameter.
struct ParamBounds {
  double lower = 0.0;                                      // >= 0, finite
  double upper = std::numeric_limits<double>::infinity();  // > lower (may be ∞)
};

// A measured log on the input's time axis.
struct IdentifyData {
  Eigen::VectorXd u;                     // rad, the taught data u_k applied at kT (ZOH)
  double T = 0.0;                        // s, sample period of u
  Eigen::VectorXd t;                     // s, measured sample times (strictly increasing, uniform)
  std::optional<Eigen::VectorXd> motor;  // rad, measured motor position at t (relative to start)
  std::optional<Eigen::VectorXd> load;   // rad, measured load position at t
};

struct IdentifyParams {
  belt::BeltParams initial{};                               // start; the fixed parameters' values
  std::vector<BeltParam> free = defaultFreeParams();        // 1…6 distinct parameters
  std::vector<std::pair<BeltParam, ParamBounds>> bounds{};  // user bounds (others (0, ∞))
  bool fit_offset = true;                                   // fit the time offset τ of the log
  double max_offset_s = 0.02;       // s, |τ| bound of the cross-correlation start, in [0, 10]
  std::size_t min_samples = 100;    // fewest measured samples per channel, >= 10
  double min_excitation = 1e-3;     // rad, smallest max−min of u and of each measured channel
  double uniform_tolerance = 1e-3;  // largest |Δt − dt|/dt accepted, in (0, 0.5]
  double rank_tolerance = 1e-6;     // smallest accepted relative singular value, in (0, 1)
  int max_evaluations = 0;          // residual evaluations; 0: 400·(p + 1)
  const std::atomic<bool>* cancel = nullptr;  // checked at every evaluation: kCancelled
  // Errors (kInvalidArgument) name the field, the value and the range; also initial values
  // outside their bounds.
  [[nodiscard]] Result<void> validate() const;
};

struct IdentifiedParam {
  BeltParam param = BeltParam::kJ_M;
  double initial = 0.0;                // unit of the parameter
  double value = 0.0;                  // identified
  double std_error = 0.0;              // standard error (delta method)
  double ci_low = 0.0, ci_high = 0.0;  // 95 % interval value ∓ t·SE
  ParamBounds bounds{};
  bool at_bound = false;  // ended at (numerically on) a bound: its SE is not meaningful
};

struct ChannelFit {
  std::string channel;       // "motor" or "load"
  double rms = 0.0;          // rad, RMS of the residual
  Eigen::VectorXd measured;  // rad, at IdentifyResult::t
  Eigen::VectorXd model;     // rad, model(t − τ) with the identified parameters
  Eigen::VectorXd residual;  // rad, measured − model
};

struct IdentifyResult {
  belt::BeltParams params;                  // identified (fixed parameters = initial)
  std::vector<IdentifiedParam> identified;  // in the order of IdentifyParams::free
  double offset_s = 0.0;                    // τ: measured(t) ≈ model(t − τ)
  double offset_initial_s = 0.0;            // τ from the cross-correlation, before the fit
  double offset_std_error = 0.0;            // s, 0 when not fitted
  bool offset_fitted = true;
  Eigen::VectorXd t;                 // s, the measured times (relative to the first)
  std::vector<ChannelFit> channels;  // motor first
  std::vector<std::string> names;    // rows/columns of correlation: free names, then "offset"
  Eigen::MatrixXd correlation;       // of the estimates
  double condition_number = 0.0;     // of the Jacobian with unit-norm columns
  double sigma = 0.0;                // rad, √(SSR/(n − p))
  double t_quantile = 0.0;           // Student t₀.₉₇₅ for n − p degrees of freedom
  std::size_t residuals = 0;         // n
  int iterations = 0, evaluations = 0;
  bool converged = false;
  std::string stop_reason;  // Levenberg–Marquardt's stop criterion
  std::vector<Warning> warnings;
};

// Errors
// - kInvalidArgument (bad data, named): params invalid; T not finite > 0; u empty or with a
//   non-finite value (index); no motor and no load channel; a channel or t of another length;
//   NaN/inf in t or a channel (channel, index); time not strictly increasing or not uniform
//   (index, the step and dt); fewer than min_samples samples; no excitation (u or a channel
//   moves less than min_excitation: the range); the log does not cover the input's motion.
// - kInfeasible: the Jacobian is rank deficient — "not identifiable from the motor channel:
//   K_L, …" (the parameters of the null direction).
// - kNotConverged: Levenberg–Marquardt stopped at max_evaluations or on a non-finite residual.
// - kCancelled.
Result<IdentifyResult> identifyBelt(const IdentifyData& data, const IdentifyParams& params = {});

}  // namespace flexteach::identification
