// Inverse Laplace transform and arm benchmarks (issue 8): Hosono's FT per time point for smooth
// pairs (k = 20, m = 15, a = 12, the default estimates included) on 1 and 2 threads; the arm's
// hub-angle inversion at the project's default accuracy (paper-arm.json, paper-arm-payload.json:
// adaptive, tolerance 1e-7, k_max 4096) next to the residue expansion (issue 23's fast path) on
// the same points; the whole runArm by the fast path (the default) and by Hosono's FT at every
// sample (`ilt:1`, the path before issue 23), side by side.
// Counters: `us_per_point` (wall time per time point), `k_reached` for the arm.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/arm/hub_inversion.hpp"
#include "flexteach/arm/residue_expansion.hpp"
#include "flexteach/arm/tip_trajectory.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/pipeline/run_arm.hpp"

namespace {

using namespace flexteach;
using laplace::Complex;

template <typename T>
T orDie(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "bench_laplace: %s failed: %s\n", what, r.error().message.c_str());
    std::exit(1);
  }
  return std::move(*r);
}

io::Project example(std::string_view file) {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == file) return orDie(io::parseProject(e.json), "parseProject");
  }
  std::fprintf(stderr, "bench_laplace: no embedded example %s\n", std::string(file).c_str());
  std::exit(1);
}

void perPoint(benchmark::State& state, std::size_t points) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points));
  state.counters["us_per_point"] = benchmark::Counter(
      static_cast<double>(points) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The smooth pairs of docs/design.md §8 (range(0) selects, range(1) = threads), 1000 points in
// [0.1, 10] s.
laplace::Transform smoothPair(std::int64_t which) {
  switch (which) {
    case 0:
      return [](Complex s) { return 1.0 / (s + 1.0); };  // e^(−t)
    case 1:
      return [](Complex s) { return 1.0 / (s * s + 1.0); };  // sin t
    default:
      return [](Complex s) { return 1.0 / std::sqrt(s); };  // 1/√(πt)
  }
}

void BM_HosonoSmooth(benchmark::State& state) {
  const laplace::Transform F = smoothPair(state.range(0));
  std::vector<double> t(1000);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.1 + 9.9 * static_cast<double>(i) / 999.0;
  laplace::HosonoOptions o;  // a = 12, k = 20, m = 15, estimates on
  o.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    auto r = laplace::hosonoInvert(F, t, o);
    if (!r) state.SkipWithError(r.error().message.c_str());
    benchmark::DoNotOptimize(r);
  }
  perPoint(state, t.size());
}

// θ(t) of the arm at the project's accuracy, on 101 points across the horizon.
void BM_HosonoArm(benchmark::State& state) {
  const io::Project p = example(state.range(0) == 0 ? "paper-arm.json" : "paper-arm-payload.json");
  const auto model = orDie(arm::BeamModel::make(p.arm.arm), "BeamModel::make");
  const auto tip = orDie(arm::tipTrajectory(p.arm.tip_motion, p.arm.arm.l), "tipTrajectory");
  arm::HubInversionOptions o;
  o.ilt.a = p.arm.ilt.a;
  o.ilt.k = p.arm.ilt.k;
  o.ilt.m = p.arm.ilt.m;
  o.ilt.adaptive = p.arm.ilt.adaptive;
  o.ilt.tolerance = p.arm.ilt.tolerance;
  o.ilt.k_max = p.arm.ilt.k_max;
  o.ilt.threads = static_cast<int>(state.range(1));
  o.removed_poles = p.arm.ilt.removed_poles;
  o.velocity = false;
  const double horizon =
      p.arm.tip_motion.delay + p.arm.tip_motion.duration + p.arm.tip_motion.settle_time;
  std::vector<double> t(101);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = horizon * static_cast<double>(i) / 100.0;
  int k = 0;
  for (auto _ : state) {
    auto r = arm::invertHubAngle(model, tip, t, o);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      break;
    }
    k = r->k_reached;
    benchmark::DoNotOptimize(r);
  }
  perPoint(state, t.size());
  state.counters["k_reached"] = k;
}

// θ(t) by the residue expansion on the same 101 points (the expansion set up in every iteration,
// as runArm does).
void BM_FastArm(benchmark::State& state) {
  const io::Project p = example(state.range(0) == 0 ? "paper-arm.json" : "paper-arm-payload.json");
  const auto model = orDie(arm::BeamModel::make(p.arm.arm), "BeamModel::make");
  const auto tip = orDie(arm::tipTrajectory(p.arm.tip_motion, p.arm.arm.l), "tipTrajectory");
  const double horizon =
      p.arm.tip_motion.delay + p.arm.tip_motion.duration + p.arm.tip_motion.settle_time;
  std::vector<double> t(101);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = horizon * static_cast<double>(i) / 100.0;
  arm::FastHubOptions o;
  o.velocity = false;
  for (auto _ : state) {
    auto e = arm::ResidueExpansion::make(model);
    auto r = e ? arm::fastHubAngle(*e, tip, t, o) : Result<arm::FastHub>(tl::unexpected(e.error()));
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(r);
  }
  perPoint(state, t.size());
}

void BM_RunArm(benchmark::State& state) {
  const io::Project p = example(state.range(0) == 0 ? "paper-arm.json" : "paper-arm-payload.json");
  pipeline::ArmRunOptions o;
  o.threads = static_cast<int>(state.range(1));
  o.method = state.range(2) == 1 ? pipeline::ArmRunOptions::Method::kIlt
                                 : pipeline::ArmRunOptions::Method::kFast;
  for (auto _ : state) {
    auto r = pipeline::runArm(p, o);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      break;
    }
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

// range(0): 0 = e^(−t) from 1/(s+1), 1 = sin t, 2 = 1/√(πt); range(1): threads.
BENCHMARK(BM_HosonoSmooth)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->ArgNames({"pair", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// range(0): 0 = paper-arm.json, 1 = paper-arm-payload.json; range(1): threads.
BENCHMARK(BM_HosonoArm)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"payload", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FastArm)->ArgsProduct({{0, 1}})->ArgNames({"payload"})->Unit(benchmark::kMillisecond);
// range(2): 0 = the fast path (default), 1 = Hosono's FT at every sample (before issue 23).
BENCHMARK(BM_RunArm)
    ->ArgsProduct({{0, 1}, {1, 2}, {0, 1}})
    ->ArgNames({"payload", "threads", "ilt"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

BENCHMARK_MAIN();
