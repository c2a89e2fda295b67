// The model responses and residuals of fitFrf.

#include "fit_frf_problem.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "fit_frf_response.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/lti/state_space.hpp"

namespace flexteach::identification::detail {

namespace {

constexpr double kStepTheta = 1e-5;  // central-difference step in θ (relative 1e-5)

// log h = ln|h| + j·arg h; ln|h| as ½ ln|h|² (no hypot: |h| is far from the range limits in a
// fit; std::log otherwise).
std::complex<double> logOf(std::complex<double> h) {
  const double n = h.real() * h.real() + h.imag() * h.imag();  // std::norm calls hypot
  if (!(n > 1e-300 && n < 1e300)) return std::log(h);
  return {0.5 * std::log(n), std::atan2(h.imag(), h.real())};
}

// a wrapped into (−π, π], as the principal argument of log(H_meas/H_model).
double wrapPhase(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > kPi || a <= -kPi) {
    a -= 2.0 * kPi * std::nearbyint(a / (2.0 * kPi));
    if (a <= -kPi) a += 2.0 * kPi;
    if (a > kPi) a -= 2.0 * kPi;
  }
  return a;
}

}  // namespace

FrfProblem::FrfProblem(const FrfPrepared& data, const FitFrfParams& params,
                       std::vector<ParamMap> maps)
    : data_(data), params_(params), maps_(std::move(maps)), delay_start_(params.delay_initial_s) {
  for (const FrfFitChannel& c : data.channels) {
    values_ += 2 * static_cast<int>(c.lines.size());
    need_log_motor_ = need_log_motor_ || c.channel != FrfChannel::kLoad;
    need_log_load_ = need_log_load_ || c.channel != FrfChannel::kMotor;
  }
  weightsChanged();
  points_.resize(data.omega.size());
  for (Eigen::Index i = 0; i < points_.size(); ++i) {
    const double w = data.omega[i];
    points_[i] = params.model == FrfModel::kSampled ? std::polar(1.0, w * data.T)
                                                    : std::complex<double>(0.0, w);
  }
}

belt::BeltParams FrfProblem::paramsAt(const Eigen::VectorXd& x) const {
  belt::BeltParams b = params_.initial;
  for (std::size_t j = 0; j < maps_.size(); ++j) {
    setParam(b, params_.free[j], maps_[j].value(x[static_cast<Eigen::Index>(j)]));
  }
  return b;
}

double FrfProblem::delayAt(const Eigen::VectorXd& x) const {
  if (!data_.fit_delay) return delay_start_;
  return delay_start_ + x[x.size() - 1] * data_.T;
}

std::optional<FrfResponse> FrfProblem::response(const belt::BeltParams& p) {
  ++evaluations_;
  if (params_.cancel && params_.cancel->load()) {
    cancelled_ = true;
    return std::nullopt;
  }
  auto m = belt::makeBeltModel(p);
  if (!m) return std::nullopt;
  std::optional<lti::DiscreteSystem> sampled;
  if (params_.model == FrfModel::kSampled) {
    auto d = lti::discretize(m->physical, data_.T, lti::Hold::kZoh);
    if (!d) return std::nullopt;
    sampled = std::move(*d);
  }
  const Eigen::Index n = data_.omega.size();
  FrfResponse r{Eigen::VectorXcd(n), Eigen::VectorXcd(n), {}, {}};
  const Eigen::MatrixXd& M = sampled ? sampled->Ad : m->physical.A;
  const Eigen::VectorXd& b0 = sampled ? sampled->B0 : m->physical.B;
  const Eigen::Vector4d b1 =
      sampled && sampled->B1.size() == 4 ? Eigen::Vector4d(sampled->B1) : Eigen::Vector4d::Zero();
  SchurResponse schur;
  if (M.rows() == 4 && M.cols() == 4 && b0.size() == 4 &&
      schur.compute(Eigen::Matrix4d(M), Eigen::Vector4d(b0), b1)) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!schur.at(points_[i], r.motor[i], r.load[i])) return std::nullopt;  // at a pole
    }
  } else {  // not reached for the belt model; lti's LU per line
    for (Eigen::Index i = 0; i < n; ++i) {
      auto y = sampled ? lti::discreteResponse(*sampled, data_.omega[i])
                       : lti::continuousResponse(m->physical, data_.omega[i]);
      if (!y) return std::nullopt;
      r.motor[i] = (*y)[0];  // x = [θ_M, θ̇_M, θ_L, θ̇_L], C = I
      r.load[i] = (*y)[2];
    }
  }
  if (!r.motor.allFinite() || !r.load.allFinite()) return std::nullopt;
  if (need_log_motor_) r.log_motor = r.motor.unaryExpr(&logOf);
  if (need_log_load_) r.log_load = r.load.unaryExpr(&logOf);
  return r;
}

Eigen::VectorXcd FrfProblem::channelModel(const FrfResponse& r, const FrfFitChannel& c,
                                          double tau) const {
  if (c.channel == FrfChannel::kRatio) return r.load.cwiseQuotient(r.motor);
  const Eigen::VectorXcd& h = c.channel == FrfChannel::kMotor ? r.motor : r.load;
  Eigen::VectorXcd out(h.size());
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    out[i] = h[i] * std::polar(1.0, -data_.omega[i] * tau);
  }
  return out;
}

void FrfProblem::residualsOf(const FrfResponse& r, double tau, Eigen::VectorXd& out) const {
  out.resize(values_);
  Eigen::Index at = 0;
  for (const FrfFitChannel& c : data_.channels) {
    // log(H_meas/(H e^{−jωτ})) = log H_meas − log H + jωτ, the phase wrapped as log's.
    const bool delayed = c.channel != FrfChannel::kRatio;
    const auto k = static_cast<Eigen::Index>(c.lines.size());
    for (Eigen::Index j = 0; j < k; ++j) {
      const Eigen::Index i = c.lines[static_cast<std::size_t>(j)];
      const std::complex<double> lm = c.channel == FrfChannel::kMotor ? r.log_motor[i]
                                      : c.channel == FrfChannel::kLoad
                                          ? r.log_load[i]
                                          : r.log_load[i] - r.log_motor[i];
      const std::complex<double> e = c.log_measured[i] - lm;
      const double phase = delayed ? e.imag() + data_.omega[i] * tau : e.imag();
      out[at + j] = c.weight[i] * e.real();
      out[at + k + j] = c.weight[i] * wrapPhase(phase);
    }
    at += 2 * k;
  }
}

void FrfProblem::weightsChanged() {
  double wmax = 0.0;
  for (const FrfFitChannel& c : data_.channels) wmax = std::max(wmax, c.weight.maxCoeff());
  penalty_ = 1e3 * (1.0 + wmax);
}

bool FrfProblem::residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
  const double tau = delayAt(x);
  auto resp = std::isfinite(tau) ? response(paramsAt(x)) : std::nullopt;
  if (cancelled_) return false;
  if (resp) residualsOf(*resp, tau, r);
  if (!resp || !r.allFinite()) r.setConstant(values_, penalty_);
  return true;
}

bool FrfProblem::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
  J.resize(values_, x.size());
  const Eigen::Index thetas = static_cast<Eigen::Index>(maps_.size());
  for (Eigen::Index j = 0; j < thetas; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += kStepTheta;
    xm[j] -= kStepTheta;
    if (!residuals(xp, rp_) || !residuals(xm, rm_)) return false;
    J.col(j) = (rp_ - rm_) / (2.0 * kStepTheta);
  }
  if (!data_.fit_delay) return true;
  auto col = J.col(x.size() - 1);
  col.setZero();
  Eigen::Index at = 0;
  for (const FrfFitChannel& c : data_.channels) {
    const auto k = static_cast<Eigen::Index>(c.lines.size());
    if (c.channel != FrfChannel::kRatio) {
      for (Eigen::Index j = 0; j < k; ++j) {
        const Eigen::Index i = c.lines[static_cast<std::size_t>(j)];
        col[at + k + j] = c.weight[i] * data_.omega[i] * data_.T;
      }
    }
    at += 2 * k;
  }
  return true;
}

}  // namespace flexteach::identification::detail
