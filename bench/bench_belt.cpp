// Belt pipeline benchmarks (issue 8): every stage of runBelt and the whole run for N = 1e3 … 1e7
// samples, and the "limit" kernel (the bare ZOH recursion x ← A_d x + B_d u on the same model).
//
// How N grows: the paper's case (resources/examples/paper-belt.json: 6.28 rad, 24 rad/s,
// 4314 rad/s², settle 0.3 s, γ = 130) with the servo period scaled, T = (T_f + settle)/N, so the
// physical run (0.567 s) is the same at every N and only the sampling is finer: the work per
// sample is the same, and any growth of time per sample would be a non-linear cost.
// Counters: `ns_per_sample` (wall time per sample, from SetItemsProcessed: items_per_second is
// its inverse), `peak_B_per_sample` (largest heap growth during one call, divided by N, measured
// by the malloc interposition of memory_counter.hpp: the output series included), `N`.
// The `paper` variants run the paper's case itself (T = 0.25 ms, N = 2270).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Core>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/lti/state_space.hpp"
#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"
#include "memory_counter.hpp"

namespace {

using namespace flexteach;

template <typename T>
T orDie(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "bench_belt: %s failed: %s\n", what, r.error().message.c_str());
    std::exit(1);
  }
  return std::move(*r);
}

// The paper's project with T chosen so that the run has about n samples (n = 0: the paper's T).
io::Project projectWithSamples(std::int64_t n) {
  io::Project p = io::defaultProject();
  if (n > 0) {
    const auto& m = p.belt.motion;
    const auto move = orDie(
        trajectory::planMove(m.distance, m.v_max, m.a_max, m.T, trajectory::ProfileMode::kExact),
        "planMove");
    p.belt.motion.T = (move.duration() + m.settle_time) / static_cast<double>(n);
  }
  return p;
}

struct Fixture {
  io::Project project;
  trajectory::Trajectory r;
  belt::BeltModel model;
  compensation::Compensator f;
  Eigen::VectorXd u;
};

Fixture makeFixture(std::int64_t n) {
  Fixture fx;
  fx.project = projectWithSamples(n);
  fx.r = orDie(trajectory::planTrajectory(fx.project.belt.motion), "planTrajectory");
  fx.model = orDie(belt::makeBeltModel(fx.project.belt.drive), "makeBeltModel");
  fx.f = compensation::makeCompensator(fx.model, fx.project.belt.compensation.gamma,
                                       fx.project.belt.compensation.target);
  fx.u = orDie(compensation::exactTaughtData(fx.f, fx.r), "exactTaughtData").u;
  return fx;
}

// Runs body once per iteration, records the peak heap growth of the worst iteration.
// One untimed call first (up to N = 1e6): otherwise a call longer than --benchmark_min_time is
// timed once, cold, and the warm-heap rows would measure fresh pages, not the reused heap.
template <typename Body>
void measure(benchmark::State& state, Eigen::Index n, Body&& body) {
  if (n <= 1000002) body();
  std::int64_t peak = 0;
  for (auto _ : state) {
    const flexteach::bench::PeakScope scope;
    body();
    peak = std::max(peak, scope.peak());
  }
  const auto dn = static_cast<double>(n);
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["N"] = dn;
  state.counters["ns_per_sample"] = benchmark::Counter(
      dn * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_B_per_sample"] = static_cast<double>(peak) / dn;
}

void BM_Planner(benchmark::State& state) {
  const io::Project p = projectWithSamples(state.range(0));
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion), "planTrajectory").size());
  measure(state, n, [&] {
    auto r = trajectory::planTrajectory(p.belt.motion);
    benchmark::DoNotOptimize(r);
  });
}

void BM_ExactCompensation(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  measure(state, fx.u.size(), [&] {
    auto u = compensation::exactTaughtData(fx.f, fx.r);
    benchmark::DoNotOptimize(u);
  });
}

void BM_SimulateNumeric(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  measure(state, fx.u.size(), [&] {
    auto y = simulation::simulateNumeric(fx.model, fx.u, fx.r.T);
    benchmark::DoNotOptimize(y);
  });
}

void BM_SimulateAnalytic(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  measure(state, fx.u.size(), [&] {
    auto y = simulation::simulateAnalytic(fx.model, fx.u, fx.r.T);
    benchmark::DoNotOptimize(y);
  });
}

// Spikes, residual vibration and settling on a precomputed response (what runBelt's metrics do).
void BM_SpikeVibrationAnalysis(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  const auto y = orDie(simulation::simulateNumeric(fx.model, fx.u, fx.r.T), "simulateNumeric");
  const double D = fx.r.exact.finalPosition();
  const double gamma = fx.project.belt.compensation.gamma;
  const double window = fx.project.belt.compensation.spike_window_gamma / gamma;
  const auto switches = fx.r.switches();
  const Eigen::VectorXd error = y.load_pos.array() - D;
  measure(state, fx.u.size(), [&] {
    auto spikes = analysis::findSpikes(fx.r.t, y.stretch_rate, switches, window);
    const Eigen::Index hold = analysis::holdIndex(fx.u, D);
    const double env = analysis::residualEnvelope(fx.model, y.stateRelativeTo(hold, D));
    auto settling = analysis::settlingTimes(fx.r.t, error, {1e-3, 1e-4, 1e-5});
    benchmark::DoNotOptimize(spikes);
    benchmark::DoNotOptimize(env);
    benchmark::DoNotOptimize(settling);
  });
}

void BM_RunBelt(benchmark::State& state) {
  const io::Project p = projectWithSamples(state.range(0));
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion), "planTrajectory").size());
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p);
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
}

// runBelt as the studies call it (tuneGamma, compareProfiles' runs without compensation): no
// u = r run, no analytic cross-check (BeltRunOptions).
void BM_RunBeltStudy(benchmark::State& state) {
  const io::Project p = projectWithSamples(state.range(0));
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion), "planTrajectory").size());
  pipeline::BeltRunOptions options;
  options.uncompensated = false;
  options.analytic_check = false;
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p, options);
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
}

// runBelt as `flexteach-cli belt` without --csv calls it (issue 22): metrics only, the run
// streamed in chunks (BeltRunOptions::series = false), O(1) memory in N.
void BM_RunBeltMetrics(benchmark::State& state) {
  const io::Project p = projectWithSamples(state.range(0));
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion, false), "planTrajectory").sample_count);
  pipeline::BeltRunOptions options;
  options.series = false;
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p, options);
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
}

// runBelt on the paper's move as a jerk-limited S-curve (j_max = 2e6 rad/s³, 2.16 ms longer),
// side by side with BM_RunBelt: the closed forms of its jerk jumps are sampled by the same
// recursion as the trapezoid's acceleration jumps (issue 22: within 1.5× per sample).
void BM_RunBeltSCurve(benchmark::State& state) {
  io::Project p = projectWithSamples(state.range(0));
  p.belt.motion.j_max = 2.0e6;
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion, false), "planTrajectory").sample_count);
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p);
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
}

// A sequence of state.range(0) one-step moves (±a_max T², each a triangle of two samples, no
// dwell) at the paper's T, with series (issue 18: 100,000 moves took 19 s when the closed forms
// summed every switch again at each reseed). Items are samples; `moves_per_s` the moves.
void BM_RunBeltMoves(benchmark::State& state) {
  io::Project p = io::defaultProject();
  auto& m = p.belt.motion;
  const double d = m.a_max * m.T * m.T;
  for (std::int64_t i = 0; i < state.range(0); ++i)
    m.moves.push_back({i % 2 ? -d : d, {}, {}, 0.0, {}});
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(m, false), "planTrajectory").sample_count);
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p);
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
  state.counters["moves_per_s"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

// runBelt with the drive changed on every call (K_L alternating by 1e-12 relative), so that the
// per-thread reuse of the model's discretisation, partial fractions and eigendecomposition
// (NumericStepper, AnalyticStepper, ResidualProjector) never applies: a first run's fixed cost.
void BM_RunBeltNewDrive(benchmark::State& state) {
  io::Project p[2] = {projectWithSamples(state.range(0)), projectWithSamples(state.range(0))};
  p[1].belt.drive.K_L *= 1.0 + 1e-12;
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p[0].belt.motion), "planTrajectory").size());
  int i = 0;
  measure(state, n, [&] {
    auto run = pipeline::runBelt(p[i]);
    i = 1 - i;
    if (!run) state.SkipWithError(run.error().message.c_str());
    benchmark::DoNotOptimize(run);
  });
}

// The floor: x ← A_d x + B_d u on the 4 states of the same model (physical A_d, B_d from the
// same exact ZOH discretisation), storing every state (the minimum a simulation must write).
struct LimitSystem {
  Eigen::Matrix4d Ad;
  Eigen::Vector4d Bd;
};
LimitSystem limitSystem(const Fixture& fx) {
  const auto d = orDie(lti::discretize(fx.model.physical, fx.r.T, lti::Hold::kZoh), "discretize");
  return {d.Ad, d.B0};
}

void BM_LimitKernel(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  const LimitSystem s = limitSystem(fx);
  const Eigen::Index n = fx.u.size();
  measure(state, n, [&] {
    Eigen::Matrix<double, 4, Eigen::Dynamic> x(4, n);
    Eigen::Vector4d z = Eigen::Vector4d::Zero();
    for (Eigen::Index k = 0; k < n; ++k) {
      x.col(k) = z;
      z = s.Ad * z + s.Bd * fx.u[k];
    }
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  });
}

// The same recursion keeping only the current state (no output at all): the arithmetic floor.
void BM_LimitKernelNoStore(benchmark::State& state) {
  const Fixture fx = makeFixture(state.range(0));
  const LimitSystem s = limitSystem(fx);
  const Eigen::Index n = fx.u.size();
  measure(state, n, [&] {
    Eigen::Vector4d z = Eigen::Vector4d::Zero();
    for (Eigen::Index k = 0; k < n; ++k) z = s.Ad * z + s.Bd * fx.u[k];
    benchmark::DoNotOptimize(z);
  });
}

// The studies on the paper's belt (issue 22: they compute only what they read), one thread each:
// tune's default scan (41 γ), robustness' K_L grid (41 plants) with 64 Monte Carlo plants, and
// compare-shapers (6 references, 31 K_L plants). peak_B_per_sample: the study's peak heap over
// the paper run's samples.
template <typename Study>
void studyOnPaper(benchmark::State& state, Study&& study) {
  const io::Project p = io::defaultProject();
  const auto n = static_cast<Eigen::Index>(
      orDie(trajectory::planTrajectory(p.belt.motion), "planTrajectory").size());
  measure(state, n, [&] {
    auto out = study(p);
    if (!out) state.SkipWithError(out.error().message.c_str());
    benchmark::DoNotOptimize(out);
  });
}
void BM_TunePaper(benchmark::State& state) {
  pipeline::TuneParams params;
  params.threads = 1;
  studyOnPaper(state, [&](const io::Project& p) { return pipeline::tuneGamma(p, params); });
}
void BM_RobustnessPaper(benchmark::State& state) {
  pipeline::RobustnessParams params;
  params.threads = 1;
  params.monte_carlo = 64;
  studyOnPaper(state, [&](const io::Project& p) { return pipeline::robustness(p, params); });
}
void BM_CompareShapersPaper(benchmark::State& state) {
  studyOnPaper(state, [](const io::Project& p) { return pipeline::compareShapers(p, {}); });
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Arg(10000000);
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
void paper(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Unit(benchmark::kMicrosecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Planner)->Apply(sizes);
BENCHMARK(BM_ExactCompensation)->Apply(sizes);
BENCHMARK(BM_SimulateNumeric)->Apply(sizes);
BENCHMARK(BM_SimulateAnalytic)->Apply(sizes);
BENCHMARK(BM_SpikeVibrationAnalysis)->Apply(sizes);
BENCHMARK(BM_RunBelt)->Apply(sizes);
BENCHMARK(BM_RunBeltStudy)->Apply(sizes);
BENCHMARK(BM_RunBeltMetrics)->Apply(sizes);
BENCHMARK(BM_RunBeltSCurve)->Apply(sizes);
BENCHMARK(BM_RunBeltMoves)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunBeltNewDrive)->Apply(sizes);
BENCHMARK(BM_LimitKernel)->Apply(sizes);
BENCHMARK(BM_LimitKernelNoStore)->Apply(sizes);
BENCHMARK(BM_RunBelt)->Name("BM_RunBelt/paper")->Apply(paper);
BENCHMARK(BM_SimulateNumeric)->Name("BM_SimulateNumeric/paper")->Apply(paper);
BENCHMARK(BM_LimitKernel)->Name("BM_LimitKernel/paper")->Apply(paper);
BENCHMARK(BM_TunePaper)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RobustnessPaper)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CompareShapersPaper)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
