#pragma once
// The flexible arm (docs/design.md §9): Euler–Bernoulli beam clamped to the hub, Kelvin–Voigt
// damping c, tip payload M_p with rotary inertia J_p; the hub angle θ is the input. With
// τ² = ρA l⁴/(EI) [s²], λ = β⁴ = −τ² s²/(1 + cs), μ = M_p/(ρAl), j = J_p/(ρAl³):
//
//   G_tip(s) = W_s(l,s)/(l Θ(s)) = N(β) / (β D(β)),
//   N = sin β + sinh β + j β³ (cos β − cosh β),
//   D = 1 + cos β cosh β − j β³ (cos β sinh β + cosh β sin β) + μ β (cos β sinh β − cosh β sin β)
//       + μ j β⁴ (1 − cos β cosh β).
//
// Evaluation: principal fourth root of λ, numerator and denominator divided by e^β e^|Im β|, so
// it never overflows (|s| up to 1e300); for |λ|(1 + μ + j) < 1e−3 the series
// G = 1 + e₁λ + e₂λ² + e₃λ³ + e₄λ⁴ (exact coefficients, e₁ = 11/120 + μ/3 + j/2). Accuracy: a
// few ulps times (1 + μ + j) relative, except near the poles (the natural frequencies).
// 1/G_tip = 1 + h₂ s² + O(s³), h₂ = τ² e₁ [s²].

#include <optional>
#include <vector>

#include "flexteach/arm/arm_project.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::arm {

using laplace::Complex;

// One vibration mode: undamped ω_n = β_n² / τ, ζ_n = c ω_n / 2, participation factor g_n in
// G_tip ≈ 1 − Σ g_n s² / (s² + c ω_n² s + ω_n²) (exact form for every c; Σ g_n → 1).
struct Mode {
  double beta = 0.0;           // root of D(β) = 0 (dimensionless)
  double omega = 0.0;          // rad/s, undamped natural frequency
  double zeta = 0.0;           // damping ratio c ω_n / 2
  double participation = 0.0;  // g_n (dimensionless)
  Complex pole;                // 1/s, the upper root of s² + c ω_n² s + ω_n² = 0
};

// One real zero pair of G_tip: N(g e^(jπ/4)) = 0, independent of M_p. For c = 0 the zeros are
// ±σ with σ = g²/τ; for c > 0 the roots of τ² s² − c g⁴ s − g⁴ = 0.
struct RealZero {
  double g = 0.0;         // dimensionless root
  double positive = 0.0;  // 1/s, right-half-plane zero σ₊ > 0 (a pole of 1/G_tip)
  double negative = 0.0;  // 1/s, left-half-plane zero σ₋ < 0
};

class BeamModel {
 public:
  // Errors: those of ArmParams::validate().
  static Result<BeamModel> make(const ArmParams& params);

  [[nodiscard]] Complex lambda(Complex s) const;                 // β⁴ = −τ²s²/(1 + cs)
  [[nodiscard]] Complex tipTransfer(Complex s) const;            // G_tip(s)
  [[nodiscard]] Complex tipTransferDerivative(Complex s) const;  // dG_tip/ds [s]
  // G_tip as a function of λ and its derivative dG/dλ (for real β: frequencies, modes).
  [[nodiscard]] Complex transferOfLambda(Complex lam) const;
  [[nodiscard]] Complex transferOfLambdaDerivative(Complex lam) const;
  // The truncated modal expansion 1 − Σ_{n<modes.size()} g_n s²/(s² + c ω_n² s + ω_n²).
  [[nodiscard]] Complex modalTransfer(Complex s, const std::vector<Mode>& modes) const;

  // The first n modes (n in [1, 200]), ascending. Accuracy: β_n to ~1e−14 relative.
  [[nodiscard]] std::vector<Mode> modes(int n) const;
  // The first n real zero pairs (n in [1, 400]), ascending g.
  [[nodiscard]] std::vector<RealZero> realZeros(int n) const;
  // With J_p > 0 (c = 0): the one undamped zero pair ±jω_z on the imaginary axis (rad/s).
  [[nodiscard]] std::optional<double> imaginaryZero() const;

  [[nodiscard]] double tau2() const { return tau2_; }  // s², ρAl⁴/(EI)
  [[nodiscard]] double mu() const { return mu_; }
  [[nodiscard]] double jp() const { return jp_; }
  [[nodiscard]] double c() const { return c_; }
  [[nodiscard]] double h2() const;  // s², 1/G_tip = 1 + h₂ s² + …
  // e_i of the series G = Σ e_i λ^i (i in [0, 4]) used for |λ|(1 + μ + J̄) < kSeriesLambda.
  [[nodiscard]] double seriesCoefficient(int i) const { return e_[i]; }
  static constexpr double kSeriesLambda = 1e-3;
  [[nodiscard]] const ArmParams& params() const { return params_; }

 private:
  ArmParams params_;
  double tau2_ = 1.0, mu_ = 0.0, jp_ = 0.0, c_ = 0.0;
  double e_[5] = {1, 0, 0, 0, 0};  // series of G in λ
};

}  // namespace flexteach::arm
