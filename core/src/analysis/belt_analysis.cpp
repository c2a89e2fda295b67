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

std::vector<std::pair<std::size_t, std::size_t>> SpikeTracker::clusters(
    const std::vector<trajectory::Switch>& switches, double window) {
  std::vector<std::pair<std::size_t, std::size_t>> out;  // [first, last] indices
  for (std::size_t i = 0; i < switches.size(); ++i) {
    if (!out.empty() && switches[i].t - switches[out.back().second].t < window) {
      out.back().second = i;
    } else {
      out.emplace_back(i, i);
    }
  }
  return out;
}

double SpikeTracker::stopOf(const std::vector<trajectory::Switch>& switches,
                            const std::vector<std::pair<std::size_t, std::size_t>>& c,
                            std::size_t i, double window, double t_end, double dt) {
  double stop = switches[c[i].second].t + window;
  if (i + 1 < c.size()) stop = std::min(stop, switches[c[i + 1].first].t);
  return std::min(stop, t_end + 0.5 * dt);
}

void SpikeTracker::init(const std::vector<trajectory::Switch>& switches, double window,
                        double /*t_end*/, double /*dt*/,
                        const std::vector<std::pair<Eigen::Index, Eigen::Index>>& ranges) {
  const auto c = clusters(switches, window);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto [first, last] = c[i];
    const auto [begin, end] = ranges[i];
    if (begin >= end) continue;
    Window w;
    Spike& s = w.spike;
    s.switch_time = switches[first].t;
    s.last_switch_time = switches[last].t;
    s.switch_count = static_cast<int>(last - first + 1);
    for (std::size_t j = first; j <= last; ++j) s.delta_a += switches[j].delta_a;
    s.max = -std::numeric_limits<double>::infinity();
    s.min = std::numeric_limits<double>::infinity();
    w.begin = begin;
    w.end = end;
    windows_.push_back(w);
  }
}

std::vector<Spike> SpikeTracker::result() const {
  std::vector<Spike> out;
  for (const Window& w : windows_) {
    Spike s = w.spike;
    const bool max_wins = std::abs(s.max) >= std::abs(s.min);
    s.peak = max_wins ? s.max : s.min;
    s.t_peak = max_wins ? s.t_max : s.t_min;
    s.peak_to_peak = s.max - s.min;
    if (with_ideal_) s.predicted_peak = w.best;
    out.push_back(s);
  }
  return out;
}

std::vector<Spike> findSpikes(const Eigen::VectorXd& t, const Eigen::VectorXd& dev,
                              const std::vector<trajectory::Switch>& switches, double window,
                              const Eigen::VectorXd* ideal_dev) {
  if (t.size() == 0) return {};
  const Eigen::Index n = t.size();
  const double* const t0 = t.data();
  SpikeTracker tracker(
      switches, window, t[n - 1], n > 1 ? t[1] - t[0] : 0.0, ideal_dev != nullptr,
      [&](double x) { return static_cast<Eigen::Index>(std::lower_bound(t0, t0 + n, x) - t0); });
  tracker.add(
      0, n, [&](Eigen::Index k) { return t[k]; }, dev.data(),
      ideal_dev ? ideal_dev->data() : nullptr);
  return tracker.result();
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

HoldTracker::HoldTracker(double u_last, double D, Eigen::Index n)
    : last_(u_last), tol_(1e-9 * std::max(1.0, std::abs(D))), n_(n) {}

Eigen::Index holdIndex(const Eigen::VectorXd& u, double D) {
  const Eigen::Index n = u.size();
  if (n == 0) return 0;
  HoldTracker hold(u[n - 1], D, n);
  for (Eigen::Index k = 0; k < n; ++k) hold.add(k, u[k]);
  return hold.index();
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

SettlingTracker::SettlingTracker(const std::vector<double>& tolerances)
    : tol_(tolerances), last_exceed_(tolerances.size(), -1) {}

std::vector<SettlingTime> settlingTimes(const Eigen::VectorXd& t, const Eigen::VectorXd& error,
                                        const std::vector<double>& tolerances) {
  SettlingTracker tracker(tolerances);
  const Eigen::Index n = error.size();
  for (Eigen::Index k = 0; k < n; ++k) tracker.add(k, error[k]);
  return tracker.result(n, [&](Eigen::Index k) { return t[k]; });
}

}  // namespace flexteach::analysis
