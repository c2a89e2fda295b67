// FRF benchmarks (fifth round): the Welch FRF of a 1e6-sample log (the commanded input, two
// measured channels and their ratio), the periodic FRF of a 1e6-sample multisine log, and the
// belt-model fit (identification::fitFrf) on 200 … 2000 lines.
//
// The logs: the paper's belt (resources/examples/paper-belt.json's drive, T = 0.25 ms) driven by
// white Gaussian noise u (σ = 1 mrad; Welch) or a Schroeder multisine (period 8192, the default
// band; periodic), the simulated motor and load positions plus white noise (σ = 1 µrad), all from
// std::mt19937_64 with fixed seeds. Welch: Hann, 4096-sample segments, 50 % overlap, mean detrend.
//
//   bench_frf [Google Benchmark flags]   the benchmarks
//   bench_frf --export PREFIX            for bench/compare/frf_scipy.py: writes the Welch log and
//       FlexTeach's Welch result with its time (median of ≥ 5 calls, ≥ 0.3 s in all):
//       PREFIX.json {n, T, segment, overlap, window, seconds, columns}; PREFIX.log.bin (n × 3
//       float64 row-major: u, motor, load); PREFIX.frf.bin (lines × columns float64 row-major).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/excitation/frf.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/lti/state_space.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace {

using namespace flexteach;
constexpr double kT = 0.25e-3;
constexpr Eigen::Index kLogSamples = 1000000;

template <typename T>
T orDie(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "bench_frf: %s failed: %s\n", what, r.error().message.c_str());
    std::exit(1);
  }
  return std::move(*r);
}

struct Log {
  Eigen::VectorXd u, motor, load;
};

Log simulateLog(const Eigen::VectorXd& u, unsigned seed) {
  const auto model = orDie(belt::makeBeltModel(belt::BeltParams{}), "makeBeltModel");
  const auto y = orDie(simulation::simulateNumeric(model, u, kT), "simulateNumeric");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1e-6);
  Log log{u, y.motor_pos, y.load_pos};
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    log.motor[k] += noise(rng);
    log.load[k] += noise(rng);
  }
  return log;
}

const Log& welchLog() {
  static const Log log = [] {
    std::mt19937_64 rng(20261220);
    std::normal_distribution<double> white(0.0, 1e-3);
    Eigen::VectorXd u(kLogSamples);
    for (Eigen::Index k = 0; k < u.size(); ++k) u[k] = white(rng);
    return simulateLog(u, 7);
  }();
  return log;
}

excitation::WelchParams welchParams() {
  excitation::WelchParams p;
  p.T = kT;
  p.segment_samples = 4096;
  p.overlap = 0.5;
  p.window = excitation::Window::kHann;
  p.detrend = excitation::Detrend::kMean;
  p.ratio = excitation::RatioSpec{};  // load/motor
  return p;
}

excitation::SignalParams multisineParams() {
  const auto model = orDie(belt::makeBeltModel(belt::BeltParams{}), "makeBeltModel");
  const auto band = orDie(excitation::defaultBand(model, kT), "defaultBand");
  excitation::SignalParams p;
  p.T = kT;
  p.amplitude = 0.01;
  p.f_low_hz = band.f_low_hz;
  p.f_high_hz = band.f_high_hz;
  p.period_samples = 8192;
  p.periods = static_cast<int>(kLogSamples / 8192);  // 122 periods: 999,424 samples
  return p;
}

void BM_WelchFrf(benchmark::State& state) {
  const Log& log = welchLog();
  const auto params = welchParams();
  std::size_t lines = 0;
  for (auto _ : state) {
    auto frf = excitation::estimateFrfWelch(params, log.u, {log.motor, log.load});
    if (!frf) state.SkipWithError(frf.error().message.c_str());
    lines = frf ? frf->f_hz.size() : 0;
    benchmark::DoNotOptimize(frf);
  }
  state.SetItemsProcessed(state.iterations() * log.u.size());
  state.counters["N"] = static_cast<double>(log.u.size());
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_WelchFrf)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PeriodicFrf(benchmark::State& state) {
  static const Log log = [] {
    return simulateLog(orDie(excitation::makeSignal(multisineParams()), "makeSignal").e, 11);
  }();
  excitation::PeriodicFrfParams p;
  p.T = kT;
  p.period_samples = 8192;
  p.transient_periods = 1;
  p.ratio = excitation::RatioSpec{};
  std::size_t lines = 0;
  for (auto _ : state) {
    auto frf = excitation::estimateFrfPeriodic(p, log.u, {log.motor, log.load});
    if (!frf) state.SkipWithError(frf.error().message.c_str());
    lines = frf ? frf->f_hz.size() : 0;
    benchmark::DoNotOptimize(frf);
  }
  state.SetItemsProcessed(state.iterations() * log.u.size());
  state.counters["N"] = static_cast<double>(log.u.size());
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_PeriodicFrf)->Unit(benchmark::kMillisecond)->UseRealTime();

// The paper's sampled FRF on n log-spaced lines 1 Hz … 0.45/T, a relative complex error of
// ε = √((1 − γ²)/(2γ²N)) per component (γ² = 0.95, N = 8, fixed seed), delayed 1.5 samples.
identification::FrfData fitData(Eigen::Index n) {
  const belt::BeltParams truth{};
  const auto model = orDie(belt::makeBeltModel(truth), "makeBeltModel");
  const auto d = orDie(lti::discretize(model.physical, kT, lti::Hold::kZoh), "discretize");
  const double gamma2 = 0.95, N = 8;
  const double eps = std::sqrt((1 - gamma2) / (2 * gamma2 * N));
  std::mt19937_64 rng(31);
  std::normal_distribution<double> g(0.0, eps);
  identification::FrfData data;
  data.T = kT;
  data.f_hz.resize(n);
  identification::FrfChannelData motor, load;
  motor.H.resize(n);
  load.H.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(n - 1);
    const double f = std::exp(x * std::log(0.45 / kT));  // 1 Hz … 0.45/T
    const double w = 2 * M_PI * f;
    data.f_hz[i] = f;
    const auto y = orDie(lti::discreteResponse(d, w), "discreteResponse");
    const std::complex<double> delay = std::polar(1.0, -w * 1.5 * kT);
    motor.H[i] = y[0] * delay * std::complex<double>(1 + g(rng), g(rng));
    load.H[i] = y[2] * delay * std::complex<double>(1 + g(rng), g(rng));
  }
  motor.coherence = Eigen::VectorXd::Constant(n, gamma2);
  load.coherence = motor.coherence;
  motor.averages = load.averages = N;
  data.motor = motor;
  data.load = load;
  return data;
}

void BM_FitFrf(benchmark::State& state) {
  const auto data = fitData(state.range(0));
  identification::FitFrfParams p;
  p.initial = belt::BeltParams{};
  p.initial.J_M *= 1.2;
  p.initial.J_L *= 0.8;
  p.initial.K_L *= 1.25;
  p.initial.D_L *= 1.3;
  int evaluations = 0;
  for (auto _ : state) {
    auto r = identification::fitFrf(data, p);
    if (!r) state.SkipWithError(r.error().message.c_str());
    evaluations = r ? r->evaluations : 0;
    benchmark::DoNotOptimize(r);
  }
  state.counters["lines"] = static_cast<double>(state.range(0));
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_FitFrf)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

double medianSeconds(const std::function<void()>& fn) {
  std::vector<double> times;
  double total = 0.0;
  while (times.size() < 5 || total < 0.3) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    times.push_back(dt);
    total += dt;
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

void writeBinary(const std::string& path, const std::vector<double>& v) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 8));
  if (!out) {
    std::fprintf(stderr, "bench_frf: cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

int exportWelch(const std::string& prefix) {
  const Log& log = welchLog();
  const auto params = welchParams();
  const auto run = [&] {
    return excitation::estimateFrfWelch(params, log.u, {log.motor, log.load});
  };
  const auto frf = orDie(run(), "estimateFrfWelch");
  const double seconds = medianSeconds([&] { benchmark::DoNotOptimize(run()); });
  std::vector<double> data;
  data.reserve(static_cast<std::size_t>(log.u.size()) * 3);
  for (Eigen::Index k = 0; k < log.u.size(); ++k) {
    data.insert(data.end(), {log.u[k], log.motor[k], log.load[k]});
  }
  writeBinary(prefix + ".log.bin", data);
  const std::vector<std::string> columns = {"f_hz",    "suu",   "m_h1_re", "m_h1_im", "m_h2_re",
                                            "m_h2_im", "m_coh", "l_h1_re", "l_h1_im", "l_h2_re",
                                            "l_h2_im", "l_coh", "r_h1_re", "r_h1_im", "r_h2_re",
                                            "r_h2_im", "r_coh"};
  std::vector<double> out;
  for (Eigen::Index i = 0; i < frf.f_hz.size(); ++i) {
    out.push_back(frf.f_hz[i]);
    out.push_back(frf.input_psd[i]);
    for (const auto* c : {&frf.channels[0], &frf.channels[1], &*frf.ratio}) {
      out.insert(out.end(), {c->H[i].real(), c->H[i].imag(), c->H2[i].real(), c->H2[i].imag(),
                             c->coherence[i]});
    }
  }
  writeBinary(prefix + ".frf.bin", out);
  const nlohmann::json meta = {{"n", log.u.size()},
                               {"T", kT},
                               {"segment", params.segment_samples},
                               {"overlap", params.overlap},
                               {"window", "hann"},
                               {"detrend", "mean"},
                               {"lines", frf.f_hz.size()},
                               {"seconds", seconds},
                               {"columns", columns}};
  std::ofstream(prefix + ".json") << meta.dump(1) << "\n";
  std::printf("bench_frf: Welch FRF of %ld samples, %ld lines: %.4f s (median)\n",
              static_cast<long>(log.u.size()), static_cast<long>(frf.f_hz.size()), seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--export") return exportWelch(argv[2]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
