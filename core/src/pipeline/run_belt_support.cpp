#include "run_belt_support.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flexteach/analysis/motor_limits.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::pipeline {

namespace {

// Doubles per sample alive at runBelt's peak with series (bench/README.md measures 184 B per
// sample): the objective (t, r, ṙ, r̈) 4, H·r 1, the compensated run (u and 8 series) 9, the
// uncompensated one 9, the ideal spikes 1; the discrete methods add the sampled filter's run 2.
constexpr double kObjectiveDoubles = 4, kIdealDoubles = 2, kRunDoubles = 9, kDiscreteDoubles = 2;
// A metrics-only run's chunk buffers: about 40 series of kBeltChunkSamples, plus the rest.
constexpr double kChunkDoubles = 40;
constexpr double kFixedBytes = 4 << 20;

std::string bytesText(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int i = 0;
  while (b >= 1024 && i < 4) {
    b /= 1024;
    ++i;
  }
  return formatNumber(std::round(b * 10) / 10) + " " + unit[i];
}

}  // namespace

double beltMemoryBudget(const BeltRunOptions& options) {
  if (options.memory_budget_bytes > 0) return options.memory_budget_bytes;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::numeric_limits<double>::infinity();
  return kDefaultMemoryFraction * static_cast<double>(pages) * static_cast<double>(page);
}

double estimateBeltRunBytes(std::size_t samples, const BeltRunOptions& options,
                            compensation::Method method) {
  const bool discrete = method == compensation::Method::kZoh ||
                        method == compensation::Method::kFoh ||
                        method == compensation::Method::kTustin;
  const double chunk = kChunkDoubles * 8.0 * static_cast<double>(kBeltChunkSamples) + kFixedBytes;
  if (!options.series && !discrete) return chunk;
  double doubles = kObjectiveDoubles + kIdealDoubles + kRunDoubles;
  if (options.uncompensated) doubles += kRunDoubles;
  if (discrete) doubles += kDiscreteDoubles;
  return doubles * 8.0 * static_cast<double>(samples) + chunk;
}

namespace detail {

double heldCheckBytes(std::size_t samples, std::size_t extra) {
  // u (the run's), the extended u, simulateNumeric's 8 series, t and the error.
  return 8.0 * (static_cast<double>(samples) + 11.0 * static_cast<double>(samples + extra));
}

Result<void> checkMemoryBudget(double bytes, const BeltRunOptions& options, double T,
                               std::size_t samples, const char* what) {
  const double budget = beltMemoryBudget(options);
  if (bytes <= budget) return {};
  const double horizon = T * static_cast<double>(samples > 0 ? samples - 1 : 0);
  return fail(ErrorCode::kInfeasible,
              std::string(what) + " needs about " + bytesText(bytes) + " (" +
                  formatNumber(static_cast<double>(samples)) + " samples: motion.T = " +
                  formatNumber(T) + " s over a horizon of " + formatNumber(horizon) +
                  " s), more than the memory budget of " + bytesText(budget) +
                  "; use a larger motion.T, a shorter motion.settle_time or move, a larger "
                  "--memory-budget, or no --csv (the metrics alone need O(1) memory)");
}

Result<Taught> taughtData(const compensation::Compensator& f, const trajectory::Trajectory& r,
                          compensation::Method method, compensation::TaughtData* exact) {
  Taught out;
  if (method == compensation::Method::kNone) {
    out.u = r.pos;
    out.max_abs_vel = r.peak_velocity;
    out.max_abs_acc = r.peak_acceleration;
    return out;
  }
  if (method == compensation::Method::kExact) {
    out.u = std::move(exact->u);
    out.max_abs_vel = exact->max_abs_vel;
    out.max_abs_acc = exact->max_abs_acc;
    return out;
  }
  const lti::Hold hold = method == compensation::Method::kZoh   ? lti::Hold::kZoh
                         : method == compensation::Method::kFoh ? lti::Hold::kFoh
                                                                : lti::Hold::kTustin;
  auto u = compensation::discreteTaughtData(f, r, hold);
  if (!u) return fail(u.error());
  out.vs_exact = (*u - exact->u).cwiseAbs().maxCoeff();
  out.u = std::move(*u);
  // The sampled sequence is what the servo gets: its peaks by differences.
  const Eigen::VectorXd& v = out.u;
  const Eigen::Index n = v.size();
  for (Eigen::Index k = 1; k < n; ++k) {
    out.max_abs_vel = std::max(out.max_abs_vel, std::abs(v[k] - v[k - 1]) / r.T);
    if (k + 1 < n) {
      out.max_abs_acc =
          std::max(out.max_abs_acc, std::abs(v[k + 1] - 2 * v[k] + v[k - 1]) / (r.T * r.T));
    }
  }
  return out;
}

namespace {

// The run's warnings for analysis::checkMotorLimits' violations.
void checkLimits(const trajectory::MotorLimits& lim, const analysis::BeltMetrics& m,
                 std::vector<Warning>& w) {
  for (const analysis::MotorLimitViolation& v : analysis::checkMotorLimits(lim, m)) {
    switch (v.quantity) {
      case analysis::MotorQuantity::kVelocity:
        w.push_back({"motor_velocity_limit",
                     "motor velocity " + formatNumber(v.value) + " rad/s (taught " +
                         formatNumber(v.taught) + ", simulated " + formatNumber(v.simulated) +
                         ") exceeds the limit " + formatNumber(v.limit) + " rad/s"});
        break;
      case analysis::MotorQuantity::kAcceleration:
        w.push_back({"motor_acceleration_limit",
                     "motor acceleration " + formatNumber(v.value) + " rad/s² (taught " +
                         formatNumber(v.taught) + ", simulated " + formatNumber(v.simulated) +
                         ") exceeds the limit " + formatNumber(v.limit) + " rad/s²"});
        break;
      case analysis::MotorQuantity::kTorque:
        w.push_back({"motor_torque_limit", "peak motor torque " + formatNumber(v.value) +
                                               " N·m exceeds the limit " + formatNumber(v.limit) +
                                               " N·m"});
        break;
    }
  }
}

}  // namespace

void beltWarnings(const io::Project& project, BeltRun& run, std::size_t hold,
                  double settle_horizon) {
  const analysis::BeltMetrics& m = run.metrics;
  const double T = run.objective.T;
  const std::size_t n = run.objective.sample_count;
  const compensation::Method method = run.project.compensation.method;
  std::vector<Warning>& w = run.warnings;
  checkLimits(project.belt.motion.motor_limits, m, w);
  if (hold + 1 >= n && method != compensation::Method::kNone) {
    w.push_back({"taught_data_not_settled",
                 "the taught data is still changing at the end of the run; increase "
                 "motion.settle_time (now " +
                     formatNumber(project.belt.motion.settle_time) + " s)"});
  }
  for (const auto& s : m.settling) {
    if (!s.time) {
      w.push_back({"not_settled", "the load does not settle to " + formatNumber(s.tolerance) +
                                      " rad within " + formatNumber(settle_horizon) +
                                      " s after the run"});
    }
  }
  if (run.model.has_belt_mode && run.model.resonance_hz > 0.5 / T) {
    w.push_back({"resonance_above_nyquist",
                 "the belt mode (" + formatNumber(run.model.resonance_hz) +
                     " Hz) lies above the Nyquist frequency of the servo period (" +
                     formatNumber(0.5 / T) + " Hz)"});
  }
  if (run.project.compensation.target == compensation::Target::kMotor) {
    const belt::BeltParams& p = run.project.drive;
    const double zeta = p.D_L / (2.0 * std::sqrt(p.J_L * p.K_L));
    if (zeta < 0.1) {
      w.push_back({"lightly_damped_zeros",
                   "compensating the motor (F = H/G_M) cancels G_M's zeros, damped only " +
                       formatNumber(zeta) + " at " +
                       formatNumber(std::sqrt(p.K_L / p.J_L) / (2 * std::numbers::pi)) +
                       " Hz: the load will vibrate"});
    }
  }
}

}  // namespace detail
}  // namespace flexteach::pipeline
