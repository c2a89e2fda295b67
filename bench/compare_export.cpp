// Helper of bench/compare/*.py (not a Google Benchmark program; it has its own main): exports the
// same belt model and input that FlexTeach simulates, with FlexTeach's result and its time
// measured in this run, and FlexTeach's Hosono FT on the transforms the mpmath comparison uses.
//
//   compare_export belt OUT_PREFIX N   N = 0: the paper's case (T = 0.25 ms); else the paper's
//                                      run with T = (T_f + settle)/N (as bench_belt)
//     writes OUT_PREFIX.json  {T, n, A (4×4, physical x = [θ_M, θ̇_M, θ_L, θ̇_L]), B, seconds,
//                              seconds_warm_heap}
//            OUT_PREFIX.u.bin  u (n float64, little endian)
//            OUT_PREFIX.x.bin  FlexTeach's simulateNumeric, n×4 row-major [θ_M, θ̇_M, θ_L, θ̇_L]
//   compare_export ilt OUT.json        Hosono (a = 12, k = 20, m = 15, 1 thread) on the pairs
//                                      below at t = 0.5, 1, 2, 4, 8 s: values, estimates, time
// Times are the median of repeated calls (at least 5, at least 0.3 s in all).

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace {

using namespace flexteach;
using laplace::Complex;

template <typename T>
T orDie(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "compare_export: %s failed: %s\n", what, r.error().message.c_str());
    std::exit(1);
  }
  return std::move(*r);
}

// Median wall time of fn() in seconds.
double medianSeconds(const std::function<void()>& fn) {
  std::vector<double> times;
  double total = 0.0;
  while (times.size() < 5 || total < 0.3) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    times.push_back(dt);
    total += dt;
    if (times.size() >= 1000) break;
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

void writeBinary(const std::string& path, const double* data, std::size_t count) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * 8));
  if (!out) {
    std::fprintf(stderr, "compare_export: cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

int exportBelt(const std::string& prefix, long n_wanted) {
  io::Project p = io::defaultProject();
  if (n_wanted > 0) {
    const auto& m = p.belt.motion;
    const auto move = orDie(
        trajectory::planMove(m.distance, m.v_max, m.a_max, m.T, trajectory::ProfileMode::kExact),
        "planMove");
    p.belt.motion.T = (move.duration() + m.settle_time) / static_cast<double>(n_wanted);
  }
  const auto r = orDie(trajectory::planTrajectory(p.belt.motion), "planTrajectory");
  const auto model = orDie(belt::makeBeltModel(p.belt.drive), "makeBeltModel");
  const auto f =
      compensation::makeCompensator(model, p.belt.compensation.gamma, p.belt.compensation.target);
  const Eigen::VectorXd u = orDie(compensation::exactTaughtData(f, r), "exactTaughtData").u;
  simulation::BeltResponse y;
  const auto simulate = [&] {
    y = orDie(simulation::simulateNumeric(model, u, r.T), "simulateNumeric");
  };
  // First with glibc's default heap (every call gets fresh pages for its series), then with a
  // warm heap (freed memory kept, bench/README.md): both are FlexTeach's time, with and without
  // the page-fault cost of new memory, which dominates on this VM.
  const double seconds = medianSeconds(simulate);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  simulate();
  const double seconds_warm = medianSeconds(simulate);
  const Eigen::Index n = u.size();
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> x(n, 4);
  x.col(0) = y.motor_pos;
  x.col(1) = y.motor_vel;
  x.col(2) = y.load_pos;
  x.col(3) = y.load_vel;
  writeBinary(prefix + ".u.bin", u.data(), static_cast<std::size_t>(n));
  writeBinary(prefix + ".x.bin", x.data(), static_cast<std::size_t>(4 * n));
  nlohmann::json j;
  j["T"] = r.T;
  j["n"] = n;
  j["seconds"] = seconds;
  j["seconds_warm_heap"] = seconds_warm;
  j["A"] = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(model.physical.A(i, c));
    j["A"].push_back(row);
  }
  j["B"] = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) j["B"].push_back(model.physical.B[i]);
  std::ofstream(prefix + ".json") << j.dump(1) << "\n";
  return 0;
}

struct Pair {
  const char* name;
  laplace::Transform F;
};

int exportIlt(const std::string& path) {
  const std::vector<Pair> pairs = {
      {"exp", [](Complex s) { return 1.0 / (s + 1.0); }},
      {"sin", [](Complex s) { return 1.0 / (s * s + 1.0); }},
      {"ramp", [](Complex s) { return 1.0 / (s * s); }},
      {"sqrt", [](Complex s) { return 1.0 / std::sqrt(s); }},
      // The same 1/√s without glibc's general complex division (__divdc3, 29 % of the time
      // above, bench/README.md): 1/w = conj(w)/|w|², a division by a real.
      {"sqrt_nodiv",
       [](Complex s) {
         const Complex w = std::sqrt(s);
         return std::conj(w) / std::norm(w);
       }},
      {"damped", [](Complex s) { return 1.0 / ((s + 0.5) * (s + 0.5) + 4.0); }},
  };
  const std::vector<double> t = {0.5, 1.0, 2.0, 4.0, 8.0};
  laplace::HosonoOptions o;
  o.threads = 1;
  nlohmann::json out;
  out["t"] = t;
  out["options"] = {{"a", o.a}, {"k", o.k}, {"m", o.m}, {"threads", o.threads}};
  for (const auto& pair : pairs) {
    laplace::IltResult res;
    const double seconds =
        medianSeconds([&] { res = orDie(laplace::hosonoInvert(pair.F, t, o), "hosonoInvert"); });
    nlohmann::json j;
    std::vector<double> f, est;
    for (const auto& pt : res.points) {
      f.push_back(pt.f);
      est.push_back(pt.error_estimate);
    }
    j["f"] = f;
    j["error_estimate"] = est;
    j["seconds_per_point"] = seconds / static_cast<double>(t.size());
    out["pairs"][pair.name] = j;
  }
  std::ofstream(path) << out.dump(1) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 3 && args[0] == "belt")
    return exportBelt(args[1], std::strtol(args[2].c_str(), nullptr, 10));
  if (args.size() == 2 && args[0] == "ilt") return exportIlt(args[1]);
  std::fprintf(stderr, "usage: compare_export belt OUT_PREFIX N | compare_export ilt OUT.json\n");
  return 2;
}
