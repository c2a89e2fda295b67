// The model responses and residuals of fitFrf.

#include "fit_frf_problem.hpp"

#include <cmath>
#include <complex>

#include <Eigen/LU>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/lti/state_space.hpp"

namespace flexteach::identification::detail {

namespace {

constexpr double kStepTheta = 1e-5;  // central-difference step in θ (relative 1e-5)
constexpr double kStepDelay = 1e-4;  // … and in τ/T (samples)

}  // namespace

FrfProblem::FrfProblem(const FrfPrepared& data, const FitFrfParams& params,
                       std::vector<ParamMap> maps)
    : data_(data), params_(params), maps_(std::move(maps)), delay_start_(params.delay_initial_s) {
  double wmax = 0.0;
  for (const FrfFitChannel& c : data.channels) {
    values_ += 2 * static_cast<int>(c.lines.size());
    wmax = std::max(wmax, c.weight.maxCoeff());
  }
  penalty_ = 1e3 * (1.0 + wmax);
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
  FrfResponse r{Eigen::VectorXcd(n), Eigen::VectorXcd(n)};
  if (sampled && sampled->Ad.rows() == 4 && sampled->Ad.cols() == 4) {
    // lti::discreteResponse's solve, (zI − A_d)⁻¹(B0 + z B1) with C = I, D = 0, on fixed-size
    // 4×4 matrices (no allocation or validation per line: 8× faster on 2000 lines).
    const Eigen::Matrix4cd A = sampled->Ad.cast<std::complex<double>>();
    const Eigen::Vector4cd B0 = sampled->B0.cast<std::complex<double>>();
    const Eigen::Vector4cd B1 = sampled->B1.size() == 4
                                    ? Eigen::Vector4cd(sampled->B1.cast<std::complex<double>>())
                                    : Eigen::Vector4cd::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::complex<double> z = std::polar(1.0, data_.omega[i] * data_.T);
      Eigen::Matrix4cd M = -A;
      M.diagonal().array() += z;
      const Eigen::PartialPivLU<Eigen::Matrix4cd> lu(M);
      if (!(lu.rcond() > 1e-14)) return std::nullopt;  // at a pole
      const Eigen::Vector4cd x = lu.solve(B0 + z * B1);
      r.motor[i] = x[0];
      r.load[i] = x[2];
    }
    if (!r.motor.allFinite() || !r.load.allFinite()) return std::nullopt;
    return r;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    auto y = sampled ? lti::discreteResponse(*sampled, data_.omega[i])
                     : lti::continuousResponse(m->physical, data_.omega[i]);
    if (!y) return std::nullopt;
    r.motor[i] = (*y)[0];  // x = [θ_M, θ̇_M, θ_L, θ̇_L], C = I
    r.load[i] = (*y)[2];
  }
  if (!r.motor.allFinite() || !r.load.allFinite()) return std::nullopt;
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
    const Eigen::VectorXcd model = channelModel(r, c, tau);
    const auto k = static_cast<Eigen::Index>(c.lines.size());
    for (Eigen::Index j = 0; j < k; ++j) {
      const Eigen::Index i = c.lines[static_cast<std::size_t>(j)];
      const std::complex<double> e = std::log(c.measured[i] / model[i]);  // Im in (−π, π]
      out[at + j] = c.weight[i] * e.real();
      out[at + k + j] = c.weight[i] * e.imag();
    }
    at += 2 * k;
  }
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
  Eigen::VectorXd rp, rm;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const bool is_delay = data_.fit_delay && j == x.size() - 1;
    const double h = is_delay ? kStepDelay : kStepTheta;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    if (!residuals(xp, rp) || !residuals(xm, rm)) return false;
    J.col(j) = (rp - rm) / (2.0 * h);
  }
  return true;
}

}  // namespace flexteach::identification::detail
