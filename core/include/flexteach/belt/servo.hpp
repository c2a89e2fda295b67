#pragma once
// What the servo and the belt mode read of one simulated sample (docs/design.md §4, §7): the
// motor torque of the position/velocity loop and the physical state relative to a rest. One
// definition for runBelt's fused pass, the studies and the shaper comparison, so that their
// figures agree bit for bit. Header-only: called once per sample in the simulation loops.

#include <Eigen/Core>

#include "flexteach/belt/belt_params.hpp"

namespace flexteach::belt {

// The loop gains as the torque formula uses them: Kp·Kv (N·m/rad) and Kv (N·m·s/rad). Formed once
// per run so that a per-sample loop keeps them in registers.
struct ServoGains {
  double kp_kv = 0.0, kv = 0.0;
};
[[nodiscard]] inline ServoGains servoGains(const BeltParams& p) { return {p.Kp * p.Kv, p.Kv}; }

// Motor torque τ_M = Kp·Kv·(u − θ_M) − Kv·θ̇_M (N·m) with θ_M = θ_L + stretch: u − θ_M is formed
// as (u − θ_L) − stretch, against the load, so that the belt stretch (small next to θ) keeps
// its digits. u, load_pos, stretch in rad; motor_vel in rad/s. Exact to the rounding of four
// operations.
[[nodiscard]] inline double servoTorque(const ServoGains& g, double u, double load_pos,
                                        double stretch, double motor_vel) {
  return g.kp_kv * ((u - load_pos) - stretch) - g.kv * motor_vel;
}

// The physical state x = [θ_M, θ̇_M, θ_L, θ̇_L] relative to the rest at `position` (rad), formed
// without cancelling the stretch: θ_M − position = (θ_L − position) + stretch.
[[nodiscard]] inline Eigen::Vector4d stateRelativeTo(double load_pos, double stretch,
                                                     double motor_vel, double load_vel,
                                                     double position) {
  const double load = load_pos - position;
  return Eigen::Vector4d(load + stretch, motor_vel, load, load_vel);
}

}  // namespace flexteach::belt
