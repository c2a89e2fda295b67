#pragma once
// The arm pipeline (docs/design.md §9): beam model → desired tip trajectory → hub angle by Hosono's
// FT with the right-half-plane poles of 1/G_tip removed → forward check on the modal model →
// metrics. One call, one result object that the GUI, the CLI and the log all read.

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/arm/tip_trajectory.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/laplace/principal_parts.hpp"

namespace flexteach::pipeline {

struct ArmMetrics {
  double hub_min = 0.0, hub_max = 0.0;                    // rad
  double hub_min_velocity = 0.0, hub_max_velocity = 0.0;  // rad/s (min < 0: swing-back)
  double pre_actuation_s = 0.0;   // s, hub moves (|θ| > 1e−3·|final|) before the tip starts
  double post_actuation_s = 0.0;  // s, |θ − final| > 1e−3·|final| after the tip stops
  bool swing_back = false;        // the hub velocity reverses (min velocity < −1e−3·max)
  double forward_check_max_error = 0.0;         // max|tip_forward − target| / |final|
  double rigid_input_residual_vibration = 0.0;  // max|tip_rigid − final|/|final|, t >= end
  double compensated_residual_vibration = 0.0;  // the same for the computed hub angle
  // The inverse Laplace transform as run.
  double ilt_a = 0.0;
  int ilt_k = 0;  // k reached (the largest over the samples)
  int ilt_m = 0;
  bool ilt_tolerance_met = true;
  double ilt_error_estimate = 0.0;  // rad, max over the samples
  double ilt_shift = 0.0;           // s, internal extra delay (hub_inversion.hpp)
  // The method of the hub angle: "residue_series" (the fast path, arm/residue_expansion.hpp:
  // the series where it converges, the imaginary-axis integral at the samples near a switch)
  // or "ilt" (Hosono's FT at every sample; ilt_* above are then of that run, else of the check).
  std::string method = "ilt";
  std::string fallback_reason;       // why the fast path was not used (empty when it was)
  int series_samples = 0;            // samples (of t) from the series alone
  int switch_samples = 0;            // samples with a switch term from the integral
  int series_terms = 0;              // the longest series used (zero pairs)
  double series_tail_bound = 0.0;    // the largest tail bound used (rad per unit Δa)
  double fast_error_estimate = 0.0;  // rad, max over the samples (tail + rounding + quadrature)
  double fast_velocity_error = 0.0;  // rad/s
  // The independent cross-check: max|θ_fast − θ_ilt| [rad] over `hub_fast_vs_ilt_points`
  // samples (NaN when not computed: the fast path was not used), and Hosono's largest error
  // estimate there [rad].
  double hub_fast_vs_ilt = std::numeric_limits<double>::quiet_NaN();
  int hub_fast_vs_ilt_points = 0;
  double hub_fast_vs_ilt_ilt_error = 0.0;
};

struct ArmRun {
  arm::ArmProject project;  // the inputs, as validated
  std::string name;
  arm::BeamModel model;
  arm::TipTrajectory tip;
  std::vector<arm::Mode> modes;                       // the forward-check modes (ilt.modes)
  std::vector<arm::RealZero> zeros;                   // the first ilt.removed_poles + 2 zero pairs
  std::vector<laplace::PrincipalPart> removed_poles;  // σ_n [1/s], R_n of Θ
  // Series on t = kT, k = 0 … N (horizon [0, tip end + settle_time]).
  Eigen::VectorXd t;                      // s
  Eigen::VectorXd tip_target;             // W_s/l (rad), the desired tip trajectory
  Eigen::VectorXd hub, hub_vel, hub_acc;  // rad, rad/s, rad/s² (acc: mean over ±T, see below)
  Eigen::VectorXd motor;                  // rad, gear_ratio · θ
  Eigen::VectorXd tip_forward;            // W_s/l: modal model driven by the computed θ
  Eigen::VectorXd tip_rigid;              // W_s/l: modal model driven by θ = W_s/l (no inversion)
  Eigen::VectorXd hub_error_estimate;     // rad, of θ
  std::vector<char> hub_method;           // per sample: 0 series, 1 switch integral, 2 ilt
  ArmMetrics metrics;
  std::vector<Warning> warnings;
  double compute_seconds = 0.0;
  [[nodiscard]] double T() const { return project.tip_motion.T; }
};

struct ArmRunOptions {
  const std::atomic<bool>* cancel = nullptr;  // checked between stages and chunks: kCancelled
  // Called with a fraction in [0, 1] and the stage name ("model", "inverse", "forward",
  // "metrics"); from the calling thread.
  std::function<void(double, std::string_view)> progress;
  int threads = 2;  // for the inverse Laplace transform, in [1, 64]
  // kFast: the residue expansion where it applies (c = 0), else Hosono's FT (metrics.method
  // and fallback_reason say which); kIlt: Hosono's FT at every sample (the general path).
  enum class Method { kFast, kIlt };
  Method method = Method::kFast;
  // The fast path's cross-check by Hosono's FT (hub_fast_vs_ilt): at about `check_points`
  // samples at least 5 ms from every switch (0: none), or at every sample.
  int check_points = 12;
  bool check_every_sample = false;
};

// Fast path (c = 0, the default): θ and θ̇ from the residue expansion (docs/design.md §9.4), the
// hub error estimate its bound; then the cross-check. General path: Hosono's FT as follows.
// θ(t) is inverted at the samples and at the midpoints (the forward check runs at T/2, so that
// the first-order hold adds < 1e−5), and θ̇(t) at the samples from the same evaluations of the
// transform (one Hosono pass: hosonoInvertWithDerivative); hub_acc is the central difference of the
// velocity, i.e. the exact mean of θ̈ over [t − T, t + T] (θ̈ itself has integrable |t − t_j|^(−1/2)
// singularities at the switch instants of a target with acceleration jumps).
// Errors: kInvalidArgument for a non-arm project or any input error (naming the field),
// kInfeasible when the horizon needs more than 2e5 samples, kCancelled; never throws.
// Warnings: "ill_posed_inverse" (c > 0), "ilt_tolerance_not_met", "lightly_damped_zeros"
// (J_p > 0), "pre_actuation_truncated" / "post_actuation_truncated" (the horizon is too short),
// "plain_procedure" (removed_poles = 0); fast path: "fast_tolerance_not_met" (the error bound
// exceeds ilt.tolerance), "fast_ilt_mismatch" (hub_fast_vs_ilt beyond 10× Hosono's estimate +
// ilt.tolerance).
Result<ArmRun> runArm(const io::Project& project, const ArmRunOptions& options = {});

}  // namespace flexteach::pipeline
