#pragma once
// Internal: the least-squares problem of fitFrf (fit_frf.hpp): the prepared data, the model's
// responses at the lines and the weighted complex-log residuals; the checks of the data and the
// starting points (fit_frf_setup.cpp). Not installed.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fit_common.hpp"
#include "flexteach/identification/fit_frf.hpp"

namespace flexteach::identification::detail {

// One fitted channel on all of the data's lines.
struct FrfFitChannel {
  FrfChannel channel = FrfChannel::kMotor;
  Eigen::VectorXcd measured;        // rad/rad (a formed ratio: load/motor)
  Eigen::VectorXcd log_measured;    // log(measured): ln|H| + j·arg H, arg in (−π, π]
  Eigen::VectorXd weight;           // w per line, 0 outside the band
  Eigen::VectorXd eps;              // relative noise ε per line; empty without coherence and N
  Eigen::VectorXd sigma;            // absolute σ of Ĥ per line (reweighted channels); else empty
  std::vector<Eigen::Index> lines;  // the band's lines with w > 0
};

struct FrfPrepared {
  std::vector<FrfFitChannel> channels;  // motor, load, ratio (those fitted)
  Eigen::VectorXd omega;                // rad/s, every line
  double T = 0.0;                       // s
  bool fit_delay = false;               // asked for and some channel depends on τ
  std::size_t band_lines = 0;           // lines in the band (any weight)
};

// The checks of fitFrf's data (kInvalidArgument, fit_frf.hpp lists them), the weights and the
// identifiability refusals of the ratio alone (kInfeasible).
Result<FrfPrepared> prepareFrfData(const FrfData& data, const FitFrfParams& params);

// The model's motor and load responses (rad/rad, no delay) at every line, and their logarithms
// (ln|H| + j·arg H) where a fitted channel needs them (else empty): the residuals are differences
// of logarithms, so a delay scan or the ratio costs no further log or exp per line.
struct FrfResponse {
  Eigen::VectorXcd motor, load;
  Eigen::VectorXcd log_motor, log_load;
};

// x = [θ_1 … θ_p, (τ − τ₀)/T (if fitted)]; residuals per channel: [Re; Im] of w·log(H/H_model).
class FrfProblem {
 public:
  FrfProblem(const FrfPrepared& data, const FitFrfParams& params, std::vector<ParamMap> maps);
  [[nodiscard]] int inputs() const {
    return static_cast<int>(maps_.size()) + (data_.fit_delay ? 1 : 0);
  }
  [[nodiscard]] int values() const { return values_; }
  [[nodiscard]] belt::BeltParams paramsAt(const Eigen::VectorXd& x) const;
  [[nodiscard]] double delayAt(const Eigen::VectorXd& x) const;  // s
  [[nodiscard]] double delayStart() const { return delay_start_; }
  // The responses for a candidate; nullopt for an invalid model or on cancel (then cancelled()).
  std::optional<FrfResponse> response(const belt::BeltParams& p);
  // The model of one channel at every line (with e^{−jωτ} for motor and load).
  [[nodiscard]] Eigen::VectorXcd channelModel(const FrfResponse& r, const FrfFitChannel& c,
                                              double tau) const;
  // The weighted residuals of a response with delay tau.
  void residualsOf(const FrfResponse& r, double tau, Eigen::VectorXd& out) const;
  // The data's weights were changed (reweighting): refreshes what depends on them.
  void weightsChanged();
  // Residuals at x; a large constant vector for an invalid candidate. False on cancel.
  bool residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r);
  // Central differences in θ; the delay's column is exact: ∂/∂(τ/T) of w·arg(H_meas/H_model)
  // is w·ω·T (0 for the real parts and the ratio).
  bool jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J);
  [[nodiscard]] bool cancelled() const { return cancelled_; }
  [[nodiscard]] int evaluations() const { return evaluations_; }
  [[nodiscard]] const std::vector<ParamMap>& maps() const { return maps_; }

 private:
  const FrfPrepared& data_;
  const FitFrfParams& params_;
  std::vector<ParamMap> maps_;
  Eigen::VectorXcd points_;  // per line: z = e^{jωT} (sampled model) or jω (continuous)
  bool need_log_motor_ = false, need_log_load_ = false;
  Eigen::VectorXd rp_, rm_;   // the Jacobian's residual buffers
  double delay_start_ = 0.0;  // s, τ at x_last = 0 (the fixed τ when not fitted)
  int values_ = 0;
  double penalty_ = 1.0;
  int evaluations_ = 0;
  bool cancelled_ = false;
};

// Starting points: x = 0 (the project's values) and the data-driven starts (fit_frf.hpp,
// Method), each with the best delay of the scan. Empty on cancel.
std::vector<Eigen::VectorXd> frfStartingPoints(FrfProblem& problem, const FrfPrepared& data,
                                               const FitFrfParams& params);

// The statistics at the optimum x (fit_frf_statistics.cpp): fills out.identified, names,
// correlation, condition_number, sigma, t_quantile, delay_std_error and the warnings; returns the
// active entries of x (not at a bound) and their covariance. kInfeasible for a rank-deficient
// Jacobian, naming the parameters.
struct FrfStats {
  std::vector<Eigen::Index> active;
  Eigen::MatrixXd cov_x;  // of x[active]
};
Result<FrfStats> frfStatistics(FitFrfResult& out, const FrfProblem& problem,
                               const FrfPrepared& data, const FitFrfParams& params,
                               const Eigen::VectorXd& x, const Eigen::MatrixXd& J,
                               const Eigen::VectorXd& resid);

// The resonance and anti-resonance of out.params with their delta-method intervals.
Result<void> frfModes(FitFrfResult& out, const FrfProblem& problem, const Eigen::VectorXd& x,
                      const FrfStats& stats);

}  // namespace flexteach::identification::detail
