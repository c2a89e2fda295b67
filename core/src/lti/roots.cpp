// Polynomial::roots(): companion-matrix eigenvalues, Newton polishing, exact conjugate symmetry.

#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/Polynomials>

#include "flexteach/lti/polynomial.hpp"
#include "internal.hpp"

namespace flexteach::lti {

namespace {

// p(z) and p'(z) by one Horner pass.
void evaluateWithDerivative(const std::vector<double>& c, Complex z, Complex& p, Complex& dp) {
  p = 0.0;
  dp = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) {
    dp = dp * z + p;
    p = p * z + *it;
  }
}

// Newton steps on p, each kept only while |p| decreases and the step stays small against the
// distance to the nearest other root estimate. The members of a numerically multiple root (m
// estimates on a circle of radius ~ε^(1/m)) take first steps of at least 1/6 of that distance,
// so they are left as the eigen solver gave them: polishing would drag them along the cluster
// and spoil their mean, which is accurate to rounding (partialFractions merges such clusters).
Complex polish(const std::vector<double>& c, Complex z, double separation) {
  constexpr int kMaxSteps = 8;
  Complex p, dp;
  evaluateWithDerivative(c, z, p, dp);
  for (int step = 0; step < kMaxSteps && std::abs(p) > 0.0; ++step) {
    if (dp == Complex(0.0)) break;
    const Complex dz = p / dp;
    if (!(std::abs(dz) <= 0.05 * separation)) break;
    const Complex z_new = z - dz;
    Complex p_new, dp_new;
    evaluateWithDerivative(c, z_new, p_new, dp_new);
    if (!(std::abs(p_new) < std::abs(p))) break;
    z = z_new;
    p = p_new;
    dp = dp_new;
  }
  return z;
}

// The companion-matrix eigenvalues of q (ascending coefficients, q.back() != 0, degree m >= 1),
// in the scaled variable x = s/σ: σ the geometric mean of the root magnitudes makes the monic
// polynomial in x have |constant| = 1, so the companion matrix of a widely spread polynomial (the
// belt quartic spans 10 decades) is well scaled before Eigen balances it.
Result<std::vector<Complex>> companionEstimates(const std::vector<double>& q) {
  const int m = static_cast<int>(q.size()) - 1;
  double sigma = std::exp((std::log(std::abs(q.front())) - std::log(std::abs(q.back()))) / m);
  Eigen::VectorXd scaled(m + 1);
  auto fillScaled = [&] {
    bool finite = true;
    for (int i = 0; i <= m; ++i) {
      scaled(i) = q[static_cast<std::size_t>(i)] / q.back() * std::pow(sigma, i - m);
      finite = finite && std::isfinite(scaled(i));
    }
    return finite;
  };
  if (!std::isfinite(sigma) || sigma <= 0.0 || !fillScaled()) {
    sigma = 1.0;
    if (!fillScaled()) {
      return fail(ErrorCode::kInvalidArgument,
                  "polynomial: coefficients overflow when normalised by the leading one");
    }
  }
  scaled(m) = 1.0;
  std::vector<Complex> estimates;
  if (m == 1) {
    estimates.emplace_back(-q[0] / q[1], 0.0);
  } else {
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
    solver.compute(scaled);
    for (Eigen::Index i = 0; i < solver.roots().size(); ++i) {
      estimates.push_back(solver.roots()(i) * sigma);
    }
  }
  for (const Complex& z : estimates) {
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) {
      return fail(ErrorCode::kNotConverged,
                  "polynomial roots: the companion eigenvalue iteration did not converge");
    }
  }
  return estimates;
}

// Eigen's real Schur form yields real eigenvalues with imaginary part exactly 0 and complex ones
// in exactly conjugate pairs: polish the real ones and the upper halves, mirror the rest.
Result<void> polishInto(const std::vector<double>& q, const std::vector<Complex>& estimates,
                        std::vector<Complex>& out) {
  std::size_t upper = 0, lower = 0;
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const Complex z = estimates[i];
    if (z.imag() < 0.0) {
      ++lower;
      continue;
    }
    double separation = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < estimates.size(); ++j)
      if (j != i) separation = std::min(separation, std::abs(estimates[j] - z));
    Complex r = polish(q, z, separation);
    if (z.imag() == 0.0) {
      out.emplace_back(r.real(), 0.0);
    } else {
      ++upper;
      r = Complex(r.real(), std::abs(r.imag()));
      out.push_back(r);
      out.push_back(std::conj(r));
    }
  }
  if (upper != lower) {
    return fail(ErrorCode::kInternal,
                "polynomial roots: complex eigenvalues not in conjugate pairs");
  }
  return {};
}

}  // namespace

Result<std::vector<Complex>> Polynomial::roots() const {
  if (auto ok = detail::requireNonZeroPolynomial(*this, "polynomial"); !ok) return fail(ok.error());
  std::vector<Complex> out;
  const int n = degree();
  if (n == 0) return out;

  // Zero coefficients at the low end are exact zero roots: take them out exactly.
  std::size_t k = 0;
  while (c_[k] == 0.0) ++k;
  out.assign(k, Complex(0.0));
  const std::vector<double> q(c_.begin() + static_cast<std::ptrdiff_t>(k), c_.end());
  if (q.size() == 1) return out;

  auto estimates = companionEstimates(q);
  if (!estimates) return fail(estimates.error());
  if (auto ok = polishInto(q, *estimates, out); !ok) return fail(ok.error());
  std::sort(out.begin(), out.end(), [](const Complex& a, const Complex& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

}  // namespace flexteach::lti
