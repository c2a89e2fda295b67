#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "flexteach/belt/servo.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::simulation {

Eigen::Vector4d BeltResponse::stateRelativeTo(Eigen::Index k, double position) const {
  return belt::stateRelativeTo(load_pos[k], stretch[k], motor_vel[k], load_vel[k], position);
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

Result<NumericStepper> NumericStepper::make(const belt::BeltModel& model, double T) {
  if (auto r = requirePositive("motion.T", T, "s"); !r) return fail(r.error());
  // The matrix exponential depends on A, B, Ω and T only: the last stepper made on this thread
  // is reused when they (and the parameters of the outputs) are the same bit for bit.
  const belt::BeltParams& q = model.params;
  std::vector<double> key{T, model.omega_scale, q.K_L, q.D_L, q.J_L, q.J_M, q.Kp, q.Kv};
  key.insert(key.end(), model.physical.A.data(), model.physical.A.data() + model.physical.A.size());
  key.insert(key.end(), model.physical.B.data(), model.physical.B.data() + model.physical.B.size());
  thread_local std::vector<double> last_key;
  thread_local std::optional<NumericStepper> last;
  if (last && key.size() == last_key.size() &&
      std::memcmp(key.data(), last_key.data(), key.size() * sizeof(double)) == 0) {
    return *last;
  }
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
  NumericStepper out;
  out.Ad_ = d->Ad;
  out.Bd_ = d->B0;
  const belt::BeltParams& p = model.params;
  out.W_ = W;
  out.K_L_ = p.K_L;
  out.D_L_ = p.D_L;
  out.J_L_ = p.J_L;
  out.J_M_ = p.J_M;
  out.KpKv_ = p.Kp * p.Kv;
  out.Kv_ = p.Kv;
  last = out;
  last_key = std::move(key);
  return out;
}

Result<BeltResponse> simulateNumeric(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                     double T) {
  if (auto r = checkInput(u, T); !r) return fail(r.error());
  auto stepper = NumericStepper::make(model, T);
  if (!stepper) return fail(stepper.error());
  const NumericStepper step = *stepper;
  const Eigen::Index n = u.size();
  BeltResponse out;
  for (Eigen::VectorXd* v : {&out.motor_pos, &out.motor_vel, &out.motor_acc, &out.load_pos,
                             &out.load_vel, &out.load_acc, &out.stretch, &out.stretch_rate}) {
    v->resize(n);
  }
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  for (Eigen::Index k = 0; k < n; ++k) {
    const NumericStepper::Sample s = step.output(z, u[k]);
    out.load_pos[k] = s.load_pos;
    out.load_vel[k] = s.load_vel;
    out.stretch[k] = s.stretch;
    out.stretch_rate[k] = s.stretch_rate;
    out.motor_pos[k] = s.motor_pos;
    out.motor_vel[k] = s.motor_vel;
    out.load_acc[k] = s.load_acc;
    out.motor_acc[k] = s.motor_acc;
    step.advance(z, u[k]);
  }
  return out;
}

}  // namespace flexteach::simulation
