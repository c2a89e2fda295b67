#include "flexteach/pipeline/run_belt.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline {

namespace {

constexpr double kSettleHorizon = 5.0;  // s, how long u is held to measure settling
const std::vector<double> kSettleTolerances = {1e-3, 1e-4, 1e-5};

bool cancelled(const BeltRunOptions& o) { return o.cancel && o.cancel->load(); }
tl::unexpected<Error> cancelError() { return fail(ErrorCode::kCancelled, "run cancelled"); }

// Moves the response's series into the run (copies would double the peak memory of a long run,
// bench/README.md); the stretch and stretch rate stay in r.
BeltSeries makeSeries(const belt::BeltParams& p, Eigen::VectorXd u, simulation::BeltResponse& r,
                      double D) {
  BeltSeries s;
  // τ_M = Kp Kv (u − θ_M) − Kv θ̇_M, with u − θ_M formed against the load to keep the stretch.
  s.motor_torque = p.Kp * p.Kv * ((u - r.load_pos) - r.stretch) - p.Kv * r.motor_vel;
  s.load_error = r.load_pos.array() - D;
  s.u = std::move(u);
  s.motor_pos = std::move(r.motor_pos);
  s.motor_vel = std::move(r.motor_vel);
  s.motor_acc = std::move(r.motor_acc);
  s.load_pos = std::move(r.load_pos);
  s.load_vel = std::move(r.load_vel);
  s.load_acc = std::move(r.load_acc);
  return s;
}

// BeltResponse::stateRelativeTo on a run's series (whose positions and velocities were moved
// out of the response) and the response's stretch.
Eigen::Vector4d stateRelativeTo(const BeltSeries& s, const Eigen::VectorXd& stretch, Eigen::Index k,
                                double position) {
  const double load = s.load_pos[k] - position;
  return Eigen::Vector4d(load + stretch[k], s.motor_vel[k], load, s.load_vel[k]);
}

// The taught data for the chosen method, and max|u − u_exact| for the discrete ones.
struct Taught {
  Eigen::VectorXd u;
  double max_abs_vel = 0.0, max_abs_acc = 0.0;
  std::optional<double> vs_exact;
};

// `exact` is exactTaughtData(f, r) (computed by the caller together with H·r), unused for
// method none.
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
    out.max_abs_vel = exact->u_vel.cwiseAbs().maxCoeff();
    out.max_abs_acc = exact->u_acc.cwiseAbs().maxCoeff();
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

void checkLimits(const trajectory::MotorLimits& lim, const analysis::BeltMetrics& m,
                 std::vector<Warning>& w) {
  if (lim.velocity) {
    const double peak = std::max(m.taught_max_abs_velocity, m.motor_max_velocity);
    if (peak > *lim.velocity) {
      w.push_back(
          {"motor_velocity_limit", "motor velocity " + formatNumber(peak) + " rad/s (taught " +
                                       formatNumber(m.taught_max_abs_velocity) + ", simulated " +
                                       formatNumber(m.motor_max_velocity) + ") exceeds the limit " +
                                       formatNumber(*lim.velocity) + " rad/s"});
    }
  }
  if (lim.acceleration) {
    const double peak = std::max(m.taught_max_abs_acceleration, m.motor_max_abs_acceleration);
    if (peak > *lim.acceleration) {
      w.push_back({"motor_acceleration_limit",
                   "motor acceleration " + formatNumber(peak) + " rad/s² (taught " +
                       formatNumber(m.taught_max_abs_acceleration) + ", simulated " +
                       formatNumber(m.motor_max_abs_acceleration) + ") exceeds the limit " +
                       formatNumber(*lim.acceleration) + " rad/s²"});
    }
  }
  if (lim.torque && m.motor_max_abs_torque > *lim.torque) {
    w.push_back({"motor_torque_limit", "peak motor torque " + formatNumber(m.motor_max_abs_torque) +
                                           " N·m exceeds the limit " + formatNumber(*lim.torque) +
                                           " N·m"});
  }
}

}  // namespace

Result<BeltRun> runBelt(const io::Project& project, const BeltRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (project.kind != io::ProjectKind::kBelt) {
    return fail(ErrorCode::kInvalidArgument, "runBelt needs a belt project, got kind \"" +
                                                 std::string(io::projectKindName(project.kind)) +
                                                 "\"");
  }
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  BeltRun run;
  run.project = project.belt;
  run.name = project.name;
  const compensation::CompensationParams& cp = project.belt.compensation;
  const compensation::Method method = options.method.value_or(cp.method);
  run.project.compensation.method = method;

  auto objective = trajectory::planTrajectory(project.belt.motion);
  if (!objective) return fail(objective.error());
  run.objective = std::move(*objective);
  const trajectory::Trajectory& r = run.objective;
  const double T = r.T;
  const double D = r.exact.finalPosition();
  auto model = belt::makeBeltModel(project.belt.drive);
  if (!model) return fail(model.error());
  run.model = std::move(*model);
  if (cancelled(options)) return cancelError();

  // The closed forms, in one pass over the samples (they share the pole at −γ, whose recursion
  // is then advanced once, exact.cpp): the exact F·r (not for method none), the ideal load H·r,
  // and the closed-form spikes of the ideally compensated load to compare with (load target
  // only). H·r and the spikes without derivatives: those are not used.
  const compensation::Compensator f = compensation::makeCompensator(run.model, cp.gamma, cp.target);
  const bool with_f = method != compensation::Method::kNone;
  const bool with_dev = with_f && cp.target == compensation::Target::kLoad;
  std::vector<compensation::ExactRequest> requests{{compensation::makeFilter(cp.gamma), false}};
  if (with_f) requests.push_back({f, method == compensation::Method::kExact});
  if (with_dev) {
    requests.push_back({compensation::makeIdealSpikeFilter(run.project.drive, cp.gamma), false});
  }
  auto exact = compensation::exactSamples(requests, r);
  if (!exact) return fail(exact.error());
  run.load_ideal = std::move((*exact)[0].u);
  auto taught = taughtData(f, r, method, with_f ? &(*exact)[1] : nullptr);
  if (!taught) return fail(taught.error());
  std::optional<Eigen::VectorXd> ideal_dev;
  if (with_dev) ideal_dev = std::move((*exact)[2].u);
  exact->clear();  // the derivatives of F·r are no longer needed
  if (cancelled(options)) return cancelError();

  // Simulations and metrics, in an order that keeps few series alive at once (the peak memory
  // of a long run, bench/README.md): the analytic run and the spike filter are freed once used,
  // the responses' series are moved into the run.
  analysis::BeltMetrics& m = run.metrics;
  const Eigen::Index n = r.t.size();
  const auto n_motion = static_cast<Eigen::Index>(std::min<std::size_t>(r.motion_samples, n - 1));
  auto numeric = simulation::simulateNumeric(run.model, taught->u, T);
  if (!numeric) return fail(numeric.error());
  {
    auto analytic = simulation::simulateAnalytic(run.model, taught->u, T);
    if (!analytic) return fail(analytic.error());
    m.numerical_vs_analytical_position =
        std::max((numeric->load_pos - analytic->load_pos).cwiseAbs().maxCoeff(),
                 (numeric->motor_pos - analytic->motor_pos).cwiseAbs().maxCoeff());
    m.numerical_vs_analytical_velocity =
        std::max((numeric->load_vel - analytic->load_vel).cwiseAbs().maxCoeff(),
                 (numeric->motor_vel - analytic->motor_vel).cwiseAbs().maxCoeff());
  }
  m.spikes =
      analysis::findSpikes(r.t, numeric->stretch_rate, r.switches(),
                           cp.spike_window_gamma / cp.gamma, ideal_dev ? &*ideal_dev : nullptr);
  ideal_dev.reset();
  numeric->stretch_rate.resize(0);
  run.compensated = makeSeries(run.project.drive, std::move(taught->u), *numeric, D);
  const BeltSeries& c = run.compensated;
  // Residual vibration: once u is constant the belt mode vibrates freely about u's final value.
  const Eigen::Index hold = analysis::holdIndex(c.u, D);
  m.t_hold = r.t[hold];
  const double u_hold = c.u[n - 1];
  m.residual_vibration_compensated =
      analysis::residualEnvelope(run.model, stateRelativeTo(c, numeric->stretch, hold, u_hold));
  // The state at the end, for the settling check below; then the stretch is freed.
  const double end_envelope =
      analysis::residualEnvelope(run.model, stateRelativeTo(c, numeric->stretch, n - 1, u_hold));
  const double end_stretch = std::abs(numeric->stretch[n - 1]);
  numeric->stretch.resize(0);
  if (cancelled(options)) return cancelError();
  {
    auto plain = simulation::simulateNumeric(run.model, r.pos, T);
    if (!plain) return fail(plain.error());
    plain->stretch_rate.resize(0);
    run.uncompensated = makeSeries(run.project.drive, r.pos, *plain, D);
    m.residual_vibration_uncompensated = analysis::residualEnvelope(
        run.model, stateRelativeTo(run.uncompensated, plain->stretch, n_motion, D));
  }
  if (cancelled(options)) return cancelError();

  // Metrics.
  m.move_time = r.move_time;
  m.samples = static_cast<std::size_t>(n);
  m.taught_min = c.u.minCoeff();
  m.taught_max = c.u.maxCoeff();
  m.taught_max_abs_velocity = taught->max_abs_vel;
  m.taught_max_abs_acceleration = taught->max_abs_acc;
  m.compensation_vs_exact = taught->vs_exact;
  m.motor_max_velocity = c.motor_vel.cwiseAbs().maxCoeff();
  m.motor_max_abs_acceleration = c.motor_acc.cwiseAbs().maxCoeff();
  m.motor_max_abs_torque = c.motor_torque.cwiseAbs().maxCoeff();
  m.load_error_at_end_of_motion = c.load_error[n_motion];
  m.load_final_error = c.load_error[n - 1];
  m.load_max_tracking_error_vs_r = (c.load_pos - r.pos).cwiseAbs().maxCoeff();
  m.load_max_tracking_error_vs_Hr = (c.load_pos - run.load_ideal).cwiseAbs().maxCoeff();

  // Settling: hold u for up to kSettleHorizon after the run when the run is too short to tell.
  m.settling = analysis::settlingTimes(r.t, c.load_error, kSettleTolerances);
  const double end_bound = end_envelope + std::abs(c.load_error[n - 1]) + end_stretch;
  if (end_bound > kSettleTolerances.back() * 0.5) {
    auto held = analysis::heldLoadError(run.model, c.u, T, D, kSettleHorizon);
    if (!held) return fail(held.error());
    m.settling = analysis::settlingTimes(held->t, held->error, kSettleTolerances);
  }

  // Warnings.
  std::vector<Warning>& w = run.warnings;
  checkLimits(project.belt.motion.motor_limits, m, w);
  if (hold >= n - 1 && method != compensation::Method::kNone) {
    w.push_back({"taught_data_not_settled",
                 "the taught data is still changing at the end of the run; increase "
                 "motion.settle_time (now " +
                     formatNumber(project.belt.motion.settle_time) + " s)"});
  }
  for (const auto& s : m.settling) {
    if (!s.time) {
      w.push_back({"not_settled", "the load does not settle to " + formatNumber(s.tolerance) +
                                      " rad within " + formatNumber(kSettleHorizon) +
                                      " s after the run"});
    }
  }
  if (run.model.has_belt_mode && run.model.resonance_hz > 0.5 / T) {
    w.push_back({"resonance_above_nyquist",
                 "the belt mode (" + formatNumber(run.model.resonance_hz) +
                     " Hz) lies above the Nyquist frequency of the servo period (" +
                     formatNumber(0.5 / T) + " Hz)"});
  }
  if (cp.target == compensation::Target::kMotor) {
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
  run.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace flexteach::pipeline
