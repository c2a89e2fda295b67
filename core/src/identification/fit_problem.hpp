#pragma once
// Internal: the least-squares problem of identifyBelt (residuals of the simulated model on the
// log's times); the bounded parameter maps are in fit_common.hpp. Not installed; used by
// identify_belt.cpp.

#include <atomic>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fit_common.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::identification::detail {

// x = [θ_1 … θ_p, τ/T (if fitted)]; residuals [motor; load] in rad.
class FitProblem {
 public:
  FitProblem(const IdentifyData& data, const IdentifyParams& params, std::vector<ParamMap> maps,
             double offset_start);
  [[nodiscard]] int inputs() const {
    return static_cast<int>(maps_.size()) + (fit_offset_ ? 1 : 0);
  }
  [[nodiscard]] int values() const { return static_cast<int>(measured_.size()); }
  [[nodiscard]] belt::BeltParams paramsAt(const Eigen::VectorXd& x) const;
  [[nodiscard]] double offsetAt(const Eigen::VectorXd& x) const;  // s
  // The model on the log's times, [motor; load] as measured_; nullopt when the candidate is not
  // a valid model (outside the representable range) or on cancel (cancelled() then true).
  std::optional<Eigen::VectorXd> model(const Eigen::VectorXd& x);
  // Residuals measured − model; a large constant vector for an invalid candidate, so that the
  // minimiser backs off. Returns false on cancel.
  bool residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r);
  // Sum of squared residuals at x with the offset entry replaced by each of `offsets` (s), from
  // one simulation: +∞ for an invalid candidate. Empty on cancel.
  std::vector<double> scanOffsets(const Eigen::VectorXd& x, const std::vector<double>& offsets);
  // Central differences in x. Returns false on cancel.
  bool jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J);
  [[nodiscard]] bool cancelled() const { return cancelled_; }
  [[nodiscard]] int evaluations() const { return evaluations_; }
  [[nodiscard]] const Eigen::VectorXd& measured() const { return measured_; }
  [[nodiscard]] double offsetStart() const { return offset_start_; }

 private:
  struct Sim;
  // The model's samples at the log's times for offset tau from one simulation.
  void sample(const Sim& sim, double tau, Eigen::VectorXd& out) const;
  std::optional<Sim> simulate(const Eigen::VectorXd& x);
  const IdentifyData& data_;
  const IdentifyParams& params_;
  std::vector<ParamMap> maps_;
  bool fit_offset_ = true;
  double offset_start_ = 0.0;  // s, τ at x = 0 (the fixed τ when not fitted)
  Eigen::VectorXd u_;          // the input extended to cover the log
  Eigen::VectorXd measured_;   // [motor; load]
  double penalty_ = 1.0;       // residual of an invalid candidate
  int evaluations_ = 0;
  bool cancelled_ = false;
};

// The checks of identifyBelt's data (its header lists the errors; kInvalidArgument).
Result<void> checkData(const IdentifyData& data, const IdentifyParams& params);

// Starts of Levenberg–Marquardt: x = 0 (the project's values, the cross-correlation offset) and
// the best points of a scan over K_L × whole-sample offsets (fit_setup.cpp). Empty on cancel.
std::vector<Eigen::VectorXd> startingPoints(FitProblem& problem, const IdentifyParams& params,
                                            const std::vector<ParamMap>& maps, double T);

}  // namespace flexteach::identification::detail
