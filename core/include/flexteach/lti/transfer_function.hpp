#pragma once
// Rational transfer functions G(s) = N(s)/D(s) and their partial fractions. s in rad/s, t in s.

#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/lti/polynomial.hpp"

namespace flexteach::lti {

struct TransferFunction {
  Polynomial num, den;

  [[nodiscard]] Complex evaluate(Complex s) const { return num.evaluate(s) / den.evaluate(s); }
  [[nodiscard]] double dcGain() const { return num.coefficient(0) / den.coefficient(0); }
  [[nodiscard]] bool isProper() const { return num.degree() <= den.degree(); }
  [[nodiscard]] Result<std::vector<Complex>> poles() const { return den.roots(); }
  [[nodiscard]] Result<std::vector<Complex>> zeros() const { return num.roots(); }
};

// One distinct pole p of multiplicity m with the coefficients of its terms:
//   f(t) ⊃ e^{p t} Σ_{i=0}^{m−1} coeffs[i] tⁱ / i!     (Laplace: Σ coeffs[i] / (s − p)^{i+1}).
struct PoleTerm {
  Complex pole;
  int multiplicity = 1;
  std::vector<Complex> coeffs;  // size multiplicity
};

// Partial fractions of a proper N/D: the inverse Laplace transform as a sum of PoleTerms (the
// direct term of a biproper N/D is returned separately as `direct`, an impulse of that weight).
// Poles are the roots of D (Polynomial::roots). A group of m roots is merged into one m-fold pole
// when all lie within max(cluster_tol, 10·ε^(1/m))·max(1, |mean|) of their mean (the second
// bound, used for m <= 4, is the scatter rounding gives a genuinely repeated root; beyond 4 only
// cluster_tol merges); the pole is the mean, exactly real for a group straddling the real axis.
// Coefficients are the Taylor coefficients at p of N(s)/(lead·Π(s − r_j)) over the other roots
// (shifted Horner and series products, no derivatives of D), so poles spanning many decades keep
// their accuracy; conjugate poles get exactly conjugate coefficients and real poles real ones.
// Accuracy: simple, well separated poles to ~1e-15 relative; an m-fold pole's coefficients to
// ~1e-13 relative (the mean of its cluster is accurate, the members only to ε^(1/m)); merging
// two distinct poles δ apart changes f(t) by O(δ·t).
// Errors: kInvalidArgument for non-finite coefficients, D = 0, deg N > deg D, cluster_tol < 0
// or non-finite; errors of roots() with context.
struct PartialFractions {
  double direct = 0.0;
  std::vector<PoleTerm> terms;
  // f(t) and its derivatives: derivative k >= 0 (any k; the impulse is excluded). 0 for t < 0,
  // NaN for k < 0 or t NaN. The real part of the sum of the terms (exactly real up to rounding).
  [[nodiscard]] double evaluate(double t, int derivative = 0) const;
};
Result<PartialFractions> partialFractions(const Polynomial& num, const Polynomial& den,
                                          double cluster_tol = 1e-6);

// The step response s(t) = L⁻¹[G(s)/s] = G(0) + Σ terms, for G with D(0) != 0 and proper; `modes`
// are the partial fractions of (G(s) − G(0))/s = ((N − G(0)·D)/s)/D, whose division by s is
// exact. `value(t, k)` is the k-th derivative for t >= 0 (k = 0, 1, 2, …; k >= 1 excludes the
// impulse at t = 0 of a biproper G; at t = 0 it is the right limit, e.g. s(0+) = G(∞) and, for
// relative degree 2, s″(0+) = lim_{s→∞} s²G(s)); 0 for t < 0. Accuracy as partialFractions; values
// near t = 0 of a high relative degree are sums of modal terms that cancel (belt drive: s″(0)
// of G_L comes out 2e-9 against modal terms of 1e3). Errors: kInvalidArgument when D(0) = 0, G is
// improper, or a coefficient is not finite.
struct StepResponse {
  double dc_gain = 0.0;
  PartialFractions modes;  // of G(s)/s without the 1/s term
  [[nodiscard]] double value(double t, int derivative = 0) const;
};
Result<StepResponse> stepResponse(const TransferFunction& g);

}  // namespace flexteach::lti
