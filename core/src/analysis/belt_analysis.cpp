#include "flexteach/analysis/belt_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::analysis {

double predictedSpikePeak(const belt::BeltParams& p, double gamma, double delta_a) {
  return (p.J_L / p.K_L) * delta_a * gamma * 27.0 * std::exp(-3.0) / 6.0;
}

std::vector<Spike> findSpikes(const Eigen::VectorXd& t, const Eigen::VectorXd& dev,
                              const std::vector<trajectory::Switch>& switches, double window,
                              const Eigen::VectorXd* ideal_dev) {
  std::vector<Spike> out;
  if (t.size() == 0) return out;
  // Clusters of switches closer than the window.
  std::vector<std::pair<std::size_t, std::size_t>> clusters;  // [first, last] indices
  for (std::size_t i = 0; i < switches.size(); ++i) {
    if (!clusters.empty() && switches[i].t - switches[clusters.back().second].t < window) {
      clusters.back().second = i;
    } else {
      clusters.emplace_back(i, i);
    }
  }
  const double t_end = t[t.size() - 1];
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const auto [first, last] = clusters[c];
    Spike s;
    s.switch_time = switches[first].t;
    s.last_switch_time = switches[last].t;
    s.switch_count = static_cast<int>(last - first + 1);
    for (std::size_t i = first; i <= last; ++i) s.delta_a += switches[i].delta_a;
    double stop = s.last_switch_time + window;
    if (c + 1 < clusters.size()) stop = std::min(stop, switches[clusters[c + 1].first].t);
    stop = std::min(stop, t_end + 0.5 * (t.size() > 1 ? t[1] - t[0] : 0.0));
    // Samples in [switch_time, stop).
    const auto* begin = std::lower_bound(t.data(), t.data() + t.size(), s.switch_time);
    const auto* end = std::lower_bound(t.data(), t.data() + t.size(), stop);
    if (begin >= end) continue;
    s.max = -std::numeric_limits<double>::infinity();
    s.min = std::numeric_limits<double>::infinity();
    for (const double* it = begin; it < end; ++it) {
      const Eigen::Index k = it - t.data();
      if (dev[k] > s.max) {
        s.max = dev[k];
        s.t_max = t[k];
      }
      if (dev[k] < s.min) {
        s.min = dev[k];
        s.t_min = t[k];
      }
    }
    const bool max_wins = std::abs(s.max) >= std::abs(s.min);
    s.peak = max_wins ? s.max : s.min;
    s.t_peak = max_wins ? s.t_max : s.t_min;
    s.peak_to_peak = s.max - s.min;
    if (ideal_dev) {
      double best = 0.0;
      for (const double* it = begin; it < end; ++it) {
        const double v = (*ideal_dev)[it - t.data()];
        if (std::abs(v) > std::abs(best)) best = v;
      }
      s.predicted_peak = best;
    }
    out.push_back(s);
  }
  return out;
}

ResidualProjector ResidualProjector::make(const belt::BeltModel& model) {
  ResidualProjector out;
  if (!model.has_belt_mode) return out;
  // The eigendecomposition depends on A and the belt pole only: the last projector made on this
  // thread is reused when they are the same bit for bit.
  const Eigen::MatrixXd& A = model.physical.A;
  std::vector<double> key{model.belt_pole.real(), model.belt_pole.imag()};
  key.insert(key.end(), A.data(), A.data() + A.size());
  thread_local std::vector<double> last_key;
  thread_local std::optional<ResidualProjector> last;
  if (last && key.size() == last_key.size() &&
      std::memcmp(key.data(), last_key.data(), key.size() * sizeof(double)) == 0) {
    return *last;
  }
  struct Remember {  // on every return below
    std::optional<ResidualProjector>& slot;
    std::vector<double>& slot_key;
    std::vector<double>& k;
    const ResidualProjector& value;
    ~Remember() {
      slot = value;
      slot_key = std::move(k);
    }
  } remember{last, last_key, key, out};
  out.has_mode_ = true;
  Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(model.physical.A);
  if (es.info() != Eigen::Success) {
    out.failed_ = true;
    return out;
  }
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::MatrixXcd W = V.inverse();  // rows: left eigenvectors with wᵀv = 1
  Eigen::Index j = 0;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const double d = std::abs(es.eigenvalues()[i] - model.belt_pole);
    if (d < best) {
      best = d;
      j = i;
    }
  }
  for (Eigen::Index i = 0; i < 4; ++i) out.w_[i] = W(j, i);
  out.v_L_ = V(2, j);  // c_L selects θ_L (index 2)
  return out;
}

double ResidualProjector::envelope(const Eigen::Vector4d& x_minus_eq) const {
  if (!has_mode_) return 0.0;
  if (failed_) return std::numeric_limits<double>::quiet_NaN();
  // wᵀ(x − x_eq) without conjugation (Eigen's dot() would conjugate).
  std::complex<double> proj(0);
  for (Eigen::Index i = 0; i < 4; ++i) proj += w_[i] * x_minus_eq[i];
  return 2.0 * std::abs(v_L_ * proj);
}

double residualEnvelope(const belt::BeltModel& model, const Eigen::Vector4d& x_minus_eq) {
  return ResidualProjector::make(model).envelope(x_minus_eq);
}

Eigen::Index holdIndex(const Eigen::VectorXd& u, double D) {
  const Eigen::Index n = u.size();
  if (n == 0) return 0;
  const double tol = 1e-9 * std::max(1.0, std::abs(D));
  const double last = u[n - 1];
  Eigen::Index k = n - 1;
  while (k > 0 && std::abs(u[k - 1] - last) <= tol) --k;
  return k;
}

Result<HeldLoadError> heldLoadError(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                    double T, double D, double horizon) {
  const Eigen::Index n = u.size();
  const auto extra = static_cast<Eigen::Index>(std::ceil(horizon / T));
  Eigen::VectorXd u_ext(n + extra);
  u_ext << u, Eigen::VectorXd::Constant(extra, u[n - 1]);
  auto ext = simulation::simulateNumeric(model, u_ext, T);
  if (!ext) return fail(ext.error());
  HeldLoadError out;
  out.t = Eigen::VectorXd::LinSpaced(n + extra, 0.0, T * static_cast<double>(n + extra - 1));
  out.error = ext->load_pos.array() - D;
  return out;
}

std::vector<SettlingTime> settlingTimes(const Eigen::VectorXd& t, const Eigen::VectorXd& error,
                                        const std::vector<double>& tolerances) {
  std::vector<SettlingTime> out;
  const Eigen::Index n = error.size();
  for (double tol : tolerances) {
    SettlingTime s{tol, std::nullopt};
    if (n > 0 && std::abs(error[n - 1]) <= tol) {
      Eigen::Index k = n - 1;
      while (k > 0 && std::abs(error[k - 1]) <= tol) --k;
      s.time = t[k];
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace flexteach::analysis
