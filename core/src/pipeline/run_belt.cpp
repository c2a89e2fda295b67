#include "flexteach/pipeline/run_belt.hpp"

#include "flexteach/pipeline/belt_run_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::kSettleHorizon;

const std::vector<double> kSettleTolerances = {1e-3, 1e-4, 1e-5};

bool cancelled(const BeltRunOptions& o) { return o.cancel && o.cancel->load(); }
tl::unexpected<Error> beltCancelled() { return fail(ErrorCode::kCancelled, "run cancelled"); }

// The numeric simulation of one input written straight into a run's series, with what runBelt
// reads of it taken in the same pass (bench/README.md: the separate passes for the torque, the
// load error and each maximum, and the stored stretch and the analytic run's series only read
// for a maximum, were a third of runBelt's time): the same arithmetic as simulateNumeric and
// makeSeries before (τ_M = Kp Kv (u − θ_M) − Kv θ̇_M, with u − θ_M formed against the load to
// keep the stretch), hence the same values.
struct Pass {
  // Inputs.
  const double* r_pos = nullptr;   // the objective, for max |θ_L − r| (null: not wanted)
  const double* ideal = nullptr;   // H·r, for max |θ_L − H·r|
  double* stretch_rate = nullptr;  // θ̇_M − θ̇_L, stored for the spikes (null: not wanted)
  Eigen::Index capture[3] = {-1, -1, -1};  // samples whose stretch is kept
  // Outputs.
  double stretch_at[3] = {0.0, 0.0, 0.0};
  double max_motor_vel = 0.0, max_motor_acc = 0.0, max_torque = 0.0;
  double max_vs_r = 0.0, max_vs_ideal = 0.0;
  double u_min = 0.0, u_max = 0.0;
  double max_pos_vs_analytic = 0.0, max_vel_vs_analytic = 0.0;
  bool finite = true;  // every u_k finite
};

void resizeSeries(BeltSeries& s, Eigen::Index n) {
  for (Eigen::VectorXd* v : {&s.motor_pos, &s.motor_vel, &s.motor_acc, &s.load_pos, &s.load_vel,
                             &s.load_acc, &s.motor_torque, &s.load_error}) {
    v->resize(n);
  }
}

// s.u is the input; the other series are written. `analytic` (kAnalytic) is advanced alongside
// and compared, sample by sample, with positions and velocities (the cross-check).
template <bool kMetrics, bool kAnalytic>
void simulateInto(const simulation::NumericStepper& stepper, simulation::AnalyticStepper* analytic,
                  const belt::BeltParams& p, double D, BeltSeries& s, Pass& pass) {
  const Eigen::Index n = s.u.size();
  resizeSeries(s, n);
  const simulation::NumericStepper step = stepper;  // locals: kept in registers
  simulation::AnalyticStepper an;
  if constexpr (kAnalytic) an = *analytic;
  const double* const u = s.u.data();
  double* const motor_pos = s.motor_pos.data();
  double* const motor_vel = s.motor_vel.data();
  double* const motor_acc = s.motor_acc.data();
  double* const load_pos = s.load_pos.data();
  double* const load_vel = s.load_vel.data();
  double* const load_acc = s.load_acc.data();
  double* const torque = s.motor_torque.data();
  double* const load_error = s.load_error.data();
  double* const stretch_rate = pass.stretch_rate;
  const double* const r_pos = pass.r_pos;
  const double* const ideal = pass.ideal;
  const double kpkv = p.Kp * p.Kv;
  const double kv = p.Kv;
  double max_vel = 0.0, max_acc = 0.0, max_torque = 0.0, max_vs_r = 0.0, max_vs_ideal = 0.0;
  double u_min = n > 0 ? u[0] : 0.0, u_max = u_min;
  double max_pos_an = 0.0, max_vel_an = 0.0;
  bool finite = true;
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double uk = u[k];
    const simulation::NumericStepper::Sample x = step.output(z, uk);
    load_pos[k] = x.load_pos;
    load_vel[k] = x.load_vel;
    motor_pos[k] = x.motor_pos;
    motor_vel[k] = x.motor_vel;
    load_acc[k] = x.load_acc;
    motor_acc[k] = x.motor_acc;
    const double tau = kpkv * ((uk - x.load_pos) - x.stretch) - kv * x.motor_vel;
    torque[k] = tau;
    load_error[k] = x.load_pos - D;
    if (stretch_rate) stretch_rate[k] = x.stretch_rate;
    for (int i = 0; i < 3; ++i) {
      if (k == pass.capture[i]) pass.stretch_at[i] = x.stretch;
    }
    step.advance(z, uk);
    finite &= std::isfinite(uk);
    if constexpr (kMetrics) {
      max_vel = std::max(max_vel, std::abs(x.motor_vel));
      max_acc = std::max(max_acc, std::abs(x.motor_acc));
      max_torque = std::max(max_torque, std::abs(tau));
      max_vs_r = std::max(max_vs_r, std::abs(x.load_pos - r_pos[k]));
      max_vs_ideal = std::max(max_vs_ideal, std::abs(x.load_pos - ideal[k]));
      u_min = std::min(u_min, uk);
      u_max = std::max(u_max, uk);
    }
    if constexpr (kAnalytic) {
      double y[2][2];  // [motor, load][θ, θ̇]
      an.step(uk, y);
      max_pos_an = std::max(
          max_pos_an, std::max(std::abs(x.load_pos - y[1][0]), std::abs(x.motor_pos - y[0][0])));
      max_vel_an = std::max(
          max_vel_an, std::max(std::abs(x.load_vel - y[1][1]), std::abs(x.motor_vel - y[0][1])));
    }
  }
  pass.finite = finite;
  if constexpr (kMetrics) {
    pass.max_motor_vel = max_vel;
    pass.max_motor_acc = max_acc;
    pass.max_torque = max_torque;
    pass.max_vs_r = max_vs_r;
    pass.max_vs_ideal = max_vs_ideal;
    pass.u_min = u_min;
    pass.u_max = u_max;
  }
  if constexpr (kAnalytic) {
    pass.max_pos_vs_analytic = max_pos_an;
    pass.max_vel_vs_analytic = max_vel_an;
  }
}

// The physical state relative to the rest at `position` (BeltResponse::stateRelativeTo) from a
// run's series and the stretch at k.
Eigen::Vector4d stateRelativeTo(const BeltSeries& s, double stretch, Eigen::Index k,
                                double position) {
  const double load = s.load_pos[k] - position;
  return Eigen::Vector4d(load + stretch, s.motor_vel[k], load, s.load_vel[k]);
}

tl::unexpected<Error> nonFiniteU() {
  return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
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
  if (cancelled(options)) return beltCancelled();

  // The closed forms, in one pass over the samples (they share the pole at −γ, whose recursion
  // is then advanced once, exact.cpp): the exact F·r (not for method none), the ideal load H·r,
  // and the closed-form spikes of the ideally compensated load to compare with (load target
  // only). H·r and the spikes without derivatives: those are not used.
  const compensation::Compensator f = compensation::makeCompensator(run.model, cp.gamma, cp.target);
  const bool with_f = method != compensation::Method::kNone;
  const bool with_dev = with_f && cp.target == compensation::Target::kLoad;
  // The exact u's derivatives only for their maxima (not stored).
  std::vector<compensation::ExactRequest> requests{
      {compensation::makeFilter(cp.gamma), false, false}};
  if (with_f) requests.push_back({f, false, method == compensation::Method::kExact});
  if (with_dev) {
    requests.push_back(
        {compensation::makeIdealSpikeFilter(run.project.drive, cp.gamma), false, false});
  }
  auto exact = compensation::exactSamples(requests, r);
  if (!exact) return fail(exact.error());
  run.load_ideal = std::move((*exact)[0].u);
  auto taught = taughtData(f, r, method, with_f ? &(*exact)[1] : nullptr);
  if (!taught) return fail(taught.error());
  std::optional<Eigen::VectorXd> ideal_dev;
  if (with_dev) ideal_dev = std::move((*exact)[2].u);
  exact->clear();  // what remains of the closed forms is no longer needed
  if (cancelled(options)) return beltCancelled();

  // The simulations, each one pass that writes the run's series and takes the metrics (above):
  // the compensated run with the analytic cross-check advanced alongside (not stored), then the
  // uncompensated run (a copy of the compensated one for method none: the same input). The
  // stepper's matrix exponential and the residual projector's eigendecomposition are done once.
  analysis::BeltMetrics& m = run.metrics;
  const Eigen::Index n = r.t.size();
  const auto n_motion = static_cast<Eigen::Index>(std::min<std::size_t>(r.motion_samples, n - 1));
  auto stepper = simulation::NumericStepper::make(run.model, T);
  if (!stepper) return fail(stepper.error());
  std::optional<simulation::AnalyticStepper> analytic;
  if (options.analytic_check) {
    auto a = simulation::AnalyticStepper::make(run.model, T);
    if (!a) return fail(a.error());
    analytic = std::move(*a);  // nullopt: a repeated pole, simulateAnalytic below
  }
  const analysis::ResidualProjector residual = analysis::ResidualProjector::make(run.model);
  BeltSeries& c = run.compensated;
  c.u = std::move(taught->u);
  const Eigen::Index hold = analysis::holdIndex(c.u, D);
  Pass pass;
  pass.r_pos = r.pos.data();
  pass.ideal = run.load_ideal.data();
  Eigen::VectorXd dev(n);  // θ̇_M − θ̇_L, for the spikes
  pass.stretch_rate = dev.data();
  pass.capture[0] = hold;
  pass.capture[1] = n - 1;
  pass.capture[2] = n_motion;
  const belt::BeltParams& drive = run.project.drive;
  if (analytic) {
    simulateInto<true, true>(*stepper, &*analytic, drive, D, c, pass);
  } else {
    simulateInto<true, false>(*stepper, nullptr, drive, D, c, pass);
  }
  if (!pass.finite) return nonFiniteU();
  if (options.analytic_check) {
    if (analytic) {
      m.numerical_vs_analytical_position = pass.max_pos_vs_analytic;
      m.numerical_vs_analytical_velocity = pass.max_vel_vs_analytic;
    } else {
      auto a = simulation::simulateAnalytic(run.model, c.u, T);
      if (!a) return fail(a.error());
      m.numerical_vs_analytical_position =
          std::max((c.load_pos - a->load_pos).cwiseAbs().maxCoeff(),
                   (c.motor_pos - a->motor_pos).cwiseAbs().maxCoeff());
      m.numerical_vs_analytical_velocity =
          std::max((c.load_vel - a->load_vel).cwiseAbs().maxCoeff(),
                   (c.motor_vel - a->motor_vel).cwiseAbs().maxCoeff());
    }
  } else {
    m.numerical_vs_analytical_position = std::numeric_limits<double>::quiet_NaN();
    m.numerical_vs_analytical_velocity = std::numeric_limits<double>::quiet_NaN();
  }
  m.spikes = analysis::findSpikes(r.t, dev, r.switches(), cp.spike_window_gamma / cp.gamma,
                                  ideal_dev ? &*ideal_dev : nullptr);
  ideal_dev.reset();
  dev.resize(0);
  // Residual vibration: once u is constant the belt mode vibrates freely about u's final value.
  m.t_hold = r.t[hold];
  const double u_hold = c.u[n - 1];
  m.residual_vibration_compensated =
      residual.envelope(stateRelativeTo(c, pass.stretch_at[0], hold, u_hold));
  // The state at the end, for the settling check below.
  const double end_envelope =
      residual.envelope(stateRelativeTo(c, pass.stretch_at[1], n - 1, u_hold));
  const double end_stretch = std::abs(pass.stretch_at[1]);
  if (cancelled(options)) return beltCancelled();
  if (!options.uncompensated) {
    m.residual_vibration_uncompensated = std::numeric_limits<double>::quiet_NaN();
  } else if (method == compensation::Method::kNone) {
    run.uncompensated = c;  // u = r already: the same run
    m.residual_vibration_uncompensated =
        residual.envelope(stateRelativeTo(run.uncompensated, pass.stretch_at[2], n_motion, D));
  } else {
    BeltSeries& uc = run.uncompensated;
    uc.u = r.pos;
    Pass plain;
    plain.capture[0] = n_motion;
    simulateInto<false, false>(*stepper, nullptr, drive, D, uc, plain);
    if (!plain.finite) return nonFiniteU();
    m.residual_vibration_uncompensated =
        residual.envelope(stateRelativeTo(uc, plain.stretch_at[0], n_motion, D));
  }
  if (cancelled(options)) return beltCancelled();

  // Metrics.
  m.move_time = r.move_time;
  m.samples = static_cast<std::size_t>(n);
  m.taught_min = pass.u_min;
  m.taught_max = pass.u_max;
  m.taught_max_abs_velocity = taught->max_abs_vel;
  m.taught_max_abs_acceleration = taught->max_abs_acc;
  m.compensation_vs_exact = taught->vs_exact;
  m.motor_max_velocity = pass.max_motor_vel;
  m.motor_max_abs_acceleration = pass.max_motor_acc;
  m.motor_max_abs_torque = pass.max_torque;
  m.load_error_at_end_of_motion = c.load_error[n_motion];
  m.load_final_error = c.load_error[n - 1];
  m.load_max_tracking_error_vs_r = pass.max_vs_r;
  m.load_max_tracking_error_vs_Hr = pass.max_vs_ideal;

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
  // Never a normal-looking report of rounding (belt_run_check.hpp).
  if (auto check = checkBeltRun(run, options); !check) return fail(check.error());
  run.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace flexteach::pipeline
