#include "flexteach/pipeline/run_belt.hpp"

#include "flexteach/pipeline/belt_run_check.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <utility>

#include "belt_pass.hpp"
#include "flexteach/analysis/belt_accumulator.hpp"
#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "run_belt_plan.hpp"
#include "run_belt_support.hpp"

namespace flexteach::pipeline {

namespace {
using analysis::kSettleHorizon;
using Index = Eigen::Index;

const std::vector<double> kSettleTolerances = {1e-3, 1e-4, 1e-5};

bool cancelled(const BeltRunOptions& o) { return o.cancel && o.cancel->load(); }
tl::unexpected<Error> beltCancelled() { return fail(ErrorCode::kCancelled, "run cancelled"); }
tl::unexpected<Error> nonFiniteU() {
  return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
}

// Chunk buffers, one column per series (a metrics-only run's storage; with series only the
// stretch and its rate).
struct Scratch {
  Scratch(Index rows, Index cols) : data(rows, cols) {}
  Eigen::MatrixXd data;
  double* col(Index j) { return data.col(j).data(); }
  detail::ChunkSeries series() {
    return {col(0), col(1), col(2), col(3), col(4), col(5), col(6), col(7), col(8), col(9)};
  }
};
detail::ChunkSeries seriesOf(BeltSeries& s, Index k0, double* stretch, double* stretch_rate) {
  return {s.motor_pos.data() + k0,
          s.motor_vel.data() + k0,
          s.motor_acc.data() + k0,
          s.load_pos.data() + k0,
          s.load_vel.data() + k0,
          s.load_acc.data() + k0,
          s.motor_torque.data() + k0,
          s.load_error.data() + k0,
          stretch,
          stretch_rate};
}
void resizeSeries(BeltSeries& s, Index n) {
  for (Eigen::VectorXd* v : {&s.motor_pos, &s.motor_vel, &s.motor_acc, &s.load_pos, &s.load_vel,
                             &s.load_acc, &s.motor_torque, &s.load_error}) {
    v->resize(n);
  }
}

// The inputs of one chunk, indexed k − k0: the objective, u, H·r, the ideal spikes.
struct ChunkInputs {
  const double *r_pos = nullptr, *u = nullptr, *ideal = nullptr, *ideal_dev = nullptr;
};

// What a streamed chunk samples of the closed forms: H·r, u (with its maxima for the exact
// method), the ideal deviation, each into its chunk buffer in y.
std::vector<compensation::ExactResponse::SampleTarget> sampleTargets(
    const detail::Plan& plan, detail::Design& d, std::vector<Eigen::VectorXd>& y) {
  std::vector<compensation::ExactResponse::SampleTarget> targets;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const bool maxima = i == 1 && plan.method == compensation::Method::kExact;
    targets.push_back({&d.responses[i], &y[i], nullptr, nullptr,
                       maxima ? &d.taught.max_abs_vel : nullptr,
                       maxima ? &d.taught.max_abs_acc : nullptr});
  }
  return targets;
}

// t, r, ṙ, r̈ of a chunk at k0: from the chunk's buffers (streamed: pos, vel, acc, t columns) or
// from the stored objective.
std::array<const double*, 4> objectiveOf(const Eigen::MatrixXd& inputs, const ChunkInputs& in) {
  return {inputs.col(3).data(), in.r_pos, inputs.col(1).data(), inputs.col(2).data()};
}
std::array<const double*, 4> objectiveOf(const trajectory::Trajectory& r, Index k0,
                                         const ChunkInputs& in) {
  return {r.t.data() + k0, in.r_pos, r.vel.data() + k0, r.acc.data() + k0};
}

// The chunk BeltRunOptions::chunk_sink sees: `objective` is t, r, ṙ, r̈ at k0 (stored or the
// chunk's buffers), the rest what the chunk's pass read and wrote.
BeltChunk chunkView(Index k0, Index count, const std::array<const double*, 4>& objective,
                    const ChunkInputs& in, const detail::ChunkSeries& s) {
  return {static_cast<std::size_t>(k0),
          static_cast<std::size_t>(count),
          objective[0],
          objective[1],
          objective[2],
          objective[3],
          in.u,
          s.motor_pos,
          s.motor_vel,
          s.motor_acc,
          s.load_pos,
          s.load_vel,
          s.load_acc,
          in.ideal,
          s.motor_torque,
          s.load_error};
}

// The simulations, chunk by chunk, each one pass that writes the run's series (or a chunk's
// scratch) and takes the maxima (belt_pass.hpp), each chunk then fed to the metrics
// accumulator: the compensated run with the analytic cross-check advanced alongside (not
// stored), then the uncompensated run (for method none the compensated one: the same input).
Result<void> simulateRun(const detail::Plan& plan, detail::Design& d, const BeltRunOptions& options,
                         BeltRun& run, detail::Pass& pass,
                         analysis::BeltMetricsAccumulator& measured) {
  const trajectory::Trajectory& r = run.objective;
  const bool stream = plan.stream;
  const Index n = plan.n;
  BeltSeries& c = run.compensated;
  BeltSeries& uc = run.uncompensated;
  const bool with_uc = options.uncompensated && plan.method != compensation::Method::kNone;
  if (!stream) {
    c.u = std::move(d.taught.u);
    resizeSeries(c, n);
    if (with_uc) {
      uc.u = r.pos;
      resizeSeries(uc, n);
    }
  }
  const Index chunk = std::min(n, static_cast<Index>(kBeltChunkSamples));
  const Index cols = stream ? 10 : 2, sc = stream ? 8 : 0;  // sc: the stretch's column
  Scratch own(chunk, cols), plain_scratch(with_uc ? chunk : 0, cols);
  const bool sink = static_cast<bool>(options.chunk_sink);
  Eigen::MatrixXd inputs(stream ? chunk : 0, sink ? 4 : 3);  // the objective's pos, vel, acc (t)
  std::vector<Eigen::VectorXd> y(stream ? d.responses.size() : 0);  // H·r, u, ideal dev
  const auto targets = sampleTargets(plan, d, y);
  detail::Pass plain;
  if (plan.analytic) pass.analytic = *plan.analytic;
  const belt::BeltParams& drive = run.project.drive;
  const double D = plan.D;
  for (Index k0 = 0; k0 < n; k0 += chunk) {
    const Index k1 = std::min(n, k0 + chunk), count = k1 - k0;
    ChunkInputs in;
    if (stream) {
      const auto uk0 = static_cast<std::size_t>(k0), uk1 = static_cast<std::size_t>(k1);
      double* pos = inputs.col(0).data();
      trajectory::sampleTrajectory(r, uk0, uk1, sink ? inputs.col(3).data() : nullptr, pos,
                                   inputs.col(1).data(), inputs.col(2).data());
      in.r_pos = pos;
      compensation::ExactResponse::sampleChunk(
          r, {uk0, uk1, pos, inputs.col(1).data(), inputs.col(2).data()}, targets);
      in.ideal = y[0].data();
      in.u = d.with_f ? y[1].data() : pos;
      in.ideal_dev = d.with_dev ? y[2].data() : nullptr;
    } else {
      in.r_pos = r.pos.data() + k0;
      in.u = c.u.data() + k0;
      in.ideal = run.load_ideal.data() + k0;
      in.ideal_dev = d.ideal_dev ? d.ideal_dev->data() + k0 : nullptr;
    }
    const detail::ChunkSeries s =
        stream ? own.series() : seriesOf(c, k0, own.col(sc), own.col(sc + 1));
    pass.r_pos = in.r_pos;
    pass.ideal = in.ideal;
    if (plan.analytic) {
      detail::simulateChunk<true, true>(plan.stepper, drive, D, count, in.u, s, pass);
    } else {
      detail::simulateChunk<true, false>(plan.stepper, drive, D, count, in.u, s, pass);
    }
    if (!pass.finite) return nonFiniteU();
    measured.add(k0, count, in.u, s.view(), in.ideal_dev);
    if (sink) {
      const auto obj = stream ? objectiveOf(inputs, in) : objectiveOf(r, k0, in);
      if (auto w = options.chunk_sink(chunkView(k0, count, obj, in, s)); !w) return fail(w.error());
    }
    if (with_uc) {
      const detail::ChunkSeries p =
          stream ? plain_scratch.series()
                 : seriesOf(uc, k0, plain_scratch.col(sc), plain_scratch.col(sc + 1));
      detail::simulateChunk<false, false>(plan.stepper, drive, D, count, in.r_pos, p, plain);
      if (!plain.finite) return nonFiniteU();
      measured.addPlain(k0, count, p.view());
    }
    if (cancelled(options)) return beltCancelled();
  }
  return {};
}

// max |numeric − analytic| over positions and velocities: from the pass, or (a repeated pole)
// from simulateAnalytic on the stored run (a streamed run needs the stepper); NaN without the
// check.
Result<void> analyticFigures(const detail::Plan& plan, const BeltRunOptions& options,
                             const detail::Pass& pass, BeltRun& run) {
  analysis::BeltMetrics& m = run.metrics;
  if (!options.analytic_check) {
    m.numerical_vs_analytical_position = std::numeric_limits<double>::quiet_NaN();
    m.numerical_vs_analytical_velocity = std::numeric_limits<double>::quiet_NaN();
  } else if (plan.analytic) {
    m.numerical_vs_analytical_position = pass.max_pos_vs_analytic;
    m.numerical_vs_analytical_velocity = pass.max_vel_vs_analytic;
  } else {
    const BeltSeries& c = run.compensated;
    auto a = simulation::simulateAnalytic(run.model, c.u, plan.T);
    if (!a) return fail(a.error());
    m.numerical_vs_analytical_position =
        std::max((c.load_pos - a->load_pos).cwiseAbs().maxCoeff(),
                 (c.motor_pos - a->motor_pos).cwiseAbs().maxCoeff());
    m.numerical_vs_analytical_velocity =
        std::max((c.load_vel - a->load_vel).cwiseAbs().maxCoeff(),
                 (c.motor_vel - a->motor_vel).cwiseAbs().maxCoeff());
  }
  return {};
}

// The metrics of the pass's maxima and the accumulator's states (settling: settle below).
void fillMetrics(const detail::Plan& plan, const detail::Design& d, const detail::Pass& pass,
                 const analysis::BeltMetricsAccumulator& measured,
                 const analysis::ResidualProjector& residual, const BeltRunOptions& options,
                 BeltRun& run) {
  analysis::BeltMetrics& m = run.metrics;
  m.spikes = measured.spikes();
  // Residual vibration: once u is constant the belt mode vibrates freely about u's final value.
  m.t_hold = static_cast<double>(measured.holdIndex()) * plan.T;
  m.residual_vibration_compensated =
      residual.envelope(analysis::stateRelativeTo(measured.atHold(), d.u_last));
  if (!options.uncompensated) {
    m.residual_vibration_uncompensated = std::numeric_limits<double>::quiet_NaN();
  } else if (plan.method == compensation::Method::kNone) {
    if (!plan.stream) run.uncompensated = run.compensated;  // u = r already: the same run
    m.residual_vibration_uncompensated =
        residual.envelope(analysis::stateRelativeTo(measured.atMotionEnd(), plan.D));
  } else {
    m.residual_vibration_uncompensated =
        residual.envelope(analysis::stateRelativeTo(measured.plainAtMotionEnd(), plan.D));
  }
  m.move_time = run.objective.move_time;
  m.samples = static_cast<std::size_t>(plan.n);
  m.taught_min = pass.u_min;
  m.taught_max = pass.u_max;
  m.taught_max_abs_velocity = d.taught.max_abs_vel;
  m.taught_max_abs_acceleration = d.taught.max_abs_acc;
  m.compensation_vs_exact = d.taught.vs_exact;
  m.motor_max_velocity = pass.max_motor_vel;
  m.motor_max_abs_acceleration = pass.max_motor_acc;
  m.motor_max_abs_torque = pass.max_torque;
  m.load_error_at_end_of_motion = measured.atMotionEnd().load_error;
  m.load_final_error = measured.atEnd().load_error;
  m.load_max_tracking_error_vs_r = pass.max_vs_r;
  m.load_max_tracking_error_vs_Hr = pass.max_vs_ideal;
}

// Settling: u held for kSettleHorizon after the run when the run is too short to tell (a
// streamed run then sets needs_series: the held check needs u).
Result<void> settle(const detail::Plan& plan, const detail::Design& d,
                    const analysis::BeltMetricsAccumulator& measured,
                    const analysis::ResidualProjector& residual, const BeltRunOptions& options,
                    BeltRun& run, bool& needs_series) {
  analysis::BeltMetrics& m = run.metrics;
  m.settling = measured.settling();
  if (!analysis::needsHeldSettling(analysis::settleBound(residual, measured.atEnd(), d.u_last),
                                   kSettleTolerances.back())) {
    return {};
  }
  if (plan.stream) {
    needs_series = true;
    return fail(ErrorCode::kInternal, "a metrics-only run needs its series");
  }
  const std::size_t samples = run.objective.sample_count;
  const auto extra = static_cast<std::size_t>(std::ceil(kSettleHorizon / plan.T));
  if (auto b = detail::checkMemoryBudget(
          estimateBeltRunBytes(samples, plan.effective, plan.method) +
              detail::heldCheckBytes(samples, extra),
          options, plan.T, samples + extra, "holding u for the settling check");
      !b) {
    return fail(b.error());
  }
  auto held = analysis::heldForSettling(run.model, run.compensated.u, plan.T, plan.D);
  if (!held) return fail(held.error());
  m.settling = analysis::settlingTimes(held->t, held->error, kSettleTolerances);
  return {};
}

// plan → design the taught data → simulate and measure → metrics and settling → warnings.
// `needs_series` is set (and an error returned) when a metrics-only run turns out to need its
// series after all: the run does not settle by its end and the held-load check needs u.
Result<BeltRun> runBeltOnce(const io::Project& project, const BeltRunOptions& options,
                            const std::chrono::steady_clock::time_point start, bool& needs_series) {
  BeltRun run;
  auto plan = detail::planRun(project, options, run);
  if (!plan) return fail(plan.error());
  if (cancelled(options)) return beltCancelled();
  auto design = detail::designTaught(*plan, run);
  if (!design) return fail(design.error());
  if (cancelled(options)) return beltCancelled();
  const compensation::CompensationParams& cp = run.project.compensation;
  const trajectory::Trajectory& r = run.objective;
  detail::Pass pass;
  analysis::BeltMetricsAccumulator measured(
      {design->u_last, plan->D, plan->T, plan->n, r.motion_samples, r.switches(),
       cp.spike_window_gamma / cp.gamma, design->with_dev, kSettleTolerances});
  if (auto s = simulateRun(*plan, *design, options, run, pass, measured); !s) {
    return fail(s.error());
  }
  design->ideal_dev.reset();
  if (auto a = analyticFigures(*plan, options, pass, run); !a) return fail(a.error());
  const analysis::ResidualProjector residual = analysis::ResidualProjector::make(run.model);
  fillMetrics(*plan, *design, pass, measured, residual, options, run);
  if (auto s = settle(*plan, *design, measured, residual, options, run, needs_series); !s) {
    return fail(s.error());
  }
  detail::beltWarnings(project, run, static_cast<std::size_t>(measured.holdIndex()),
                       kSettleHorizon);
  // Never a normal-looking report of rounding (belt_run_check.hpp).
  if (auto check = checkBeltRun(run, options); !check) return fail(check.error());
  run.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace

Result<BeltRun> runBelt(const io::Project& project, const BeltRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    bool needs_series = false;
    auto run = runBeltOnce(project, options, start, needs_series);
    if (!run && needs_series) {
      // A metrics-only run that does not settle by its end: the held-load check needs u, so the
      // run is repeated with series (the same metrics bit for bit), and they are dropped.
      BeltRunOptions stored = options;
      stored.series = true;
      run = runBeltOnce(project, stored, start, needs_series);
    }
    if (run && !options.series) {  // also when stored after all (run_belt.hpp): dropped
      run->objective.t = run->objective.pos = run->objective.vel = run->objective.acc =
          Eigen::VectorXd();
      run->load_ideal = Eigen::VectorXd();
      run->compensated = run->uncompensated = BeltSeries();
    }
    return run;
  } catch (const std::bad_alloc&) {
    // The estimate is checked before the large allocations; this is what remains (another
    // process took the memory, or the budget was set above what the machine has).
    const auto& m = project.belt.motion;
    return fail(ErrorCode::kInfeasible,
                "out of memory for the run: motion.T = " + formatNumber(m.T) +
                    " s with motion.settle_time = " + formatNumber(m.settle_time) +
                    " s gives too many samples; use a larger motion.T or a smaller "
                    "--memory-budget than the free memory");
  }
}

}  // namespace flexteach::pipeline
