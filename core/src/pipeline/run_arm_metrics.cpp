#include "run_arm_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::pipeline::detail {

namespace {

constexpr double kActuationThreshold = 1e-3;  // of |final|

void computeMetrics(ArmRun& run) {
  ArmMetrics& m = run.metrics;
  const double fin = run.tip.final_value, scale = std::abs(fin);
  m.hub_min = run.hub.minCoeff();
  m.hub_max = run.hub.maxCoeff();
  m.hub_min_velocity = run.hub_vel.minCoeff();
  m.hub_max_velocity = run.hub_vel.maxCoeff();
  const double sgn = fin > 0 ? 1.0 : -1.0;
  const double vmin = std::min(sgn * m.hub_min_velocity, sgn * m.hub_max_velocity);
  const double vmax = std::max(sgn * m.hub_min_velocity, sgn * m.hub_max_velocity);
  m.swing_back = vmin < -kActuationThreshold * vmax;
  const double thr = kActuationThreshold * scale;
  const Eigen::Index n = run.t.size();
  m.pre_actuation_s = 0.0;
  for (Eigen::Index k = 0; k < n && run.t[k] < run.tip.start; ++k) {
    if (std::abs(run.hub[k]) > thr) {
      m.pre_actuation_s = run.tip.start - run.t[k];
      break;
    }
  }
  m.post_actuation_s = 0.0;
  for (Eigen::Index k = n - 1; k >= 0 && run.t[k] > run.tip.end; --k) {
    if (std::abs(run.hub[k] - fin) > thr) {
      m.post_actuation_s = run.t[k] - run.tip.end;
      break;
    }
  }
  m.forward_check_max_error = (run.tip_forward - run.tip_target).cwiseAbs().maxCoeff() / scale;
  m.rigid_input_residual_vibration = 0.0;
  m.compensated_residual_vibration = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (run.t[k] < run.tip.end) continue;
    m.rigid_input_residual_vibration =
        std::max(m.rigid_input_residual_vibration, std::abs(run.tip_rigid[k] - fin) / scale);
    m.compensated_residual_vibration =
        std::max(m.compensated_residual_vibration, std::abs(run.tip_forward[k] - fin) / scale);
  }
  if (n > 0 && std::abs(run.hub[0]) > thr) {
    run.warnings.push_back({"pre_actuation_truncated", "the hub already moves at t = 0 (|θ(0)| = " +
                                                           formatNumber(std::abs(run.hub[0])) +
                                                           " rad): increase tip_motion.delay"});
  }
  if (n > 0 && std::abs(run.hub[n - 1] - fin) > thr) {
    run.warnings.push_back({"post_actuation_truncated",
                            "the hub still moves at the end of the horizon: increase "
                            "tip_motion.settle_time"});
  }
}

// The inversion's figures and the warnings about its accuracy and the model.
void inversionMetrics(const arm::HubInversion& angle, ArmRun& run) {
  const arm::ArmProject& p = run.project;
  ArmMetrics& m = run.metrics;
  m.ilt_a = p.ilt.a;
  m.ilt_k = angle.k_reached;  // of θ and θ̇ (fast path: of the check)
  m.ilt_m = p.ilt.m;
  m.ilt_tolerance_met = angle.tolerance_met;
  m.ilt_error_estimate = angle.max_error_estimate;
  m.ilt_shift = angle.shift;
  if (p.arm.c > 0) {
    run.warnings.push_back(
        {"ill_posed_inverse",
         "damping c = " + formatNumber(p.arm.c) +
             " s makes the exact inverse of a target with acceleration jumps ill-posed (1/G_tip "
             "grows like exp(|s|^(1/4))); the result is regularised by the truncation at k = " +
             std::to_string(m.ilt_k) + " terms and depends on it"});
  }
  if (m.method == "ilt" && p.ilt.adaptive && !m.ilt_tolerance_met) {
    run.warnings.push_back(
        {"ilt_tolerance_not_met",
         "the inverse Laplace transform reached k = " + std::to_string(m.ilt_k) +
             " (ilt.k_max) without meeting ilt.tolerance = " + formatNumber(p.ilt.tolerance) +
             " rad; the largest error estimate is " + formatNumber(m.ilt_error_estimate) + " rad"});
  }
  if (m.method != "ilt" && m.fast_error_estimate > p.ilt.tolerance) {
    run.warnings.push_back(
        {"fast_tolerance_not_met",
         "the residue expansion's largest error bound is " + formatNumber(m.fast_error_estimate) +
             " rad, above ilt.tolerance = " + formatNumber(p.ilt.tolerance) + " rad"});
  }
  if (m.method != "ilt" &&
      m.hub_fast_vs_ilt > 10.0 * m.hub_fast_vs_ilt_ilt_error + p.ilt.tolerance) {
    run.warnings.push_back(
        {"fast_ilt_mismatch", "the residue expansion and Hosono's FT differ by " +
                                  formatNumber(m.hub_fast_vs_ilt) +
                                  " rad, beyond Hosono's error estimate " +
                                  formatNumber(m.hub_fast_vs_ilt_ilt_error) + " rad"});
  }
  if (auto wz = run.model.imaginaryZero()) {
    run.warnings.push_back(
        {"lightly_damped_zeros",
         "J_p > 0 puts an undamped zero pair of G_tip at ±j" + formatNumber(*wz) +
             " rad/s: the exact hub angle keeps oscillating at that frequency after the tip "
             "stops"});
  }
  if (p.ilt.removed_poles == 0) {
    run.warnings.push_back({"plain_procedure",
                            "ilt.removed_poles = 0: the right-half-plane poles of 1/G_tip are "
                            "not removed; the result is right only while R_1 e^a/2 is "
                            "negligible (docs/design.md §9.3)"});
  }
}

}  // namespace

void armMetrics(const arm::HubInversion& angle, ArmRun& run) {
  inversionMetrics(angle, run);
  computeMetrics(run);
}

}  // namespace flexteach::pipeline::detail
