#include "flexteach/laplace/rational.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/lti/polynomial.hpp"

namespace flexteach::laplace {

namespace {

// Index of the first non-zero coefficient, or size() when all are zero.
std::size_t leading(const std::vector<double>& c) {
  std::size_t i = 0;
  while (i < c.size() && c[i] == 0.0) ++i;
  return i;
}

Result<void> checkCoefficients(const char* field, const std::vector<double>& c) {
  if (c.empty()) {
    return fail(ErrorCode::kInvalidArgument,
                std::string(field) + " must have at least one coefficient, got none");
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) {
      return fail(ErrorCode::kInvalidArgument, std::string(field) + "[" + std::to_string(i) +
                                                   "] must be a finite number, got " +
                                                   formatNumber(c[i]));
    }
  }
  return {};
}

Complex horner(const std::vector<double>& c, Complex s) {
  Complex v = 0.0;
  for (double x : c) v = v * s + x;
  return v;
}

}  // namespace

Result<void> RationalParams::validate() const {
  if (auto r = checkCoefficients("num", num); !r) return r;
  if (auto r = checkCoefficients("den", den); !r) return r;
  const std::size_t dl = leading(den);
  if (dl == den.size()) {
    return fail(ErrorCode::kInvalidArgument, "den must not be the zero polynomial (all " +
                                                 std::to_string(den.size()) +
                                                 " coefficients are 0)");
  }
  const std::size_t nl = leading(num);
  const std::size_t deg_den = den.size() - 1 - dl;
  if (nl < num.size()) {
    const std::size_t deg_num = num.size() - 1 - nl;
    if (deg_num >= deg_den) {
      return fail(ErrorCode::kInvalidArgument,
                  "num must have a lower degree than den (a strictly proper function), got "
                  "degrees " +
                      std::to_string(deg_num) + " and " + std::to_string(deg_den));
    }
  }
  if (auto r = requireNonNegative("delay", delay, "s"); !r) return r;
  return {};
}

Transform rationalTransform(const RationalParams& params) {
  return [num = params.num, den = params.den, tau = params.delay](Complex s) {
    Complex v = horner(num, s) / horner(den, s);
    if (tau != 0.0) v *= std::exp(-s * tau);
    return v;
  };
}

Result<double> rightmostPoleRealPart(const RationalParams& params) {
  auto roots = lti::Polynomial::fromDescending(params.den).roots();
  if (!roots) return fail(roots.error().withContext("the poles of num/den"));
  double sigma = -HUGE_VAL;
  for (const Complex& p : *roots) sigma = std::max(sigma, p.real());
  return sigma;
}

Result<RationalInversion> invertRational(const RationalParams& params, const std::vector<double>& t,
                                         const Inverter& invert) {
  if (auto r = params.validate(); !r) return fail(r.error());
  auto sigma = rightmostPoleRealPart(params);
  if (!sigma) return fail(sigma.error());
  RationalInversion out;
  out.shift = std::max(0.0, *sigma);
  const Transform F = rationalTransform(params);
  const double c = out.shift;
  const Transform G = c == 0.0 ? F : Transform([F, c](Complex s) { return F(s + c); });
  auto r = invert(G, t);
  if (!r) return fail(r.error());
  out.result = std::move(*r);
  if (c == 0.0) return out;
  out.result.max_error_estimate = 0.0;
  for (IltPoint& p : out.result.points) {
    const double g = std::exp(c * p.t);
    for (double* v : {&p.f, &p.discretisation_error, &p.truncation_error, &p.roundoff_error,
                      &p.error_estimate}) {
      *v *= g;
    }
    if (!std::isfinite(p.f) || !std::isfinite(p.error_estimate)) {
      return fail(ErrorCode::kInvalidArgument,
                  "f(t) at t = " + formatNumber(p.t) + " s overflows a double: F has a pole " +
                      "with real part " + formatNumber(c) + " 1/s, so f grows like e^(" +
                      formatNumber(c) + "·t) = e^" + formatNumber(c * p.t) +
                      " (at most e^709 is finite); use smaller t");
    }
    out.result.max_error_estimate = std::max(out.result.max_error_estimate, p.error_estimate);
  }
  return out;
}

}  // namespace flexteach::laplace
