#pragma once
// The per-switch basis functions of the hub angle (docs/design.md §9.4), for c = 0:
//   ψ_m(τ) = L⁻¹{1/(s^m G_tip(s))}(τ), m = 2 … 4, region of convergence 0 < Re s < σ₁,
// so that a target W = Σ_j c_j e^(−s t_j)/s^j gives θ = Σ_j c_j ψ_j(t − t_j), θ̇ = Σ c_j ψ_{j−1}.
// With C_n = 1/(σ_n³ G′(σ_n)) over the real zero pairs ±σ_n and S_k(x) = Σ_n σ_n^k C_n e^(−σ_n x):
//   ψ_4 = H(τ) P₄(τ) − S₋₁(|τ|),      ψ_3 = H(τ) P₃(τ) + sgn(τ) S₀(|τ|),
//   ψ_2 = H(τ) P₂(τ) − S₁(|τ|),
// P₃ = τ²/2 + h₂ + 2A cos ω_z τ, P₄ = ∫P₃, P₂ = P₃′ (A, ω_z: the imaginary zero pair, J_p > 0).
// The series converges for x > 0 but its terms first grow like e^(u_n − 2u_n² x/τ_b) (u_n =
// g_n/√2): it is used where its rounding bound 8ε Σ|terms| and its tail bound are small.
// Closer to the switch S_k(x) comes from the imaginary-axis integral of Q = 1/G_tip(jω) (real
// for c = 0; principal value at the pole ω_z), e.g. S₁(x) = −Aω_z sin ω_z x +
// (1/π) PV∫₀^∞ (Q − 1)/ω² cos ωx dω, in β = √(τ_b ω) by Gauss–Legendre up to beyond the
// stationary point and along rotated rays beyond it with Q's asymptotic form (exact to e^(−β)).
// At x = 0 exactly: S₀(0+) = −P₃(0)/2 (the odd part vanishes).
// Accuracy: series ≤ tail bound + rounding bound (both returned); the integral ~1e−13 absolute
// (its rounding and quadrature estimates are returned; measured against the series at 100
// digits, tests). For 0 < x < kMinFourierX the value at x = 0 is returned with the bound
// 2|x|(|ψ_{m−1}(0)| + 1) (m >= 3) or 10√(|x| τ_b)(1 + μ + J̄) (m = 2, a heuristic: ψ₁ is
// unbounded there); such samples are rare (a switch within 10 µs of a sample, off the grid).

#include <vector>

#include <Eigen/Core>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/arm/tip_trajectory.hpp"
#include "flexteach/common/error.hpp"

namespace flexteach::arm {

inline constexpr double kMinFourierX = 1e-5;  // s, below: the value at the switch (see above)

// One evaluation: the value, its error bound, the series terms used (0: the integral).
struct BasisValue {
  double value = 0.0;
  double error = 0.0;  // tail + rounding (series) or quadrature + rounding (integral)
  int terms = 0;       // zero pairs summed; 0 when the integral was used
  double tail = 0.0;   // the series' tail bound (0 for the integral)
};

class ResidueExpansion {
 public:
  // Errors: kUnsupported for c > 0 (the real zeros accumulate at −1/c, the series diverges and
  // the inverse is ill-posed: use Hosono's FT, hub_inversion.hpp).
  static Result<ResidueExpansion> make(const BeamModel& model);

  // ψ_m(τ), m in [2, 4]; `series_tolerance`: the series is used when its tail + rounding bound
  // is below it, the integral otherwise.
  [[nodiscard]] BasisValue basis(int m, double tau, double series_tolerance = 1e-12) const;
  // S_k(x), k in [−1, 1], x > 0, by the series alone (no fallback; error may be large).
  [[nodiscard]] BasisValue series(int k, double x) const;
  // S_k(x), k in [−1, 1], x >= 0, by the imaginary-axis integral alone.
  [[nodiscard]] BasisValue integral(int k, double x) const;
  // The causal part P_m(τ) (polynomial and the imaginary zero pair), m in [1, 4].
  [[nodiscard]] double causal(int m, double tau) const;

  [[nodiscard]] int zeroCount() const { return static_cast<int>(sigma_.size()); }
  [[nodiscard]] double tauBeam() const { return tau_b_; }

 private:
  BeamModel model_;
  std::vector<double> sigma_, log_c_, sign_c_;  // σ_n [1/s], ln|C_n|, sign C_n
  double tau_b_ = 1.0, h2_ = 0.0, mu_ = 0.0, jp_ = 0.0;
  double pair_a_ = 0.0, omega_z_ = 0.0, beta_z_ = 0.0, pole_r_ = 0.0;  // J_p > 0
  double s1_zero_ = 0.0, s1_zero_err_ = 0.0, sm1_zero_ = 0.0, sm1_zero_err_ = 0.0;
};

// The fast path of the hub inversion: θ(t) = Σ_j [Δa_j ψ₃ + Δj_j ψ₄](t − t_j), θ̇ with ψ₂, ψ₃.
struct FastHubOptions {
  double series_tolerance = 1e-12;  // per basis value (ψ units), see basis()
  bool velocity = true;
  int velocity_every = 1;  // θ̇ only at t[i] with i % velocity_every == 0 (others 0), >= 1
};

struct FastHub {
  Eigen::VectorXd theta, velocity;                 // rad, rad/s
  Eigen::VectorXd error_estimate, velocity_error;  // rad, rad/s: Σ_j |c_j|·error_j
  std::vector<char> near_switch;  // 1 where a switch term needed the integral (or x → 0)
  int series_samples = 0, switch_samples = 0;
  int max_terms = 0;                // the longest series used
  double max_tail = 0.0;            // the largest tail bound used (ψ units)
  double max_error_estimate = 0.0;  // rad
  double max_velocity_error = 0.0;  // rad/s
};

// t: s, each finite. Errors: kInvalidArgument (a non-finite t or switch, velocity_every < 1).
Result<FastHub> fastHubAngle(const ResidueExpansion& expansion, const TipTrajectory& tip,
                             const std::vector<double>& t, const FastHubOptions& options = {});

}  // namespace flexteach::arm
