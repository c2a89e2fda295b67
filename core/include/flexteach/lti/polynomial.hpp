#pragma once
// Real polynomials in s with ascending coefficients: p(s) = c[0] + c[1] s + … + c[n] sⁿ.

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
  // sorted by real part then imaginary part. Companion-matrix eigenvalues (Eigen), then each
  // polished by Newton steps on p (a few, keeping a step only while |p| decreases).
  // Accuracy: simple roots to a few ulps relative to the root's magnitude; a root of
  // multiplicity m to about ε^(1/m). Errors: kInvalidArgument for the zero polynomial or a
  // non-finite coefficient.
  [[nodiscard]] Result<std::vector<Complex>> roots() const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double k, const Polynomial& a);

 private:
  std::vector<double> c_;
};

}  // namespace flexteach::lti
