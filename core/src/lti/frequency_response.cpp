// Frequency responses by one complex LU solve per frequency.

#include "flexteach/lti/frequency_response.hpp"

#include <Eigen/LU>
#include <cmath>

#include "flexteach/common/validate.hpp"

namespace flexteach::lti {
namespace {

// C (M)⁻¹ b + D, kInfeasible when M is singular to working precision.
Result<Eigen::VectorXcd> solveResponse(const Eigen::MatrixXcd& M, const Eigen::VectorXcd& b,
                                       const Eigen::MatrixXd& C, const Eigen::VectorXd& D,
                                       double omega) {
  Eigen::VectorXcd y = D.cast<std::complex<double>>();
  if (M.rows() == 0) return y;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M);
  const double rcond = lu.rcond();
  if (!(rcond > 1e-14)) {
    return fail(ErrorCode::kInfeasible, "frequency response: ω = " + formatNumber(omega) +
                                            " rad/s is at a pole (reciprocal condition " +
                                            formatNumber(rcond) + ")");
  }
  y += C.cast<std::complex<double>>() * lu.solve(b);
  if (!y.allFinite()) {
    return fail(ErrorCode::kInfeasible,
                "frequency response: not finite at ω = " + formatNumber(omega) + " rad/s");
  }
  return y;
}

}  // namespace

Result<Eigen::VectorXcd> continuousResponse(const StateSpace& sys, double omega) {
  if (auto ok = sys.validate(); !ok) return fail(ok.error().withContext("frequency response"));
  if (auto ok = requireFinite("frequency response: ω", omega, "rad/s"); !ok) {
    return fail(ok.error());
  }
  const std::complex<double> s(0.0, omega);
  Eigen::MatrixXcd M = -sys.A.cast<std::complex<double>>();
  M.diagonal().array() += s;
  return solveResponse(M, sys.B.cast<std::complex<double>>(), sys.C, sys.D, omega);
}

Result<Eigen::VectorXcd> discreteResponse(const DiscreteSystem& sys, double omega) {
  if (auto ok = sys.validate(); !ok) return fail(ok.error().withContext("frequency response"));
  if (auto ok = requireFinite("frequency response: ω", omega, "rad/s"); !ok) {
    return fail(ok.error());
  }
  const std::complex<double> z = std::polar(1.0, omega * sys.T);
  Eigen::MatrixXcd M = -sys.Ad.cast<std::complex<double>>();
  M.diagonal().array() += z;
  const Eigen::VectorXcd b =
      sys.B0.cast<std::complex<double>>() + z * sys.B1.cast<std::complex<double>>();
  return solveResponse(M, b, sys.C, sys.D, omega);
}

}  // namespace flexteach::lti
