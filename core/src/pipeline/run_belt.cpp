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
#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "run_belt_support.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::kSettleHorizon;
using Index = Eigen::Index;

const std::vector<double> kSettleTolerances = {1e-3, 1e-4, 1e-5};

bool cancelled(const BeltRunOptions& o) { return o.cancel && o.cancel->load(); }
tl::unexpected<Error> beltCancelled() { return fail(ErrorCode::kCancelled, "run cancelled"); }
tl::unexpected<Error> nonFiniteU() {
  return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
}

// What runBelt reads of the state at one sample once the series are gone.
struct At {
  double load_pos = 0.0, motor_vel = 0.0, load_vel = 0.0, stretch = 0.0, load_error = 0.0;
};
At atSample(const detail::ChunkSeries& s, Index i) {
  return At{s.load_pos[i], s.motor_vel[i], s.load_vel[i], s.stretch[i], s.load_error[i]};
}
// The physical state relative to the rest at `position` (BeltResponse::stateRelativeTo).
Eigen::Vector4d relativeTo(const At& a, double position) {
  const double load = a.load_pos - position;
  return Eigen::Vector4d(load + a.stretch, a.motor_vel, load, a.load_vel);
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
          in.ideal};
}

// `needs_series` is set (and an error returned) when a metrics-only run turns out to need its
// series after all: the run does not settle by its end and the held-load check needs u.
Result<BeltRun> runBeltOnce(const io::Project& project, const BeltRunOptions& options,
                            const std::chrono::steady_clock::time_point start, bool& needs_series) {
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

  // Planned without samples first: the sample count decides the memory (checked below) and
  // whether the run streams.
  auto objective = trajectory::planTrajectory(project.belt.motion, false);
  if (!objective) return fail(objective.error());
  run.objective = std::move(*objective);
  trajectory::Trajectory& r = run.objective;
  const double T = r.T;
  const double D = r.exact.finalPosition();
  const auto n = static_cast<Index>(r.sample_count);
  auto model = belt::makeBeltModel(project.belt.drive);
  if (!model) return fail(model.error());
  run.model = std::move(*model);
  auto stepper = simulation::NumericStepper::make(run.model, T);
  if (!stepper) return fail(stepper.error());
  std::optional<simulation::AnalyticStepper> analytic;
  if (options.analytic_check) {
    auto a = simulation::AnalyticStepper::make(run.model, T);
    if (!a) return fail(a.error());
    analytic = std::move(*a);  // nullopt: a repeated pole, simulateAnalytic below (stored)
  }
  const bool exact_or_none =
      method == compensation::Method::kExact || method == compensation::Method::kNone;
  // Streamed: exact or none, the analytic stepper (or no check), and few enough switches for
  // the chunks' closed forms to equal the whole pass's (compensator.hpp).
  const bool stream = !options.series && exact_or_none && (analytic || !options.analytic_check) &&
                      r.exact.switches().size() <= compensation::kMaxSwitchesForChunks;
  BeltRunOptions effective = options;
  effective.series = !stream;
  if (auto b = detail::checkMemoryBudget(estimateBeltRunBytes(r.sample_count, effective, method),
                                         options, T, r.sample_count, "the run");
      !b) {
    return fail(b.error());
  }
  if (!stream) {
    for (Eigen::VectorXd* v : {&r.t, &r.pos, &r.vel, &r.acc}) v->resize(n);
    trajectory::sampleTrajectory(r, 0, r.sample_count, r.t.data(), r.pos.data(), r.vel.data(),
                                 r.acc.data());
  }
  if (cancelled(options)) return beltCancelled();

  // The closed forms, in one pass over the samples (they share the pole at −γ, whose recursion
  // is then advanced once, exact.cpp): the exact F·r (not for method none), the ideal load H·r,
  // and the closed-form spikes of the ideally compensated load to compare with (load target
  // only). The exact u's derivatives only for their maxima (not stored).
  const compensation::Compensator f = compensation::makeCompensator(run.model, cp.gamma, cp.target);
  const bool with_f = method != compensation::Method::kNone;
  const bool with_dev = with_f && cp.target == compensation::Target::kLoad;
  std::vector<compensation::ExactRequest> requests{
      {compensation::makeFilter(cp.gamma), false, false}};
  if (with_f) requests.push_back({f, false, method == compensation::Method::kExact});
  if (with_dev) {
    requests.push_back(
        {compensation::makeIdealSpikeFilter(run.project.drive, cp.gamma), false, false});
  }
  detail::Taught taught;
  std::optional<Eigen::VectorXd> ideal_dev;
  std::vector<compensation::ExactResponse> responses;  // streamed: sampled chunk by chunk
  double u_last = D;
  if (!stream) {
    auto exact = compensation::exactSamples(requests, r);
    if (!exact) return fail(exact.error());
    run.load_ideal = std::move((*exact)[0].u);
    auto t = detail::taughtData(f, r, method, with_f ? &(*exact)[1] : nullptr);
    if (!t) return fail(t.error());
    taught = std::move(*t);
    if (with_dev) ideal_dev = std::move((*exact)[2].u);
    u_last = taught.u[n - 1];
  } else {
    for (const auto& q : requests) {
      auto resp = compensation::ExactResponse::make(q.f, r.exact);
      if (!resp) return fail(resp.error());
      responses.push_back(std::move(*resp));
    }
    if (with_f) {  // u's last sample, as the full pass forms it (the chunk from a reseed)
      const std::size_t k0 = (r.sample_count - 1) / 64 * 64;
      Eigen::VectorXd pos(n - static_cast<Index>(k0)), vel(pos.size()), acc(pos.size()), y;
      trajectory::sampleTrajectory(r, k0, r.sample_count, nullptr, pos.data(), vel.data(),
                                   acc.data());
      const compensation::ExactResponse::SampleTarget target{&responses[1], &y,      nullptr,
                                                             nullptr,       nullptr, nullptr};
      compensation::ExactResponse::sampleChunk(
          r, {k0, r.sample_count, pos.data(), vel.data(), acc.data()}, {&target, 1});
      u_last = y[y.size() - 1];
    }
    if (!with_f) {
      taught.max_abs_vel = r.peak_velocity;
      taught.max_abs_acc = r.peak_acceleration;
    }
  }
  if (cancelled(options)) return beltCancelled();

  // The simulations, chunk by chunk, each one pass that writes the run's series (or a chunk's
  // scratch) and takes the metrics (belt_pass.hpp): the compensated run with the analytic
  // cross-check advanced alongside (not stored), then the uncompensated run (for method none
  // the compensated one: the same input). What the metrics read of the series is taken from
  // each chunk: the hold index and the states at it, at the end of the motion and at the end,
  // the settling and the spikes.
  analysis::BeltMetrics& m = run.metrics;
  const auto n_motion = static_cast<Index>(std::min<std::size_t>(r.motion_samples, n - 1));
  const analysis::ResidualProjector residual = analysis::ResidualProjector::make(run.model);
  BeltSeries& c = run.compensated;
  BeltSeries& uc = run.uncompensated;
  const bool with_uc = options.uncompensated && method != compensation::Method::kNone;
  if (!stream) {
    c.u = std::move(taught.u);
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
  std::vector<Eigen::VectorXd> y(stream ? responses.size() : 0);  // H·r, u, ideal dev
  std::vector<compensation::ExactResponse::SampleTarget> targets;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const bool maxima = i == 1 && method == compensation::Method::kExact;
    targets.push_back({&responses[i], &y[i], nullptr, nullptr,
                       maxima ? &taught.max_abs_vel : nullptr,
                       maxima ? &taught.max_abs_acc : nullptr});
  }
  detail::Pass pass, plain;
  if (analytic) pass.analytic = *analytic;
  analysis::HoldTracker hold(u_last, D, n);
  analysis::SettlingTracker settling(kSettleTolerances);
  const auto time_of = [T](Index k) { return static_cast<double>(k) * T; };
  analysis::SpikeTracker spikes(r.switches(), cp.spike_window_gamma / cp.gamma, time_of(n - 1),
                                n > 1 ? T : 0.0, with_dev, [&](double x) {
                                  Index lo = 0, hi = n;  // lower_bound on k·T
                                  while (lo < hi) {
                                    const Index mid = lo + (hi - lo) / 2;
                                    if (time_of(mid) < x)
                                      lo = mid + 1;
                                    else
                                      hi = mid;
                                  }
                                  return lo;
                                });
  At at_hold, at_end, at_motion, plain_at_motion;
  const belt::BeltParams& drive = run.project.drive;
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
      in.u = with_f ? y[1].data() : pos;
      in.ideal_dev = with_dev ? y[2].data() : nullptr;
    } else {
      in.r_pos = r.pos.data() + k0;
      in.u = c.u.data() + k0;
      in.ideal = run.load_ideal.data() + k0;
      in.ideal_dev = ideal_dev ? ideal_dev->data() + k0 : nullptr;
    }
    const detail::ChunkSeries s =
        stream ? own.series() : seriesOf(c, k0, own.col(sc), own.col(sc + 1));
    pass.r_pos = in.r_pos;
    pass.ideal = in.ideal;
    if (analytic) {
      detail::simulateChunk<true, true>(*stepper, drive, D, count, in.u, s, pass);
    } else {
      detail::simulateChunk<true, false>(*stepper, drive, D, count, in.u, s, pass);
    }
    if (!pass.finite) return nonFiniteU();
    for (Index k = k0; k < k1; ++k) {
      if (hold.add(k, in.u[k - k0])) at_hold = atSample(s, k - k0);
      settling.add(k, s.load_error[k - k0]);
    }
    if (n - 1 >= k0 && n - 1 < k1) at_end = atSample(s, n - 1 - k0);
    if (n_motion >= k0 && n_motion < k1) at_motion = atSample(s, n_motion - k0);
    spikes.add(k0, k1, time_of, s.stretch_rate, in.ideal_dev);
    if (sink) {
      const std::array<const double*, 4> obj =
          stream ? std::array<const double*, 4>{inputs.col(3).data(), in.r_pos,
                                                inputs.col(1).data(), inputs.col(2).data()}
                 : std::array<const double*, 4>{r.t.data() + k0, in.r_pos, r.vel.data() + k0,
                                                r.acc.data() + k0};
      if (auto w = options.chunk_sink(chunkView(k0, count, obj, in, s)); !w) return fail(w.error());
    }
    if (with_uc) {
      const detail::ChunkSeries p =
          stream ? plain_scratch.series()
                 : seriesOf(uc, k0, plain_scratch.col(sc), plain_scratch.col(sc + 1));
      detail::simulateChunk<false, false>(*stepper, drive, D, count, in.r_pos, p, plain);
      if (!plain.finite) return nonFiniteU();
      if (n_motion >= k0 && n_motion < k1) plain_at_motion = atSample(p, n_motion - k0);
    }
    if (cancelled(options)) return beltCancelled();
  }
  ideal_dev.reset();
  if (options.analytic_check) {
    if (analytic) {
      m.numerical_vs_analytical_position = pass.max_pos_vs_analytic;
      m.numerical_vs_analytical_velocity = pass.max_vel_vs_analytic;
    } else {  // stored (a streamed run needs the stepper)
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
  m.spikes = spikes.result();
  // Residual vibration: once u is constant the belt mode vibrates freely about u's final value.
  m.t_hold = time_of(hold.index());
  m.residual_vibration_compensated = residual.envelope(relativeTo(at_hold, u_last));
  // The state at the end, for the settling check below.
  const double end_envelope = residual.envelope(relativeTo(at_end, u_last));
  const double end_stretch = std::abs(at_end.stretch);
  if (!options.uncompensated) {
    m.residual_vibration_uncompensated = std::numeric_limits<double>::quiet_NaN();
  } else if (method == compensation::Method::kNone) {
    if (!stream) run.uncompensated = c;  // u = r already: the same run
    m.residual_vibration_uncompensated = residual.envelope(relativeTo(at_motion, D));
  } else {
    m.residual_vibration_uncompensated = residual.envelope(relativeTo(plain_at_motion, D));
  }

  // Metrics.
  m.move_time = r.move_time;
  m.samples = static_cast<std::size_t>(n);
  m.taught_min = pass.u_min;
  m.taught_max = pass.u_max;
  m.taught_max_abs_velocity = taught.max_abs_vel;
  m.taught_max_abs_acceleration = taught.max_abs_acc;
  m.compensation_vs_exact = taught.vs_exact;
  m.motor_max_velocity = pass.max_motor_vel;
  m.motor_max_abs_acceleration = pass.max_motor_acc;
  m.motor_max_abs_torque = pass.max_torque;
  m.load_error_at_end_of_motion = at_motion.load_error;
  m.load_final_error = at_end.load_error;
  m.load_max_tracking_error_vs_r = pass.max_vs_r;
  m.load_max_tracking_error_vs_Hr = pass.max_vs_ideal;

  // Settling: hold u for up to kSettleHorizon after the run when the run is too short to tell.
  m.settling = settling.result(n, time_of);
  const double end_bound = end_envelope + std::abs(at_end.load_error) + end_stretch;
  if (end_bound > kSettleTolerances.back() * 0.5) {
    if (stream) {
      needs_series = true;
      return fail(ErrorCode::kInternal, "a metrics-only run needs its series");
    }
    const auto extra = static_cast<std::size_t>(std::ceil(kSettleHorizon / T));
    if (auto b = detail::checkMemoryBudget(estimateBeltRunBytes(r.sample_count, effective, method) +
                                               detail::heldCheckBytes(r.sample_count, extra),
                                           options, T, r.sample_count + extra,
                                           "holding u for the settling check");
        !b) {
      return fail(b.error());
    }
    auto held = analysis::heldLoadError(run.model, c.u, T, D, kSettleHorizon);
    if (!held) return fail(held.error());
    m.settling = analysis::settlingTimes(held->t, held->error, kSettleTolerances);
  }
  detail::beltWarnings(project, run, static_cast<std::size_t>(hold.index()), kSettleHorizon);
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
