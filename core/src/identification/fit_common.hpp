#pragma once
// Internal: the parts shared by the two belt fits, identifyBelt (time domain, identify_belt.cpp)
// and fitFrf (frequency domain, fit_frf*.cpp): the bounded parameter maps, the starting
// parameter maps, Eigen's Levenberg–Marquardt functor, its stop reasons, the Student t quantile
// and the statistics at the optimum (scale-free SVD of the Jacobian, covariance, correlation).
// Not installed.

#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "flexteach/belt/belt_params.hpp"
#include "flexteach/identification/identify_belt.hpp"

namespace flexteach::identification::detail {

// p = map(θ), smooth and inside the bounds for every finite θ (identify_belt.hpp, Method).
struct ParamMap {
  enum class Kind { kLog, kShiftedLog, kLogistic } kind = Kind::kLog;
  double lower = 0.0, upper = 0.0, start = 0.0, theta0 = 0.0;
  static ParamMap make(double start, const ParamBounds& b);
  [[nodiscard]] double value(double theta) const;
  [[nodiscard]] double derivative(double theta) const;  // dp/dθ
  [[nodiscard]] double theta(double value) const;       // the inverse (value inside the bounds)
  [[nodiscard]] bool atBound(double theta) const;       // within 1e-4 of a bound (relative)
};

// The bounds of p: the user's entry for p, else (0, ∞).
ParamBounds boundsOf(BeltParam p, const std::vector<std::pair<BeltParam, ParamBounds>>& bounds);

// One map per free parameter, started at its initial value; D_L = 0 (or at its lower bound)
// starts at a load damping ratio of 1e-3 instead, as a log map cannot leave 0.
std::vector<ParamMap> makeParamMaps(const belt::BeltParams& initial,
                                    const std::vector<BeltParam>& free,
                                    const std::vector<std::pair<BeltParam, ParamBounds>>& bounds);

// The checks of initial, free and bounds shared by IdentifyParams and FitFrfParams (messages
// "<prefix>.free …", "<prefix>.bounds.K_L.upper …"; belt_param_set.cpp).
Result<void> validateFreeParams(std::string_view prefix, const belt::BeltParams& initial,
                                const std::vector<BeltParam>& free,
                                const std::vector<std::pair<BeltParam, ParamBounds>>& bounds);

// Student t quantile t_{0.975, ν} (Cornish–Fisher expansion about the normal quantile; error
// < 1e-3 for ν >= 5).
double tQuantile975(double nu);

// Levenberg–Marquardt's stop criterion in words.
std::string_view stopReason(Eigen::LevenbergMarquardtSpace::Status s);

// Eigen's Levenberg–Marquardt functor around a problem with inputs(), values(),
// residuals(x, f) and jacobian(x, J) (false: cancelled).
template <typename Problem>
struct LmFunctor : Eigen::DenseFunctor<double> {
  Problem* problem;
  explicit LmFunctor(Problem* p) : DenseFunctor(p->inputs(), p->values()), problem(p) {}
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    return problem->residuals(x, f) ? 0 : -1;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    return problem->jacobian(x, J) ? 0 : -1;
  }
};

// The Jacobian's active columns scaled to unit norm, and their SVD: the condition number is
// scale free (smax / smin).
struct JacobianSvd {
  Eigen::VectorXd norms;  // the columns' norms
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  double smax = 0.0, smin = 0.0;
  double condition_number = 0.0;  // smax / smin (∞ for smin = 0)
};
// Ja: residuals × m active columns, m >= 1.
JacobianSvd analyseJacobian(const Eigen::MatrixXd& Ja);

// The names of the near-null direction (|v_j| >= 0.25 in the last right singular vector),
// largest first, comma separated.
std::string nullDirectionNames(const JacobianSvd& j, const std::vector<std::string>& names);

// Cov_x = σ² (JᵀJ)⁻¹ = σ² N⁻¹ V S⁻² Vᵀ N⁻¹ with N = diag(column norms).
Eigen::MatrixXd covarianceOf(const JacobianSvd& j, double sigma);

// The correlation matrix of a covariance (0 where a variance is 0).
Eigen::MatrixXd correlationOf(const Eigen::MatrixXd& cov);

}  // namespace flexteach::identification::detail
