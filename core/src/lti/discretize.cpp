// Discretisation of a state space for a sampled input (ZOH, FOH, Tustin) and the recursions.

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "flexteach/common/validate.hpp"
#include "flexteach/lti/state_space.hpp"

namespace flexteach::lti {

Result<void> DiscreteSystem::validate() const {
  const Eigen::Index n = Ad.rows();
  if (Ad.cols() != n || B0.size() != n || B1.size() != n || C.cols() != n || D.size() != C.rows()) {
    return fail(ErrorCode::kInvalidArgument,
                "discrete system: inconsistent sizes (Ad " + std::to_string(Ad.rows()) + "×" +
                    std::to_string(Ad.cols()) + ", B0 " + std::to_string(B0.size()) + ", B1 " +
                    std::to_string(B1.size()) + ", C " + std::to_string(C.rows()) + "×" +
                    std::to_string(C.cols()) + ", D " + std::to_string(D.size()) + ")");
  }
  if (!Ad.allFinite() || !B0.allFinite() || !B1.allFinite() || !C.allFinite() || !D.allFinite())
    return fail(ErrorCode::kInvalidArgument, "discrete system: non-finite entries");
  return requirePositive("discrete system: T", T, "s");
}

Result<DiscreteSystem> discretize(const StateSpace& sys, double T, Hold hold) {
  if (auto ok = sys.validate(); !ok) return fail(ok.error().withContext("discretize"));
  if (auto ok = requirePositive("discretize: T", T, "s"); !ok) return fail(ok.error());
  const Eigen::Index n = sys.order();
  DiscreteSystem d;
  d.C = sys.C;
  d.D = sys.D;
  d.T = T;
  d.hold = hold;
  d.B1 = Eigen::VectorXd::Zero(n);

  switch (hold) {
    case Hold::kZoh: {
      // expm([[A, B], [0, 0]]·T) = [[Ad, ∫₀ᵀ e^{Aσ} dσ B], [0, 1]].
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
      m.topLeftCorner(n, n) = sys.A * T;
      m.topRightCorner(n, 1) = sys.B * T;
      const Eigen::MatrixXd e = m.exp();
      d.Ad = e.topLeftCorner(n, n);
      d.B0 = e.topRightCorner(n, 1);
      break;
    }
    case Hold::kFoh: {
      // ż = [[A, B, 0], [0, 0, 1/T], [0, 0, 0]] z: column n of expm(·T) is Γ0 = ∫₀ᵀ e^{Aσ} dσ B
      // (the response to a unit step), column n+1 is Γ1 = ∫₀ᵀ e^{A(T−τ)} B τ/T dτ (to a unit
      // ramp over the period). u = u_k + (u_{k+1} − u_k) τ/T gives B0 = Γ0 − Γ1, B1 = Γ1.
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 2, n + 2);
      m.topLeftCorner(n, n) = sys.A * T;
      m.block(0, n, n, 1) = sys.B * T;
      m(n, n + 1) = 1.0;
      const Eigen::MatrixXd e = m.exp();
      d.Ad = e.topLeftCorner(n, n);
      d.B1 = e.block(0, n + 1, n, 1);
      d.B0 = e.block(0, n, n, 1) - d.B1;
      break;
    }
    case Hold::kTustin: {
      // Trapezoidal rule on ẋ = Ax + Bu: (I − AT/2) x_{k+1} = (I + AT/2) x_k + (T/2) B (u_k +
      // u_{k+1}). With y_k = C x_k + D u_k its transfer function is exactly
      // G((2/T)(z − 1)/(z + 1)), the bilinear transform.
      if (n == 0) {  // a pure feedthrough; Eigen's LU rejects an empty matrix
        d.Ad.resize(0, 0);
        d.B0.resize(0);
        break;
      }
      const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
      const Eigen::MatrixXd lhs = I - sys.A * (T / 2.0);
      Eigen::FullPivLU<Eigen::MatrixXd> lu(lhs);
      if (!(lu.rcond() > 100.0 * std::numeric_limits<double>::epsilon())) {
        return fail(ErrorCode::kInvalidArgument,
                    "discretize (Tustin): I − A·T/2 is singular for T = " + formatNumber(T) +
                        " s (A has an eigenvalue near 2/T)");
      }
      d.Ad = lu.solve(I + sys.A * (T / 2.0));
      d.B0 = lu.solve(sys.B * (T / 2.0));
      d.B1 = d.B0;
      break;
    }
    default:
      return fail(ErrorCode::kInvalidArgument, "discretize: unknown hold kind");
  }
  if (!d.Ad.allFinite() || !d.B0.allFinite() || !d.B1.allFinite()) {
    return fail(ErrorCode::kInvalidArgument, "discretize: the discretisation overflowed for T = " +
                                                 formatNumber(T) + " s (‖A‖·T too large)");
  }
  return d;
}

namespace {
bool consistent(const DiscreteSystem& sys, const Eigen::VectorXd& x0) {
  const Eigen::Index n = sys.Ad.rows();
  return sys.Ad.cols() == n && sys.B0.size() == n && sys.B1.size() == n && x0.size() == n &&
         sys.C.cols() == n && sys.D.size() == sys.C.rows();
}
}  // namespace

Eigen::MatrixXd simulateStates(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                               const Eigen::VectorXd& x0) {
  if (!consistent(sys, x0)) return {};
  const Eigen::Index n = sys.Ad.rows();
  const Eigen::Index N = u.size();
  Eigen::MatrixXd X(n, N);
  if (N == 0) return X;
  X.col(0) = x0;
  const bool two_point = sys.hold != Hold::kZoh;
  for (Eigen::Index k = 0; k + 1 < N; ++k) {
    // Distinct columns of X: no aliasing, so noalias() writes the product in place.
    X.col(k + 1).noalias() = sys.Ad * X.col(k);
    X.col(k + 1) += sys.B0 * u(k);
    if (two_point) X.col(k + 1) += sys.B1 * u(k + 1);
  }
  return X;
}

Eigen::MatrixXd simulateOutputs(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& x0) {
  if (!consistent(sys, x0)) return {};
  const Eigen::Index N = u.size();
  Eigen::MatrixXd Y(sys.C.rows(), N);
  Eigen::VectorXd x = x0, next(x0.size());
  const bool two_point = sys.hold != Hold::kZoh;
  for (Eigen::Index k = 0; k < N; ++k) {
    Y.col(k).noalias() = sys.C * x;
    Y.col(k) += sys.D * u(k);
    if (k + 1 == N) break;
    next.noalias() = sys.Ad * x;
    next += sys.B0 * u(k);
    if (two_point) next += sys.B1 * u(k + 1);
    x = next;  // same size: a copy, no reallocation
  }
  return Y;
}

}  // namespace flexteach::lti
