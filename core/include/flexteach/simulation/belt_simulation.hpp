#pragma once
// Responses of the belt drive to a ZOH taught-data input u(kT) (P1 §2.4, DESIGN.md §6),
// computed two independent ways.

#include <Eigen/Core>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"

namespace flexteach::simulation {

// Samples k = 0 … N−1 at t = kT, starting at rest at 0. Accelerations are right-continuous
// (u_k already applied).
struct BeltResponse {
  Eigen::VectorXd motor_pos, motor_vel, motor_acc;  // rad, rad/s, rad/s²
  Eigen::VectorXd load_pos, load_vel, load_acc;     // rad, rad/s, rad/s²
  Eigen::VectorXd stretch, stretch_rate;  // θ_M − θ_L (rad), θ̇_M − θ̇_L (rad/s)
  [[nodiscard]] Eigen::Index size() const { return load_pos.size(); }
  // Physical state x = [θ_M, θ̇_M, θ_L, θ̇_L] at sample k relative to the rest at `position`,
  // formed without cancelling the belt stretch.
  [[nodiscard]] Eigen::Vector4d stateRelativeTo(Eigen::Index k, double position) const;
};

// Exact ZOH recursion z_{k+1} = A_d z_k + B_d u_k on the scaled states
// z = [θ_L, θ̇_L/Ω, θ_M − θ_L, (θ̇_M − θ̇_L)/Ω]; A_d, B_d from the matrix exponential.
// Accuracy: ~1e-13 relative to max|u| over thousands of samples (rounding of A_d).
// Errors: T <= 0 or non-finite, non-finite u (kInvalidArgument).
Result<BeltResponse> simulateNumeric(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                     double T);

// Superposition of time-shifted step responses θ(kT) = Σ_{i<=k} Δu_i s((k−i)T) with
// s(t) = G(0) + Σ_j ρ_j(t) e^{p_j t}, evaluated by a first-order recursion per pole (O(N)).
// Fills positions, velocities and accelerations (stretch from their differences).
// Accuracy: agrees with simulateNumeric to ~1e-12 rad on the paper's case.
Result<BeltResponse> simulateAnalytic(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                      double T);

}  // namespace flexteach::simulation
