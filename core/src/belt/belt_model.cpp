#include "flexteach/belt/belt_model.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::belt {

namespace {
std::string formatPole(const lti::Complex& p) {
  return formatNumber(p.real()) + (p.imag() < 0 ? " - " : " + ") +
         formatNumber(std::abs(p.imag())) + "j";
}
}  // namespace

Result<void> checkPolesStable(const std::vector<lti::Complex>& poles) {
  for (const auto& p : poles) {
    if (!(p.real() < 0)) {
      return fail(ErrorCode::kUnstable,
                  "the belt model has a pole at s = " + formatPole(p) +
                      " 1/s, which is not in the open left half plane: the model is " +
                      (p.real() > 0 ? "unstable" : "marginally stable") +
                      " (check the drive parameters)");
    }
  }
  return {};
}

Result<BeltModel> makeBeltModel(const BeltParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  const double Kp = params.Kp, Kv = params.Kv, JM = params.J_M, JL = params.J_L;
  const double KL = params.K_L, DL = params.D_L;
  BeltModel m;
  m.params = params;
  const double a4 = JM * JL;
  const double a3 = Kv * JL + DL * JM;
  const double a2 = Kp * Kv * JL + KL * JM + Kv * DL + JL * KL;
  const double a1 = Kp * Kv * DL + KL * Kv + KL * DL;
  const double a0 = KL * Kp * Kv;
  m.Q = lti::Polynomial({a0, a1, a2, a3, a4});
  m.G_L = lti::TransferFunction{lti::Polynomial({Kp * Kv * KL}), m.Q};
  m.G_M = lti::TransferFunction{lti::Polynomial({Kp * Kv * KL, Kp * Kv * DL, Kp * Kv * JL}), m.Q};

  auto roots = m.Q.roots();
  if (!roots) return fail(roots.error().withContext("belt model poles"));
  m.poles = *roots;
  if (auto st = checkPolesStable(m.poles); !st) return fail(st.error());
  // The belt mode: the complex pole (Im > 0) of least damping.
  double best_zeta = 2.0;
  for (const auto& p : m.poles) {
    if (p.imag() > 0) {
      const double zeta = -p.real() / std::abs(p);
      if (zeta < best_zeta) {
        best_zeta = zeta;
        m.belt_pole = p;
        m.has_belt_mode = true;
      }
    }
  }
  if (m.has_belt_mode) {
    m.resonance_hz = std::abs(m.belt_pole) / (2.0 * std::numbers::pi);
    m.resonance_zeta = best_zeta;
  }
  m.omega_scale = freeBeltFrequency(params);

  // ẋ = A x + B u, x = [θ_M, θ̇_M, θ_L, θ̇_L].
  m.physical.A = Eigen::MatrixXd::Zero(4, 4);
  m.physical.A << 0, 1, 0, 0,                      //
      -(Kp * Kv + KL) / JM, -Kv / JM, KL / JM, 0,  //
      0, 0, 0, 1,                                  //
      KL / JL, 0, -KL / JL, -DL / JL;
  m.physical.B = Eigen::VectorXd::Zero(4);
  m.physical.B(1) = Kp * Kv / JM;
  m.physical.C = Eigen::MatrixXd::Identity(4, 4);
  m.physical.D = Eigen::VectorXd::Zero(4);
  return m;
}

}  // namespace flexteach::belt
