#pragma once
// The 4th-order belt-drive model (P1 eq. 5–8, docs/design.md §4).
//   G_L(s) = Kp Kv K_L / Q(s),  G_M(s) = Kp Kv (J_L s² + D_L s + K_L) / Q(s)
// State x = [θ_M, θ̇_M, θ_L, θ̇_L]; input u (position reference, rad).

#include <vector>

#include <Eigen/Core>

#include "flexteach/belt/belt_params.hpp"
#include "flexteach/lti/state_space.hpp"
#include "flexteach/lti/transfer_function.hpp"

namespace flexteach::belt {

struct BeltModel {
  BeltParams params;
  lti::Polynomial Q;                // a4 s⁴ + … + a0 (ascending coefficients a0 … a4)
  lti::TransferFunction G_L;        // load angle / u
  lti::TransferFunction G_M;        // motor angle / u
  std::vector<lti::Complex> poles;  // the four roots of Q, sorted (all Re < 0)
  lti::Complex belt_pole;           // the lightly damped pole with Im > 0 (the belt mode)
  double resonance_hz = 0.0;        // |belt_pole| / 2π
  double resonance_zeta = 0.0;      // −Re / |belt_pole|
  double omega_scale = 0.0;    // Ω = √(K_L (1/J_M + 1/J_L)), rad/s: the state scaling of §6
  bool has_belt_mode = false;  // false when all four poles are real (overdamped belt)
  lti::StateSpace physical;    // A, B on x; C = I (4 outputs); D = 0
};

// Builds the model. Errors: those of BeltParams::validate(); kUnstable naming the pole when a
// root of Q has Re >= 0 (cannot happen with positive parameters, but every input is checked).
Result<BeltModel> makeBeltModel(const BeltParams& params);

// kUnstable naming the first pole with Re >= 0 (used by makeBeltModel; public for tests).
Result<void> checkPolesStable(const std::vector<lti::Complex>& poles);

// τ_M = Kp Kv (u − θ_M) − Kv θ̇_M, N·m.
inline double motorTorque(const BeltParams& p, double u, double theta_m, double omega_m) {
  return p.Kp * p.Kv * (u - theta_m) - p.Kv * omega_m;
}

}  // namespace flexteach::belt
