#include <cmath>

#include "flexteach/common/validate.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::simulation {

Eigen::Vector4d BeltResponse::stateRelativeTo(Eigen::Index k, double position) const {
  const double load = load_pos[k] - position;
  return Eigen::Vector4d(load + stretch[k], motor_vel[k], load, load_vel[k]);
}

namespace {
Result<void> checkInput(const Eigen::VectorXd& u, double T) {
  if (auto r = requirePositive("motion.T", T, "s"); !r) return r;
  if (!u.allFinite()) {
    return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
  }
  return {};
}
}  // namespace

Result<BeltResponse> simulateNumeric(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                     double T) {
  if (auto r = checkInput(u, T); !r) return fail(r.error());
  const double W = model.omega_scale;
  // x = S z.
  Eigen::Matrix4d S;
  S << 1, 0, 1, 0,  //
      0, W, 0, W,   //
      1, 0, 0, 0,   //
      0, W, 0, 0;
  Eigen::Matrix4d Sinv;
  Sinv << 0, 0, 1, 0,  //
      0, 0, 0, 1 / W,  //
      1, 0, -1, 0,     //
      0, 1 / W, 0, -1 / W;
  lti::StateSpace scaled;
  scaled.A = Sinv * model.physical.A * S;
  scaled.B = Sinv * model.physical.B;
  scaled.C = Eigen::MatrixXd::Identity(4, 4);
  scaled.D = Eigen::VectorXd::Zero(4);
  auto d = lti::discretize(scaled, T, lti::Hold::kZoh);
  if (!d) return fail(d.error());
  const Eigen::Matrix4d Ad = d->Ad;
  const Eigen::Vector4d Bd = d->B0;

  const belt::BeltParams& p = model.params;
  const Eigen::Index n = u.size();
  BeltResponse out;
  for (Eigen::VectorXd* v : {&out.motor_pos, &out.motor_vel, &out.motor_acc, &out.load_pos,
                             &out.load_vel, &out.load_acc, &out.stretch, &out.stretch_rate}) {
    v->resize(n);
  }
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double load_vel = W * z[1];
    const double stretch_rate = W * z[3];
    const double motor_vel = load_vel + stretch_rate;
    out.load_pos[k] = z[0];
    out.load_vel[k] = load_vel;
    out.stretch[k] = z[2];
    out.stretch_rate[k] = stretch_rate;
    out.motor_pos[k] = z[0] + z[2];
    out.motor_vel[k] = motor_vel;
    out.load_acc[k] = (p.K_L * z[2] - p.D_L * load_vel) / p.J_L;
    const double following = (u[k] - z[0]) - z[2];  // u − θ_M
    out.motor_acc[k] = (p.Kp * p.Kv * following - p.Kv * motor_vel - p.K_L * z[2]) / p.J_M;
    z = Ad * z + Bd * u[k];
  }
  return out;
}

}  // namespace flexteach::simulation
