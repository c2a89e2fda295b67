#pragma once
// Forward response of the modal model ("mode simulation", P2 Fig. 7; docs/design.md §9.3):
//   w_tip = (1 − Σ g_n) θ + Σ g_n y_n,  y_n = (c ω_n² s + ω_n²)/(s² + c ω_n² s + ω_n²) · θ,
// which is 1 − Σ g_n s²/(s² + c ω_n² s + ω_n²) applied to θ. Each mode is discretised exactly
// for a first-order-hold input (θ linear between samples): the augmented matrix exponential
// expm([[A T, B T, 0], [0, 0, 1], [0, 0, 0]]). The modes start at rest at the steady state of
// θ(t₀). Accuracy: exact for piecewise-linear θ up to rounding (~1e−15 relative per step); for a
// smooth θ the FOH adds ≈ θ̈ T²/12 to the tip.

#include <vector>

#include <Eigen/Core>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/common/error.hpp"

namespace flexteach::arm {

// theta: rad, samples at t₀ + kT. Returns the tip W_s/l at the same samples.
// Errors: kInvalidArgument (T not > 0, no modes, a non-finite sample, naming the index).
Result<Eigen::VectorXd> modalTipResponse(const BeamModel& model, const std::vector<Mode>& modes,
                                         const Eigen::VectorXd& theta, double T);

}  // namespace flexteach::arm
