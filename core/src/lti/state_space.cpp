// StateSpace validation and the controllable canonical realisation of a transfer function.

#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/lti/state_space.hpp"
#include "internal.hpp"

namespace flexteach::lti {

namespace {
std::string dims(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "×" + std::to_string(m.cols());
}
Result<void> requireFiniteEntries(const Eigen::MatrixXd& m, std::string_view what) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) {
        return fail(ErrorCode::kInvalidArgument,
                    std::string(what) + "(" + std::to_string(i) + "," + std::to_string(j) +
                        ") must be a finite number, got " + formatNumber(m(i, j)));
      }
  return {};
}
}  // namespace

Result<void> StateSpace::validate() const {
  const Eigen::Index n = A.rows();
  if (A.cols() != n)
    return fail(ErrorCode::kInvalidArgument, "state space: A must be square, got " + dims(A));
  if (B.size() != n) {
    return fail(ErrorCode::kInvalidArgument, "state space: B must have " + std::to_string(n) +
                                                 " entries (the order of A), got " +
                                                 std::to_string(B.size()));
  }
  if (C.cols() != n) {
    return fail(ErrorCode::kInvalidArgument, "state space: C must have " + std::to_string(n) +
                                                 " columns (the order of A), got " + dims(C));
  }
  if (D.size() != C.rows()) {
    return fail(ErrorCode::kInvalidArgument,
                "state space: D must have " + std::to_string(C.rows()) +
                    " entries (the rows of C), got " + std::to_string(D.size()));
  }
  if (auto ok = requireFiniteEntries(A, "state space: A"); !ok) return ok;
  if (auto ok = requireFiniteEntries(B, "state space: B"); !ok) return ok;
  if (auto ok = requireFiniteEntries(C, "state space: C"); !ok) return ok;
  return requireFiniteEntries(D, "state space: D");
}

Result<StateSpace> toStateSpace(const TransferFunction& g) { return toStateSpace(g, 1.0); }

Result<StateSpace> toStateSpace(const TransferFunction& g, double frequency_scale) {
  if (auto ok = detail::requireFiniteCoefficients(g.num, "toStateSpace: numerator"); !ok)
    return fail(ok.error());
  if (auto ok = detail::requireNonZeroPolynomial(g.den, "toStateSpace: denominator"); !ok)
    return fail(ok.error());
  if (auto ok = requirePositive("toStateSpace: frequency_scale", frequency_scale, "rad/s"); !ok)
    return fail(ok.error());
  const int n = g.den.degree();
  if (g.num.degree() > n) {
    return fail(ErrorCode::kInvalidArgument,
                "toStateSpace: G must be proper, got numerator degree " +
                    std::to_string(g.num.degree()) + " > denominator degree " + std::to_string(n));
  }
  const double lead = g.den.leading();
  const double direct = g.num.degree() == n ? g.num.leading() / lead : 0.0;
  const double w = frequency_scale;

  // With D̄ = D/lead monic and v defined by D̄(s) V = U, the states are
  // x_{i+1} = ω^{n−i} v^{(i)}, i = 0 … n−1 (ω = 1: the textbook chain x = [v, v′, …]).
  // Then ẋ_i = ω x_{i+1}, ẋ_n = ω (u − Σ ā_j ω^{j−n} x_{j+1}), y = Σ b̄_j ω^{j−n} x_{j+1} + d u,
  // where b̄ = (N − d·D)/lead. With ω near the pole magnitudes every entry is O(ω) or O(1).
  StateSpace ss;
  const auto un = static_cast<Eigen::Index>(n);
  ss.A = Eigen::MatrixXd::Zero(un, un);
  ss.B = Eigen::VectorXd::Zero(un);
  ss.C = Eigen::MatrixXd::Zero(1, un);
  ss.D = Eigen::VectorXd::Constant(1, direct);
  for (Eigen::Index i = 0; i + 1 < un; ++i) ss.A(i, i + 1) = w;
  for (int j = 0; j < n; ++j) {
    const double scale = std::pow(w, j - n);
    ss.A(un - 1, j) = -w * (g.den.coefficient(j) / lead) * scale;
    ss.C(0, j) = (g.num.coefficient(j) - direct * g.den.coefficient(j)) / lead * scale;
  }
  if (n > 0) ss.B(un - 1) = w;
  if (auto ok = ss.validate(); !ok) {
    return fail(ok.error().withContext("toStateSpace: frequency_scale " + formatNumber(w) +
                                       " over/underflows the realisation"));
  }
  return ss;
}

}  // namespace flexteach::lti
