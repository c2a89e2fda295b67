// Internal parts of identifyBelt: the checks of the measured data and the starting points.

#include <algorithm>
#include <cmath>
#include <string>

#include "fit_problem.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::identification::detail {

namespace {

tl::unexpected<Error> invalidData(std::string message) {
  return fail(ErrorCode::kInvalidArgument, std::move(message));
}

Result<void> checkSeries(std::string_view name, const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) {
    return invalidData(std::string(name) + " has " + std::to_string(v.size()) +
                       " samples but t has " + std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      return invalidData(std::string(name) + "[" + std::to_string(i) + "] must be finite, got " +
                         formatNumber(v[i]) + " (NaN or inf in the log)");
    }
  }
  return {};
}

double range(const Eigen::VectorXd& v) { return v.maxCoeff() - v.minCoeff(); }

}  // namespace

Result<void> checkData(const IdentifyData& d, const IdentifyParams& p) {
  if (auto r = requirePositive("data.T", d.T, "s"); !r) return r;
  if (d.u.size() < 2) {
    return invalidData("the input u needs at least 2 samples, got " + std::to_string(d.u.size()));
  }
  for (Eigen::Index k = 0; k < d.u.size(); ++k) {
    if (!std::isfinite(d.u[k])) {
      return invalidData("input u[" + std::to_string(k) + "] must be finite, got " +
                         formatNumber(d.u[k]));
    }
  }
  if (!d.motor && !d.load) {
    return invalidData(
        "the log has no motor and no load channel: give at least one measured position");
  }
  const Eigen::Index n = d.t.size();
  if (n < static_cast<Eigen::Index>(p.min_samples)) {
    return invalidData("the log is too short: " + std::to_string(n) + " samples, at least " +
                       std::to_string(p.min_samples) + " are needed");
  }
  if (auto r = checkSeries("time t", d.t, n); !r) return r;
  const double dt = (d.t[n - 1] - d.t[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i) {
    const double step = d.t[i] - d.t[i - 1];
    if (!(step > 0.0)) {
      return invalidData("time is not strictly increasing at sample " + std::to_string(i) + ": " +
                         formatNumber(d.t[i - 1]) + " s then " + formatNumber(d.t[i]) + " s");
    }
    if (std::abs(step - dt) > p.uniform_tolerance * dt) {
      return invalidData("time is not uniformly sampled at sample " + std::to_string(i) +
                         ": step " + formatNumber(step) + " s, mean dt " + formatNumber(dt) +
                         " s (allowed deviation " + formatNumber(p.uniform_tolerance * 100) +
                         " %)");
    }
  }
  if (d.motor) {
    if (auto r = checkSeries("motor", *d.motor, n); !r) return r;
  }
  if (d.load) {
    if (auto r = checkSeries("load", *d.load, n); !r) return r;
  }
  if (range(d.u) < p.min_excitation) {
    return invalidData("no excitation: the input u moves only " + formatNumber(range(d.u)) +
                       " rad (max − min), at least " + formatNumber(p.min_excitation) +
                       " rad are needed");
  }
  for (auto [name, v] : {std::pair{"motor", &d.motor}, std::pair{"load", &d.load}}) {
    if (*v && range(**v) < p.min_excitation) {
      return invalidData(std::string("no excitation: the measured ") + name +
                         " position moves only " + formatNumber(range(**v)) + " rad, at least " +
                         formatNumber(p.min_excitation) + " rad are needed");
    }
  }
  // The log must reach the end of the input's motion (the last sample where u changes).
  const double tol = 1e-9 * std::max(1.0, d.u.cwiseAbs().maxCoeff());
  Eigen::Index last = 0;
  for (Eigen::Index k = 1; k < d.u.size(); ++k) {
    if (std::abs(d.u[k] - d.u[k - 1]) > tol) last = k;
  }
  const double move_end = static_cast<double>(last) * d.T;
  const double covered = d.t[n - 1] - d.t[0];
  if (covered + p.max_offset_s < move_end) {
    return invalidData("the log is too short: it covers " + formatNumber(covered) +
                       " s but the input moves until " + formatNumber(move_end) +
                       " s; the log must cover the whole move");
  }
  return {};
}

// Starts of Levenberg–Marquardt: x = 0 (the project's values, the cross-correlation offset) and
// the best points of a scan over the belt stiffness K_L (factors 1/4 … 4: the belt frequency is
// the direction in which the least-squares surface has many local minima) × the offset (whole
// samples within ±max_offset_s), all from one simulation per stiffness.
std::vector<Eigen::VectorXd> startingPoints(FitProblem& problem, const IdentifyParams& params,
                                            const std::vector<ParamMap>& maps, double T) {
  const int p_count = problem.inputs();
  std::vector<Eigen::VectorXd> starts = {Eigen::VectorXd::Zero(p_count)};
  std::vector<double> offsets;
  if (params.fit_offset) {
    const double step = std::max(T, 2.0 * params.max_offset_s / 400.0);
    const auto half = static_cast<int>(std::floor(params.max_offset_s / step));
    for (int j = -half; j <= half; ++j) offsets.push_back(j * step);
    offsets.push_back(problem.offsetStart());
  } else {
    offsets.push_back(problem.offsetStart());
  }
  std::optional<std::size_t> k_index;
  for (std::size_t j = 0; j < params.free.size(); ++j) {
    if (params.free[j] == BeltParam::kK_L) k_index = j;
  }
  struct Point {
    double ssr;
    Eigen::VectorXd x;
  };
  std::vector<Point> scan;
  const int count = k_index ? 33 : 1;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(p_count);
    if (k_index) {
      const ParamMap& m = maps[*k_index];
      const double v = m.start * std::pow(4.0, i / 16.0 - 1.0);
      if (!(v > m.lower && v < m.upper)) continue;
      x[static_cast<Eigen::Index>(*k_index)] = m.theta(v);
    }
    const std::vector<double> ssr = problem.scanOffsets(x, offsets);
    if (ssr.empty()) return {};  // cancelled
    const auto at = std::min_element(ssr.begin(), ssr.end()) - ssr.begin();
    if (!std::isfinite(ssr[static_cast<std::size_t>(at)])) continue;
    if (params.fit_offset) {
      x[p_count - 1] = (offsets[static_cast<std::size_t>(at)] - problem.offsetStart()) / T;
    }
    scan.push_back({ssr[static_cast<std::size_t>(at)], x});
  }
  // The three best local minima along the stiffness.
  std::vector<Point> minima;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const bool left = i == 0 || scan[i].ssr <= scan[i - 1].ssr;
    const bool right = i + 1 == scan.size() || scan[i].ssr <= scan[i + 1].ssr;
    if (left && right) minima.push_back(scan[i]);
  }
  std::sort(minima.begin(), minima.end(), [](auto& a, auto& b) { return a.ssr < b.ssr; });
  for (std::size_t i = 0; i < minima.size() && i < 3; ++i) starts.push_back(minima[i].x);
  return starts;
}

}  // namespace flexteach::identification::detail
