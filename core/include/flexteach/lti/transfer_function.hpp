#pragma once
// Rational transfer functions G(s) = N(s)/D(s) and their partial fractions.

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

// Partial fractions of a strictly proper N/D: the inverse Laplace transform as a sum of PoleTerms
// (the direct term of a biproper N/D is returned separately as `direct`, an impulse).
// Poles closer than `cluster_tol`·max(1,|p|) are merged into one repeated pole.
struct PartialFractions {
  double direct = 0.0;
  std::vector<PoleTerm> terms;
  // f(t) and its first `derivative` derivatives for t >= 0 (excluding the impulse).
  [[nodiscard]] double evaluate(double t, int derivative = 0) const;
};
Result<PartialFractions> partialFractions(const Polynomial& num, const Polynomial& den,
                                          double cluster_tol = 1e-6);

// The step response s(t) = L⁻¹[G(s)/s] = G(0) + Σ terms, for G with D(0) != 0 and proper.
// `value(t, k)` is the k-th derivative (k = 0, 1, 2; k >= 1 excludes the impulse at t = 0 of a
// biproper G). Errors: kInvalidArgument when D(0) = 0 or G is improper.
struct StepResponse {
  double dc_gain = 0.0;
  PartialFractions modes;  // of G(s)/s without the 1/s term
  [[nodiscard]] double value(double t, int derivative = 0) const;
};
Result<StepResponse> stepResponse(const TransferFunction& g);

}  // namespace flexteach::lti
