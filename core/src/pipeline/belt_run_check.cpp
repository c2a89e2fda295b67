#include "flexteach/pipeline/belt_run_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::pipeline {

namespace {

std::string num(double x) { return formatNumber(x); }

// Fastest and slowest |pole| of the model, rad/s.
std::pair<double, double> poleRange(const belt::BeltModel& model) {
  double fast = 0.0, slow = INFINITY;
  for (const auto& p : model.poles) {
    fast = std::max(fast, std::abs(p));
    slow = std::min(slow, std::abs(p));
  }
  return {fast, slow};
}

}  // namespace

std::string likelyCauseOfBadRun(const BeltRun& run) {
  const io::BeltProject& p = run.project;
  const double T = p.motion.T;
  const double nyquist = 0.5 / T;  // Hz
  // The belt mode beyond what the servo period samples: the stiffness (or the inertias).
  if (run.model.has_belt_mode && run.model.resonance_hz > nyquist) {
    return "drive.K_L = " + num(p.drive.K_L) + " N·m/rad puts the belt resonance at " +
           num(run.model.resonance_hz) + " Hz, above the Nyquist frequency " + num(nyquist) +
           " Hz of motion.T = " + num(T) + " s (lower K_L or T)";
  }
  // The filter pole beyond the servo period: H's lag 4/γ shorter than a sample.
  if (p.compensation.gamma * T > 1.0) {
    return "compensation.gamma = " + num(p.compensation.gamma) +
           " rad/s is faster than the servo period resolves (γ·T = " +
           num(p.compensation.gamma * T) + " with motion.T = " + num(T) + " s; keep γ·T below 1)";
  }
  // An acceleration phase shorter than one servo period.
  if (p.motion.v_max / p.motion.a_max < T) {
    return "motion.a_max = " + num(p.motion.a_max) + " rad/s² reaches v_max in " +
           num(p.motion.v_max / p.motion.a_max) +
           " s, less than one servo period motion.T = " + num(T) + " s";
  }
  const auto [fast, slow] = poleRange(run.model);
  if (fast * T > std::numbers::pi) {
    return "the servo loop (drive.Kp = " + num(p.drive.Kp) + " 1/s, drive.Kv = " + num(p.drive.Kv) +
           " N·m·s/rad) has a pole at " + num(fast) + " rad/s, beyond what motion.T = " + num(T) +
           " s resolves (π/T = " + num(std::numbers::pi / T) + " rad/s)";
  }
  const double move = std::max(run.objective.move_time, T);
  if (slow * move < 1e-6) {
    return "the servo loop (drive.Kp = " + num(p.drive.Kp) + " 1/s, drive.Kv = " + num(p.drive.Kv) +
           " N·m·s/rad) has a pole at " + num(slow) + " rad/s, a time constant of " +
           num(1.0 / slow) + " s against a move of " + num(move) +
           " s: the feed-forward F = H/G_L must undo a loop that barely responds";
  }
  return {};
}

Result<void> checkBeltRun(const BeltRun& run, const BeltRunOptions& options) {
  const analysis::BeltMetrics& m = run.metrics;
  auto failWith = [&](const std::string& what) -> Result<void> {
    const std::string cause = likelyCauseOfBadRun(run);
    return fail(ErrorCode::kNotConverged,
                what + ": the figures are rounding, not the model's; " +
                    (cause.empty() ? std::string("check the fields with extreme values") : cause));
  };
  const std::pair<const char*, double> figures[] = {
      {"the residual vibration", m.residual_vibration_compensated},
      {"the load's final error", m.load_final_error},
      {"the peak motor torque", m.motor_max_abs_torque},
      {"the peak motor velocity", m.motor_max_velocity},
      {"the taught data's peak velocity", m.taught_max_abs_velocity},
      {"the taught data's range", m.taught_max - m.taught_min},
  };
  for (const auto& [name, value] : figures) {
    if (!std::isfinite(value)) return failWith(std::string(name) + " is not finite");
  }
  if (!options.analytic_check) return {};
  // The objective's scale, not the taught data's: a bad run's u is as wrong as its response.
  // A metrics-only run keeps no objective series: then its exact final position.
  const double scale_pos =
      std::max({1.0, std::abs(run.objective.exact.finalPosition()),
                run.objective.pos.size() > 0 ? run.objective.pos.cwiseAbs().maxCoeff() : 0.0});
  const double scale_vel = std::max(1.0, run.objective.peak_velocity);
  const double tol_pos = kCrossCheckRelativeTolerance * scale_pos;
  const double tol_vel = kCrossCheckRelativeTolerance * scale_vel;
  const double dp = m.numerical_vs_analytical_position;
  const double dv = m.numerical_vs_analytical_velocity;
  if (!(dp <= tol_pos) || !(dv <= tol_vel)) {
    return failWith("the numeric and analytic simulations disagree by " + num(dp) + " rad and " +
                    num(dv) + " rad/s (allowed " + num(tol_pos) + " rad, " + num(tol_vel) +
                    " rad/s)");
  }
  return {};
}

}  // namespace flexteach::pipeline
