#pragma once
// Inverse dynamics: the hub angle θ(t) for a desired tip trajectory w(t) (docs/design.md §9.3),
//   Θ(s) = W(s)/G_tip(s),
// the stable non-causal inverse (region of convergence 0 < Re s < σ₁, the c → 0+ limit).
// 1/G_tip has right-half-plane poles at the zeros σ_n of G_tip. Before Hosono's FT their
// principal parts R_n/(s − σ_n), R_n = W(σ_n)/G′_tip(σ_n), are subtracted (the first
// `removed_poles`), so that the contour Re s = a/t never crosses them; they are the anti-causal
// parts, −R_n e^(σ_n t) for t < 0, which the delay of W places before the tip starts. The
// velocity is inverted the same way from sΘ(s) (residues σ_n R_n).
// Internally the time axis is shifted by `shift` >= 0 (an extra delay of W) so that the first
// pole not removed contributes less than 1e−2·tolerance (|R| e^a/2); the results refer to the
// caller's times. With removed_poles = 0 the paper's plain procedure is used (no shift): it is
// right only while R₁e^a/2 is negligible.
// θ and θ̇ come from one set of evaluations of Θ at Hosono's nodes (they are the same for both:
// hosonoInvertRemovingWithDerivative), so asking for both costs little more than θ alone.
// Accuracy: that of hosonoInvert on a kinked transform (adaptive: the tolerance, typically
// 1e−9 rad reached with k ≲ 2000 for P2's case); error estimates per sample are returned.
// Errors: kInvalidArgument (options, velocity_every < 1, a non-finite or negative t, a tip target
// that is not finite), those of hosonoInvert, kCancelled.

#include <vector>

#include <Eigen/Core>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/arm/tip_trajectory.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/hosono_pair.hpp"
#include "flexteach/laplace/principal_parts.hpp"

namespace flexteach::arm {

struct HubInversionOptions {
  laplace::HosonoOptions ilt;        // a, k, m, adaptive, tolerance, k_max, threads, cancel
  int removed_poles = 3;             // in [0, 40]
  double velocity_tolerance = 1e-6;  // rad/s, adaptive target of the velocity, > 0
  bool angle = true;                 // invert θ (else theta and error_estimate stay 0)
  bool velocity = true;              // invert θ̇ (else velocity stays 0)
  int velocity_every = 1;  // θ̇ only at t[i] with i % velocity_every == 0 (others 0), >= 1
};

struct HubInversion {
  Eigen::VectorXd theta;                        // rad (W_s/l units), at the requested t
  Eigen::VectorXd velocity;                     // rad/s
  Eigen::VectorXd error_estimate;               // rad, of θ
  std::vector<laplace::PrincipalPart> removed;  // of Θ, for the caller's time axis
  int k_reached = 0;
  bool tolerance_met = true;
  double max_error_estimate = 0.0;  // rad
  double shift = 0.0;               // s
};

// t: s, each finite and >= 0 (t = 0 and any internal t <= 0 use the anti-causal parts only).
Result<HubInversion> invertHubAngle(const BeamModel& model, const TipTrajectory& tip,
                                    const std::vector<double>& t,
                                    const HubInversionOptions& options = {});

// Independent check: the residue series of θ (docs/design.md §9.3). With p the inverse of
// 1/(s³G_tip) and W = Σ_j Δa_j e^(−st_j)/s³: θ(t) = Σ_j Δa_j p(t − t_j) (jerk jumps Δj_j: the
// same with 1/(s⁴G_tip), τ³/6 + h₂τ and σ⁴ in place of τ²/2 + h₂ and σ³), where
// p(τ) = τ²/2 + h₂ + Σ_n e^(σ₋τ)/(σ₋³G′(σ₋)) (+ the imaginary zero pair) for τ > 0 and
// p(τ) = −Σ_n e^(σ₊τ)/(σ₊³G′(σ₊)) for τ < 0, over the first `zeros` zero pairs. The series
// converges fast except within ~0.02 s of a switch instant (terms grow like e^(g_n/√2)).
double hubAngleResidueSeries(const BeamModel& model, const TipTrajectory& tip, double t,
                             int zeros = 60);

}  // namespace flexteach::arm
