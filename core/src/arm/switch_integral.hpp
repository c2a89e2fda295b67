#pragma once
// The imaginary-axis integrals of the residue expansion near a switch (residue_expansion.hpp,
// docs/design.md §9.4): for c = 0, Q(β) = 1/G_tip(jω) with β = √(τ_b ω) is real, and
//   I_p(x) = (1/π) PV∫₀^∞ (Q − T_p)/ω^p trig(ωx) dω
//          = (2τ_b^(p−1)/π) PV∫₀^∞ (Q − T_p) β^(1−2p) trig(κβ²) dβ,   κ = x/τ_b,
// p in {2, 3, 4}, trig = cos for even p, sin for odd p, T_p = 1 (p = 2, 3) or 1 − e₁β⁴ (p = 4:
// the Taylor part that the transform's causal polynomial carries). Gauss–Legendre (16 nodes) on
// panels of at most 3 rad of phase from 0 to B = max(B₀, 0.75/κ), past the stationary point
// β* = 1/(2κ); beyond B, Q's asymptotic form (relative error ~e^(−β)) split into
// e^(j(aβ + bκβ²)) parts, each integrated along the ray B + jδt on which it decays
// (δ = sign(a + 2bκB), |a + 2bκB| >= 0.5). The pole of Q at β_z (J_p > 0) is taken as a principal
// value (its pole part subtracted on a symmetric window). Near β = 0 the series of G in λ = β⁴
// (BeamModel::seriesCoefficient) removes the cancellation of Q − T_p.
// Accuracy: ~1e−13 absolute for P2's arms; `error` is the rounding bound of the sum (the
// cancellation in Q − T_p at each node) plus the asymptotic form's e^(−B₀) bound. Cost: ~300
// evaluations of G at x = 0, ~6τ_b/x for x > 0.

#include "flexteach/arm/beam_model.hpp"

namespace flexteach::arm {

class SwitchIntegral {
 public:
  struct Value {
    double value = 0.0;
    double error = 0.0;
  };
  // beta_z, pole_r: the real pole of Q (β_z, residue in β) for J_p > 0, else 0.
  SwitchIntegral(const BeamModel& model, double tau_b, double beta_z, double pole_r);
  [[nodiscard]] Value evaluate(int p, double x) const;

 private:
  const BeamModel& model_;
  double tau_b_, beta_z_, pole_r_, mu_, jp_, beta_series_, b0_;
  [[nodiscard]] double qMinusT(int p, double beta) const;
  // ∫_0^B by Gauss–Legendre panels (the principal value at β_z on four panels around it): the
  // sum and its rounding bound.
  [[nodiscard]] Value quadratureBelow(int p, double kappa, double B) const;
  // ∫_B^∞ from Q's asymptotic form, along rays into the complex plane.
  [[nodiscard]] Complex tailBeyond(int p, double kappa, double B) const;
};

}  // namespace flexteach::arm
