#include "fit_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::identification::detail {

namespace {

constexpr double kTimeStepTheta = 1e-5;  // central-difference step in θ (relative 1e-5)
constexpr double kStepOffset = 1e-4;     // … and in τ/T (samples)

// Cubic Hermite interpolation of a simulated position on the grid kT at time s (s < 0: rest).
double hermite(const Eigen::VectorXd& pos, const Eigen::VectorXd& vel, double T, double s) {
  if (!(s > 0.0)) return 0.0;
  const Eigen::Index n = pos.size();
  const double q = s / T;
  const auto k = static_cast<Eigen::Index>(std::floor(q));
  if (k >= n - 1) return pos[n - 1];  // beyond the (extended) input: held
  const double h = q - static_cast<double>(k);
  const double h2 = h * h, h3 = h2 * h;
  return (2 * h3 - 3 * h2 + 1) * pos[k] + (h3 - 2 * h2 + h) * T * vel[k] +
         (-2 * h3 + 3 * h2) * pos[k + 1] + (h3 - h2) * T * vel[k + 1];
}

}  // namespace

FitProblem::FitProblem(const IdentifyData& data, const IdentifyParams& params,
                       std::vector<ParamMap> maps, double offset_start)
    : data_(data),
      params_(params),
      maps_(std::move(maps)),
      fit_offset_(params.fit_offset),
      offset_start_(offset_start) {
  const Eigen::Index n = data.t.size();
  Eigen::Index rows = 0;
  if (data.motor) rows += n;
  if (data.load) rows += n;
  measured_.resize(rows);
  Eigen::Index at = 0;
  if (data.motor) measured_.segment(at, n) = *data.motor, at += n;
  if (data.load) measured_.segment(at, n) = *data.load;
  penalty_ = 1e3 * (1.0 + measured_.cwiseAbs().maxCoeff());
  // Cover the log's last time plus any offset the fit may reach, holding u's last value.
  const double span = data.t[n - 1] - data.t[0] + std::abs(offset_start) + params.max_offset_s;
  const auto needed = static_cast<Eigen::Index>(std::ceil(span / data.T)) + 4;
  u_ = data.u;
  if (needed > u_.size()) {
    const Eigen::Index old = u_.size();
    u_.conservativeResize(needed);
    u_.tail(needed - old).setConstant(data.u[old - 1]);
  }
}

belt::BeltParams FitProblem::paramsAt(const Eigen::VectorXd& x) const {
  belt::BeltParams b = params_.initial;
  for (std::size_t j = 0; j < maps_.size(); ++j) {
    setParam(b, params_.free[j], maps_[j].value(x[static_cast<Eigen::Index>(j)]));
  }
  return b;
}

// With the offset fitted, x's last entry is (τ − τ_start)/T so that it starts at 0.
double FitProblem::offsetAt(const Eigen::VectorXd& x) const {
  if (!fit_offset_) return offset_start_;
  return offset_start_ + x[x.size() - 1] * data_.T;
}

struct FitProblem::Sim {
  simulation::BeltResponse r;
};

std::optional<FitProblem::Sim> FitProblem::simulate(const Eigen::VectorXd& x) {
  ++evaluations_;
  if (params_.cancel && params_.cancel->load()) {
    cancelled_ = true;
    return std::nullopt;
  }
  auto m = belt::makeBeltModel(paramsAt(x));
  if (!m) return std::nullopt;
  auto r = simulation::simulateNumeric(*m, u_, data_.T);
  if (!r) return std::nullopt;
  return Sim{std::move(*r)};
}

void FitProblem::sample(const Sim& sim, double tau, Eigen::VectorXd& out) const {
  const Eigen::Index n = data_.t.size();
  out.resize(measured_.size());
  Eigen::Index at = 0;
  const double t0 = data_.t[0];
  if (data_.motor) {
    for (Eigen::Index i = 0; i < n; ++i) {
      out[at++] = hermite(sim.r.motor_pos, sim.r.motor_vel, data_.T, data_.t[i] - t0 - tau);
    }
  }
  if (data_.load) {
    for (Eigen::Index i = 0; i < n; ++i) {
      out[at++] = hermite(sim.r.load_pos, sim.r.load_vel, data_.T, data_.t[i] - t0 - tau);
    }
  }
}

std::optional<Eigen::VectorXd> FitProblem::model(const Eigen::VectorXd& x) {
  const double tau = offsetAt(x);
  if (!std::isfinite(tau)) return std::nullopt;
  auto sim = simulate(x);
  if (!sim) return std::nullopt;
  Eigen::VectorXd out;
  sample(*sim, tau, out);
  if (!out.allFinite()) return std::nullopt;
  return out;
}

std::vector<double> FitProblem::scanOffsets(const Eigen::VectorXd& x,
                                            const std::vector<double>& offsets) {
  auto sim = simulate(x);
  if (cancelled_) return {};
  std::vector<double> ssr(offsets.size(), std::numeric_limits<double>::infinity());
  if (!sim) return ssr;
  Eigen::VectorXd out;
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    sample(*sim, offsets[j], out);
    const double v = (measured_ - out).squaredNorm();
    if (std::isfinite(v)) ssr[j] = v;
  }
  return ssr;
}

bool FitProblem::residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
  auto m = model(x);
  if (cancelled_) return false;
  if (!m) {
    r.setConstant(measured_.size(), penalty_);
    return true;
  }
  r = measured_ - *m;
  return true;
}

bool FitProblem::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
  J.resize(measured_.size(), x.size());
  Eigen::VectorXd rp, rm;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const bool is_offset = fit_offset_ && j == x.size() - 1;
    const double h = is_offset ? kStepOffset : kTimeStepTheta;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    if (!residuals(xp, rp) || !residuals(xm, rm)) return false;
    J.col(j) = (rp - rm) / (2.0 * h);
  }
  return true;
}

}  // namespace flexteach::identification::detail
