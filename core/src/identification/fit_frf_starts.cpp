// fitFrf's starting points: the project's values and starts from the measured resonance and
// anti-resonance, each with the best delay of a scan (fit_frf.hpp, Method).

#include <cmath>
#include <complex>
#include <limits>
#include <optional>

#include "fit_frf_problem.hpp"

namespace flexteach::identification::detail {

namespace {

constexpr double kDelayScanStep = 0.25;  // samples

// The largest (sign = +1) or deepest (sign = −1) interior local extremum of v over the lines (in
// increasing order) above ω = above, refined by the parabola through its neighbours in ln ω.
std::optional<double> extremum(const Eigen::VectorXd& omega, const std::vector<Eigen::Index>& lines,
                               const Eigen::VectorXd& v, double sign, double above) {
  std::optional<std::size_t> best;
  for (std::size_t j = 1; j + 1 < lines.size(); ++j) {
    const double a = sign * v[lines[j - 1]], b = sign * v[lines[j]], c = sign * v[lines[j + 1]];
    if (!(omega[lines[j]] > above) || b < a || b < c) continue;
    if (!best || b > sign * v[lines[*best]]) best = j;
  }
  if (!best) return std::nullopt;
  const std::size_t j = *best;
  const double x0 = std::log(omega[lines[j - 1]]), x1 = std::log(omega[lines[j]]),
               x2 = std::log(omega[lines[j + 1]]);
  const double y0 = v[lines[j - 1]], y1 = v[lines[j]], y2 = v[lines[j + 1]];
  // Vertex of the parabola through (x_i, y_i).
  const double d1 = (y1 - y0) / (x1 - x0), d2 = (y2 - y1) / (x2 - x1);
  const double curv = (d2 - d1) / (x2 - x0);
  double x = x1;
  if (curv != 0.0) x = 0.5 * (x0 + x1) - d1 / (2.0 * curv);
  if (!(x > x0 && x < x2)) x = x1;
  return std::exp(x);
}

struct Modes {
  std::optional<double> wa, wr;  // rad/s
};

// ω_a and ω_r from the measured magnitudes, the motor and load relative to the rigid body
// Kp Kv/(J s² + Kv s + Kp Kv) of the project's total inertia J = J_M + J_L.
Modes estimateModes(const FrfPrepared& d, const belt::BeltParams& p0) {
  Modes m;
  const double kpkv = p0.Kp * p0.Kv, J = p0.J_M + p0.J_L;
  for (const FrfFitChannel& c : d.channels) {
    Eigen::VectorXd v(c.measured.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double w = d.omega[i];
      const std::complex<double> rigid = kpkv / std::complex<double>(kpkv - J * w * w, p0.Kv * w);
      v[i] = std::log(std::abs(c.measured[i]));
      if (c.channel != FrfChannel::kRatio) v[i] -= std::log(std::abs(rigid));
    }
    if (c.channel == FrfChannel::kMotor) {
      const auto wa = extremum(d.omega, c.lines, v, -1.0, 0.0);
      if (wa && !m.wa) m.wa = wa;
      const auto wr = extremum(d.omega, c.lines, v, 1.0, wa.value_or(0.0));
      if (wr && !m.wr) m.wr = wr;
    } else if (c.channel == FrfChannel::kLoad) {
      const auto wr = extremum(d.omega, c.lines, v, 1.0, 0.0);
      if (wr && !m.wr) m.wr = wr;
    } else {
      const auto wa = extremum(d.omega, c.lines, v, 1.0, 0.0);
      if (wa && !m.wa) m.wa = wa;
    }
  }
  return m;
}

// Candidates with K_L/J_L = ω_a² and K_L (1/J_M + 1/J_L) = ω_r², keeping one of J_L, J_M, K_L
// (and ζ_a) at the start's value.
std::vector<belt::BeltParams> candidates(const Modes& m, const belt::BeltParams& p0) {
  std::vector<belt::BeltParams> out;
  const double zeta_a = p0.D_L / (2.0 * std::sqrt(p0.K_L * p0.J_L));
  auto add = [&](double JM, double JL, double KL) {
    belt::BeltParams p = p0;
    p.J_M = JM;
    p.J_L = JL;
    p.K_L = KL;
    p.D_L = 2.0 * zeta_a * std::sqrt(KL * JL);
    if (p.validate()) out.push_back(p);
  };
  if (m.wa && m.wr && *m.wr > *m.wa) {
    const double a2 = *m.wa * *m.wa, b2 = *m.wr * *m.wr - a2;  // K/J_L, K/J_M
    add(p0.J_L * a2 / b2, p0.J_L, p0.J_L * a2);
    add(p0.J_M, p0.J_M * b2 / a2, p0.J_M * b2);
    add(p0.K_L / b2, p0.K_L / a2, p0.K_L);
  } else if (m.wa) {
    const double a2 = *m.wa * *m.wa;
    add(p0.J_M, p0.J_L, p0.J_L * a2);
    add(p0.J_M, p0.K_L / a2, p0.K_L);
  } else if (m.wr) {
    const double r2 = *m.wr * *m.wr, r02 = p0.K_L * (1.0 / p0.J_M + 1.0 / p0.J_L);
    add(p0.J_M, p0.J_L, r2 / (1.0 / p0.J_M + 1.0 / p0.J_L));
    add(p0.J_M * r02 / r2, p0.J_L * r02 / r2, p0.K_L);
  }
  return out;
}

}  // namespace

std::vector<Eigen::VectorXd> frfStartingPoints(FrfProblem& problem, const FrfPrepared& data,
                                               const FitFrfParams& params) {
  const int p_count = problem.inputs();
  const auto& maps = problem.maps();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p_count);
  const belt::BeltParams p0 = problem.paramsAt(zero);
  std::vector<Eigen::VectorXd> starts = {zero};
  for (const belt::BeltParams& c : candidates(estimateModes(data, p0), p0)) {
    Eigen::VectorXd x = zero;
    for (std::size_t j = 0; j < maps.size(); ++j) {
      const double v = getParam(c, params.free[j]);
      if (v > maps[j].lower && v < maps[j].upper) {
        x[static_cast<Eigen::Index>(j)] = maps[j].theta(v);
      }
    }
    starts.push_back(x);
  }
  if (!data.fit_delay) return starts;
  std::vector<double> delays = {problem.delayStart()};
  for (double k = 0.0; k <= params.max_delay_samples + 1e-9; k += kDelayScanStep) {
    delays.push_back(k * data.T);
  }
  Eigen::VectorXd r;
  for (Eigen::VectorXd& x : starts) {
    const auto resp = problem.response(problem.paramsAt(x));
    if (problem.cancelled()) return {};
    if (!resp) continue;
    double best = std::numeric_limits<double>::infinity();
    for (double tau : delays) {
      problem.residualsOf(*resp, tau, r);
      const double ssr = r.squaredNorm();
      if (ssr < best) {
        best = ssr;
        x[p_count - 1] = (tau - problem.delayStart()) / data.T;
      }
    }
  }
  return starts;
}

}  // namespace flexteach::identification::detail
