#pragma once
// A rational transform with an optional delay, F(s) = e^(−sτ) N(s)/D(s), as the CLI's `ilt`
// command takes it: coefficients highest power first.

#include <functional>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

struct RationalParams {
  std::vector<double> num;  // c_n … c_0, highest power first
  std::vector<double> den;  // d_m … d_0, highest power first
  double delay = 0.0;       // s, τ >= 0
  // Errors (kInvalidArgument, naming the field): empty or non-finite coefficients, a zero
  // denominator ("den must not be the zero polynomial"), a negative or non-finite delay, and an
  // improper function (degree of num >= degree of den: its inverse holds impulses).
  [[nodiscard]] Result<void> validate() const;
};

// The callable F(s) (Horner in complex arithmetic). Call validate() first.
Transform rationalTransform(const RationalParams& params);

// The largest real part of the poles of num/den (the roots of den, lti::Polynomial::roots) in
// 1/s; −HUGE_VAL when den is a constant. Call validate() first; errors of roots() with context.
Result<double> rightmostPoleRealPart(const RationalParams& params);

// Hosono's and Talbot's methods assume F analytic right of their contour (Hosono: Re s >= a/t,
// and at 3t for the discretisation estimate, i.e. a/(3t)). An unstable F (a pole with real part
// σ > 0) breaks that at large enough t, silently: e^(11t) at t = 1 came out 52,737 instead of
// 59,874 with an estimate of 5e-10. So the abscissa is shifted right of every pole: with
// c = max(0, σ), G(s) = F(s + c) has no pole right of the imaginary axis, g = e^(−ct)·f is
// inverted instead and f(t) = e^(ct)·g(t), the value and every error estimate multiplied by
// e^(ct) (exact: no approximation is added, the estimates stay those of the method on g).
struct RationalInversion {
  IltResult result;
  double shift = 0.0;  // c [1/s], 0 for a stable F
};
using Inverter = std::function<Result<IltResult>(const Transform&, const std::vector<double>&)>;
// `invert` is hosonoInvert or talbotInvert bound to their options. Errors: validate()'s, those
// of `invert`, and kInvalidArgument when f(t) or its estimate overflows a double (e^(ct) beyond
// 1e308, naming t and the pole's real part).
Result<RationalInversion> invertRational(const RationalParams& params, const std::vector<double>& t,
                                         const Inverter& invert);

}  // namespace flexteach::laplace
