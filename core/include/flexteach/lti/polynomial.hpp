#pragma once
// Real polynomials in s with ascending coefficients: p(s) = c[0] + c[1] s + … + c[n] sⁿ.
// Construction drops high zero coefficients, so coefficients() has degree() + 1 entries.

#include <complex>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::lti {

using Complex = std::complex<double>;

class Polynomial {
 public:
  Polynomial() = default;  // the zero polynomial
  explicit Polynomial(std::vector<double> ascending);
  static Polynomial fromDescending(std::vector<double> descending);
  static Polynomial constant(double c);

  // Degree after dropping trailing zero coefficients; −1 for the zero polynomial.
  [[nodiscard]] int degree() const;
  [[nodiscard]] const std::vector<double>& coefficients() const { return c_; }  // ascending
  [[nodiscard]] double coefficient(int power) const;  // 0 beyond the degree
  [[nodiscard]] double leading() const;

  [[nodiscard]] double evaluate(double s) const;    // Horner
  [[nodiscard]] Complex evaluate(Complex s) const;  // Horner
  [[nodiscard]] Polynomial derivative() const;

  // All roots, complex conjugate pairs exact conjugates, real roots with zero imaginary part,
  // sorted by real part then imaginary part. Low zero coefficients give exact zero roots; degree
  // 0 gives an empty list. The rest: eigenvalues of the balanced companion matrix (Eigen) of the
  // polynomial rescaled s = σx with σ the geometric mean of the root magnitudes, then Newton
  // steps on p, each kept only while |p| decreases and the step is below 1/20 of the distance to
  // the nearest other estimate (members of a numerically repeated root are left unpolished, so
  // their mean stays accurate). Accuracy: simple roots to a few ulps relative to the root's
  // magnitude (the belt quartic, 10 decades of coefficients: 3e-16); a root of multiplicity m to
  // about ε^(1/m) (the cluster's mean to ~1e-15 relative). Errors: kInvalidArgument for the zero
  // polynomial or a non-finite coefficient (naming the power), or coefficients that overflow when
  // normalised; kNotConverged if the eigenvalue iteration fails.
  [[nodiscard]] Result<std::vector<Complex>> roots() const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double k, const Polynomial& a);

 private:
  std::vector<double> c_;
};

}  // namespace flexteach::lti
