#pragma once
// Analysis of belt responses (docs/design.md §7): velocity spikes, residual vibration, settling.

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::analysis {

// Spikes of dev = θ̇_M − θ̇_L (rad/s) on samples t (s): for every switch (clusters of switches
// closer than `window` s merged) the signed peak in [first, min(last + window, next cluster)).
// `ideal_dev` (optional, same samples) is the closed-form dev of the ideally compensated load;
// its signed peak in the same window becomes `predicted_peak`.
std::vector<Spike> findSpikes(const Eigen::VectorXd& t, const Eigen::VectorXd& dev,
                              const std::vector<trajectory::Switch>& switches, double window,
                              const Eigen::VectorXd* ideal_dev = nullptr);

// Peak of the jerk term of an isolated acceleration jump ΔA (rad/s²) when the load follows
// H·r exactly: (J_L/K_L) H·r⃛ = (J_L/K_L) ΔA γ⁴t³e^{−γt}/6 peaks at t = 3/γ with
// (J_L/K_L) ΔA γ 27 e⁻³/6 (rad/s). The full ideal dev adds (D_L/K_L) H·r̈, a sustained offset
// of (D_L/K_L)·A during an acceleration phase; idealSpikeDeviation() gives both exactly.
double predictedSpikePeak(const belt::BeltParams& params, double gamma, double delta_a);

// Envelope (rad) of the load's free belt-mode vibration for the state x − x_eq:
// 2 |c_L v wᵀ (x − x_eq)| with v, w the right/left eigenvectors of the belt pole (wᵀv = 1).
// 0 when the model has no oscillatory belt mode.
double residualEnvelope(const belt::BeltModel& model, const Eigen::Vector4d& x_minus_eq);

// residualEnvelope for many states of one model: the eigendecomposition (the cost of a call,
// ~µs) done once by make(), then envelope(x) gives the same value as residualEnvelope(model, x)
// bit for bit.
class ResidualProjector {
 public:
  static ResidualProjector make(const belt::BeltModel& model);
  [[nodiscard]] double envelope(const Eigen::Vector4d& x_minus_eq) const;

 private:
  bool has_mode_ = false, failed_ = false;
  Eigen::Vector4cd w_;           // the belt pole's left eigenvector (row j of V⁻¹)
  std::complex<double> v_L_{0};  // c_L v: the load's component of its right eigenvector
};

// First sample index after which |u_k − u_last| <= 1e-9·max(1, |D|) for all later k.
Eigen::Index holdIndex(const Eigen::VectorXd& u, double D);

// The load's error θ_L − D when the taught data u (rad, at period T) is held at its last value
// for `horizon` s more: samples t (s) and error (rad) of the extended run (simulateNumeric from
// rest, so the first u.size() samples repeat the run's own). For settling checks of a run too
// short to tell. Errors: those of simulateNumeric.
struct HeldLoadError {
  Eigen::VectorXd t, error;
};
Result<HeldLoadError> heldLoadError(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                    double T, double D, double horizon);

// Settling time to each tolerance: the last time |e| exceeds it (then the time of the next
// sample); empty when |e| still exceeds it at the last sample (not settled in the horizon).
std::vector<SettlingTime> settlingTimes(const Eigen::VectorXd& t, const Eigen::VectorXd& error,
                                        const std::vector<double>& tolerances);

// The streaming forms of holdIndex, settlingTimes and findSpikes, fed one sample at a time in
// order k = 0 … n−1, for runs whose series are not stored (runBelt without series); the
// functions above run on them, so the results are the same bit for bit.
class HoldTracker {
 public:
  // u_last: u_{n−1}; D the target (rad).
  HoldTracker(double u_last, double D, Eigen::Index n);
  // Returns true when k is the hold index as far as known now (keep the state at k: it is the
  // state at holdIndex unless a later sample moves it).
  bool add(Eigen::Index k, double u_k) {
    const bool at = k == index_;
    if (k + 1 < n_ && !(std::abs(u_k - last_) <= tol_)) index_ = k + 1;
    return at;
  }
  [[nodiscard]] Eigen::Index index() const { return index_; }

 private:
  double last_, tol_;
  Eigen::Index n_, index_ = 0;
};

class SettlingTracker {
 public:
  explicit SettlingTracker(const std::vector<double>& tolerances);
  void add(Eigen::Index k, double error) {
    for (std::size_t i = 0; i < tol_.size(); ++i) {
      if (!(std::abs(error) <= tol_[i])) last_exceed_[i] = k;
    }
  }
  // The samples' times as a function of the index; n the sample count.
  template <typename TimeOf>
  [[nodiscard]] std::vector<SettlingTime> result(Eigen::Index n, TimeOf time_of) const {
    std::vector<SettlingTime> out;
    for (std::size_t i = 0; i < tol_.size(); ++i) {
      SettlingTime s{tol_[i], std::nullopt};
      if (n > 0 && last_exceed_[i] != n - 1) s.time = time_of(last_exceed_[i] + 1);
      out.push_back(s);
    }
    return out;
  }

 private:
  std::vector<double> tol_;
  std::vector<Eigen::Index> last_exceed_;  // −1: none
};

class SpikeTracker {
 public:
  // `first_at_or_after(t)`: the first sample index whose time is >= t (n if none); t_end the
  // last sample's time, dt the sample spacing (t_1 − t_0, 0 for one sample).
  template <typename FirstAtOrAfter>
  SpikeTracker(const std::vector<trajectory::Switch>& switches, double window, double t_end,
               double dt, bool with_ideal, FirstAtOrAfter first_at_or_after);
  // Samples [k0, k1) at times time_of(k), dev and ideal_dev (may be null) indexed k − k0.
  template <typename TimeOf>
  void add(Eigen::Index k0, Eigen::Index k1, TimeOf time_of, const double* dev,
           const double* ideal_dev);
  [[nodiscard]] std::vector<Spike> result() const;

 private:
  struct Window {
    Spike spike;
    Eigen::Index begin = 0, end = 0;  // samples [begin, end)
    double best = 0.0;                // the ideal dev's signed peak so far
  };
  std::vector<Window> windows_;
  std::size_t active_ = 0;
  bool with_ideal_ = false;
  void init(const std::vector<trajectory::Switch>& switches, double window, double t_end, double dt,
            const std::vector<std::pair<Eigen::Index, Eigen::Index>>& ranges);
  static std::vector<std::pair<std::size_t, std::size_t>> clusters(
      const std::vector<trajectory::Switch>& switches, double window);
  static double stopOf(const std::vector<trajectory::Switch>& switches,
                       const std::vector<std::pair<std::size_t, std::size_t>>& c, std::size_t i,
                       double window, double t_end, double dt);
};

template <typename FirstAtOrAfter>
SpikeTracker::SpikeTracker(const std::vector<trajectory::Switch>& switches, double window,
                           double t_end, double dt, bool with_ideal,
                           FirstAtOrAfter first_at_or_after)
    : with_ideal_(with_ideal) {
  const auto c = clusters(switches, window);
  std::vector<std::pair<Eigen::Index, Eigen::Index>> ranges;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ranges.emplace_back(first_at_or_after(switches[c[i].first].t),
                        first_at_or_after(stopOf(switches, c, i, window, t_end, dt)));
  }
  init(switches, window, t_end, dt, ranges);
}

template <typename TimeOf>
void SpikeTracker::add(Eigen::Index k0, Eigen::Index k1, TimeOf time_of, const double* dev,
                       const double* ideal_dev) {
  while (active_ < windows_.size() && windows_[active_].end <= k0) ++active_;
  for (std::size_t w = active_; w < windows_.size() && windows_[w].begin < k1; ++w) {
    Window& win = windows_[w];
    Spike& s = win.spike;
    const Eigen::Index lo = std::max(win.begin, k0), hi = std::min(win.end, k1);
    for (Eigen::Index k = lo; k < hi; ++k) {
      const double d = dev[k - k0];
      if (d > s.max) {
        s.max = d;
        s.t_max = time_of(k);
      }
      if (d < s.min) {
        s.min = d;
        s.t_min = time_of(k);
      }
    }
    if (with_ideal_ && ideal_dev) {
      for (Eigen::Index k = lo; k < hi; ++k) {
        const double v = ideal_dev[k - k0];
        if (std::abs(v) > std::abs(win.best)) win.best = v;
      }
    }
  }
}

}  // namespace flexteach::analysis
