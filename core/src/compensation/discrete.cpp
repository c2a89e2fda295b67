#include "flexteach/common/demand.hpp"
#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {

Result<lti::StateSpace> compensatorStateSpace(const Compensator& f) {
  if (f.R.degree() > 0) return lti::toStateSpace(f.transferFunction());
  // Balanced chain z_i = y_H^(i−1)/γ^(i−1): every state is of the order of the position, so the
  // discretisation is well conditioned even for large γ (γ⁴ alone would be 2.9e8 at γ = 130).
  const double g = f.gamma;
  lti::StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(4, 4);
  ss.A << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, -4, -6, -4;
  ss.A *= g;
  ss.B = Eigen::VectorXd::Zero(4);
  ss.B(3) = g;
  // u = Σ_{i<=4} P_i y^(i), y^(i) = γ^i z_{i+1}, y^(4) = γ⁴ (r − Σ C(4,i) z_{i+1}).
  const double binom[4] = {1, 4, 6, 4};
  const double p4 = f.P.coefficient(4);
  const double g4 = g * g * g * g;
  ss.C = Eigen::MatrixXd::Zero(1, 4);
  double gi = 1.0;
  for (int i = 0; i < 4; ++i) {
    ss.C(0, i) = f.P.coefficient(i) * gi - p4 * g4 * binom[i];
    gi *= g;
  }
  ss.D = Eigen::VectorXd::Constant(1, p4 * g4);
  if (f.P.degree() > 4) {
    return FLEXTEACH_BUG("compensator numerator of degree > 4 with R = 1");
  }
  return ss;
}

Result<Eigen::VectorXd> discreteTaughtData(const Compensator& f, const trajectory::Trajectory& r,
                                           lti::Hold hold) {
  auto ss = compensatorStateSpace(f);
  if (!ss) return fail(ss.error());
  auto d = lti::discretize(*ss, r.T, hold);
  if (!d) return fail(d.error());
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ss->order());
  const Eigen::MatrixXd y = lti::simulateOutputs(*d, r.pos, x0);
  return Eigen::VectorXd(y.row(0).transpose());
}

}  // namespace flexteach::compensation
