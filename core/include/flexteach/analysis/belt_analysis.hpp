#pragma once
// Analysis of belt responses (docs/design.md §7): velocity spikes, residual vibration, settling.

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

}  // namespace flexteach::analysis
