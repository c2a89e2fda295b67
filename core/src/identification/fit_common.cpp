// The parts shared by identifyBelt and fitFrf (fit_common.hpp), moved here unchanged from
// fit_problem.cpp and identify_belt.cpp.

#include "fit_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flexteach::identification::detail {

namespace {

constexpr double kBoundTolerance = 1e-4;  // relative distance to a bound that counts as "at"

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

}  // namespace

ParamMap ParamMap::make(double start, const ParamBounds& b) {
  ParamMap m;
  m.lower = b.lower;
  m.upper = b.upper;
  m.start = start;
  if (std::isfinite(b.upper)) {
    m.kind = Kind::kLogistic;
    // Start strictly inside so that θ is finite: at most 1e-3 of the range from a bound.
    const double s = std::clamp((start - b.lower) / (b.upper - b.lower), 1e-3, 1.0 - 1e-3);
    m.theta0 = std::log(s / (1.0 - s));
  } else if (b.lower > 0.0) {
    m.kind = Kind::kShiftedLog;
    m.start = std::max(start, b.lower * (1.0 + 1e-3));
  } else {
    m.kind = Kind::kLog;
  }
  return m;
}

double ParamMap::value(double theta) const {
  switch (kind) {
    case Kind::kLog:
      return start * std::exp(theta);
    case Kind::kShiftedLog:
      return lower + (start - lower) * std::exp(theta);
    case Kind::kLogistic:
      return lower + (upper - lower) * logistic(theta + theta0);
  }
  return start;
}

double ParamMap::derivative(double theta) const {
  switch (kind) {
    case Kind::kLog:
      return start * std::exp(theta);
    case Kind::kShiftedLog:
      return (start - lower) * std::exp(theta);
    case Kind::kLogistic: {
      const double s = logistic(theta + theta0);
      return (upper - lower) * s * (1.0 - s);
    }
  }
  return 0.0;
}

double ParamMap::theta(double v) const {
  switch (kind) {
    case Kind::kLog:
      return std::log(v / start);
    case Kind::kShiftedLog:
      return std::log((v - lower) / (start - lower));
    case Kind::kLogistic: {
      const double s = std::clamp((v - lower) / (upper - lower), 1e-12, 1.0 - 1e-12);
      return std::log(s / (1.0 - s)) - theta0;
    }
  }
  return 0.0;
}

bool ParamMap::atBound(double theta) const {
  switch (kind) {
    case Kind::kLog:
    case Kind::kShiftedLog:
      return std::exp(theta) < kBoundTolerance;
    case Kind::kLogistic: {
      const double s = logistic(theta + theta0);
      return s < kBoundTolerance || 1.0 - s < kBoundTolerance;
    }
  }
  return false;
}

ParamBounds boundsOf(BeltParam p, const std::vector<std::pair<BeltParam, ParamBounds>>& bounds) {
  ParamBounds b;
  for (const auto& [q, qb] : bounds) {
    if (q == p) b = qb;
  }
  return b;
}

std::vector<ParamMap> makeParamMaps(const belt::BeltParams& initial,
                                    const std::vector<BeltParam>& free,
                                    const std::vector<std::pair<BeltParam, ParamBounds>>& bounds) {
  std::vector<ParamMap> maps;
  for (BeltParam p : free) {
    const ParamBounds b = boundsOf(p, bounds);
    double start = getParam(initial, p);
    if (start <= b.lower) {
      start = p == BeltParam::kD_L ? std::max(b.lower, 2e-3 * std::sqrt(initial.K_L * initial.J_L))
                                   : start;
    }
    maps.push_back(ParamMap::make(start, b));
  }
  return maps;
}

double tQuantile975(double nu) {
  const double z = 1.959963984540054;
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * nu) + (5 * z5 + 16 * z3 + 3 * z) / (96 * nu * nu);
}

std::string_view stopReason(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall:
      return "relative reduction of the sum of squares below ftol";
    case RelativeErrorTooSmall:
      return "relative step below xtol";
    case RelativeErrorAndReductionTooSmall:
      return "relative step and reduction below tolerance";
    case CosinusTooSmall:
      return "residual orthogonal to the Jacobian (gradient ~ 0)";
    case TooManyFunctionEvaluation:
      return "too many evaluations";
    case FtolTooSmall:
    case XtolTooSmall:
    case GtolTooSmall:
      return "no further reduction possible at machine precision";
    default:
      return "stopped";
  }
}

JacobianSvd analyseJacobian(const Eigen::MatrixXd& Ja) {
  const Eigen::Index m = Ja.cols();
  JacobianSvd out;
  out.norms = Ja.colwise().norm().transpose();
  Eigen::MatrixXd Jn = Ja;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (out.norms[j] > 0.0) Jn.col(j) /= out.norms[j];
  }
  out.svd.compute(Jn, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = out.svd.singularValues();
  out.smax = s[0];
  out.smin = s[m - 1];
  out.condition_number =
      out.smin > 0.0 ? out.smax / out.smin : std::numeric_limits<double>::infinity();
  return out;
}

std::string nullDirectionNames(const JacobianSvd& j, const std::vector<std::string>& names) {
  const Eigen::Index m = j.norms.size();
  const Eigen::VectorXd v = j.svd.matrixV().col(m - 1);
  std::vector<std::pair<double, std::string>> parts;
  for (Eigen::Index k = 0; k < m; ++k) {
    if (std::abs(v[k]) >= 0.25)
      parts.emplace_back(std::abs(v[k]), names[static_cast<std::size_t>(k)]);
  }
  std::sort(parts.begin(), parts.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::string list;
  for (auto& [w, name] : parts) list += (list.empty() ? "" : ", ") + name;
  return list;
}

Eigen::MatrixXd covarianceOf(const JacobianSvd& j, double sigma) {
  const Eigen::Index m = j.norms.size();
  const Eigen::VectorXd& s = j.svd.singularValues();
  const Eigen::MatrixXd V = j.svd.matrixV();
  Eigen::MatrixXd cov = V * s.array().square().inverse().matrix().asDiagonal() * V.transpose();
  for (Eigen::Index a = 0; a < m; ++a) {
    for (Eigen::Index b = 0; b < m; ++b) {
      cov(a, b) *= sigma * sigma / (j.norms[a] * j.norms[b]);
    }
  }
  return cov;
}

Eigen::MatrixXd correlationOf(const Eigen::MatrixXd& cov) {
  const Eigen::Index m = cov.rows();
  Eigen::MatrixXd out = Eigen::MatrixXd::Identity(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      const double d = std::sqrt(cov(i, i) * cov(j, j));
      out(i, j) = i == j ? 1.0 : (d > 0 ? cov(i, j) / d : 0.0);
    }
  }
  return out;
}

}  // namespace flexteach::identification::detail
