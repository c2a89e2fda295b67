#include "flexteach/arm/modal_forward.hpp"

#include <cmath>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

#include "flexteach/common/validate.hpp"

namespace flexteach::arm {

Result<Eigen::VectorXd> modalTipResponse(const BeamModel& model, const std::vector<Mode>& modes,
                                         const Eigen::VectorXd& theta, double T) {
  if (auto r = requirePositive("T", T, "s"); !r) return fail(r.error());
  if (modes.empty()) return fail(ErrorCode::kInvalidArgument, "the modal model needs >= 1 mode");
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    if (!std::isfinite(theta[k])) {
      return fail(ErrorCode::kInvalidArgument, "hub angle sample " + std::to_string(k) +
                                                   " must be finite, got " +
                                                   formatNumber(theta[k]));
    }
  }
  const Eigen::Index n = theta.size();
  Eigen::VectorXd tip = Eigen::VectorXd::Zero(n);
  if (n == 0) return tip;
  double g_sum = 0.0;
  for (const Mode& m : modes) g_sum += m.participation;
  tip = (1.0 - g_sum) * theta;
  const double c = model.c();
  for (const Mode& m : modes) {
    const double w2 = m.omega * m.omega;
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M(0, 1) = T;
    M(1, 0) = -w2 * T;
    M(1, 1) = -c * w2 * T;
    M(1, 2) = T;  // B = [0, 1]ᵀ
    M(2, 3) = 1.0;
    const Eigen::Matrix4d E = M.exp();
    const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
    const Eigen::Vector2d G1 = E.block<2, 1>(0, 2), G2 = E.block<2, 1>(0, 3);
    const Eigen::RowVector2d C(w2, c * w2);
    Eigen::Vector2d x(theta[0] / w2, 0.0);  // steady state of θ(t₀): y = θ(t₀)
    tip[0] += m.participation * C.dot(x);
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
      x = Phi * x + G1 * theta[k] + G2 * (theta[k + 1] - theta[k]);
      tip[k + 1] += m.participation * C.dot(x);
    }
  }
  return tip;
}

}  // namespace flexteach::arm
