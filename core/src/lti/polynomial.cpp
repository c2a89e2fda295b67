#include "flexteach/lti/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "flexteach/common/validate.hpp"
#include "internal.hpp"

namespace flexteach::lti {

namespace {
// Trailing (highest-power) exact zeros carry no information; dropping them keeps degree() and
// leading() O(1) and makes the zero polynomial an empty vector.
void trim(std::vector<double>& c) {
  while (!c.empty() && c.back() == 0.0) c.pop_back();
}
}  // namespace

Polynomial::Polynomial(std::vector<double> ascending) : c_(std::move(ascending)) { trim(c_); }

Polynomial Polynomial::fromDescending(std::vector<double> descending) {
  std::reverse(descending.begin(), descending.end());
  return Polynomial(std::move(descending));
}

Polynomial Polynomial::constant(double c) { return Polynomial(std::vector<double>{c}); }

int Polynomial::degree() const { return static_cast<int>(c_.size()) - 1; }

double Polynomial::coefficient(int power) const {
  if (power < 0 || power >= static_cast<int>(c_.size())) return 0.0;
  return c_[static_cast<std::size_t>(power)];
}

double Polynomial::leading() const { return c_.empty() ? 0.0 : c_.back(); }

double Polynomial::evaluate(double s) const {
  double acc = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) acc = acc * s + *it;
  return acc;
}

Complex Polynomial::evaluate(Complex s) const {
  Complex acc = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) acc = acc * s + *it;
  return acc;
}

Polynomial Polynomial::derivative() const {
  if (c_.size() <= 1) return {};
  std::vector<double> d(c_.size() - 1);
  for (std::size_t i = 1; i < c_.size(); ++i) d[i - 1] = static_cast<double>(i) * c_[i];
  return Polynomial(std::move(d));
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  std::vector<double> c(std::max(a.c_.size(), b.c_.size()), 0.0);
  for (std::size_t i = 0; i < a.c_.size(); ++i) c[i] += a.c_[i];
  for (std::size_t i = 0; i < b.c_.size(); ++i) c[i] += b.c_[i];
  return Polynomial(std::move(c));
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) { return a + (-1.0) * b; }

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.c_.empty() || b.c_.empty()) return {};
  std::vector<double> c(a.c_.size() + b.c_.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.c_.size(); ++i)
    for (std::size_t j = 0; j < b.c_.size(); ++j) c[i + j] += a.c_[i] * b.c_[j];
  return Polynomial(std::move(c));
}

Polynomial operator*(double k, const Polynomial& a) {
  std::vector<double> c = a.c_;
  for (double& x : c) x *= k;
  return Polynomial(std::move(c));
}

namespace detail {

Result<void> requireFiniteCoefficients(const Polynomial& p, std::string_view what) {
  const auto& c = p.coefficients();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) {
      return fail(ErrorCode::kInvalidArgument,
                  std::string(what) + ": coefficient of s^" + std::to_string(i) +
                      " must be a finite number, got " + formatNumber(c[i]));
    }
  }
  return {};
}

Result<void> requireNonZeroPolynomial(const Polynomial& p, std::string_view what) {
  if (auto ok = requireFiniteCoefficients(p, what); !ok) return ok;
  if (p.degree() < 0) {
    return fail(ErrorCode::kInvalidArgument,
                std::string(what) + " must not be the zero polynomial");
  }
  return {};
}

}  // namespace detail
}  // namespace flexteach::lti
