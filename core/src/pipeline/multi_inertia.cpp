// The configuration-dependent load-inertia study of a belt axis (run_multi.hpp, InertiaStudy).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "multi_support.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline::detail {

namespace {

constexpr int kBisections = 16;

bool passes(const PlantMetrics& m, const MultiRunOptions& o) {
  if (o.residual_threshold) return m.residual_vibration <= *o.residual_threshold;
  return m.residual_vibration <= o.threshold_ratio * m.residual_vibration_uncompensated;
}

// The positions of the study: uniform over the travel plus the table's positions inside it.
std::vector<double> studyPositions(double lo, double hi, const io::LoadInertiaTable& table,
                                   int points) {
  std::vector<double> x;
  for (int i = 0; i < points; ++i) x.push_back(lo + (hi - lo) * i / (points - 1));
  for (double p : table.position) {
    if (p > lo && p < hi) x.push_back(p);
  }
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

// The metrics of `run`'s taught data on each plant (J_L per sample), in parallel.
Result<std::vector<PlantMetrics>> onPlants(const BeltRun& run, const std::vector<double>& J_L,
                                           int threads, const std::atomic<bool>* cancel) {
  std::vector<Result<PlantMetrics>> r(J_L.size(), fail(ErrorCode::kCancelled, ""));
  parallelFor(J_L.size(), threads, [&](std::size_t i) {
    if (cancel && cancel->load()) return;
    belt::BeltParams plant = run.project.drive;
    plant.J_L = J_L[i];
    r[i] = metricsOnPlant(run, plant);
    if (!r[i]) r[i] = fail(r[i].error().withContext("plant with J_L " + formatNumber(J_L[i])));
  });
  std::vector<PlantMetrics> out;
  for (auto& x : r) {
    if (!x) {
      if (x.error().code == ErrorCode::kCancelled) {
        return fail(ErrorCode::kCancelled, "multi-axis run cancelled");
      }
      return fail(x.error());
    }
    out.push_back(*x);
  }
  return out;
}

// Whether every plant passes with the taught data designed at γ.
Result<bool> allPassAt(const io::Project& project, double gamma, const std::vector<double>& J_L,
                       const MultiRunOptions& o, int threads) {
  io::Project p = project;
  p.belt.compensation.gamma = gamma;
  p.belt.motion.settle_time = std::max(p.belt.motion.settle_time, kSettleGammas / gamma);
  BeltRunOptions bo;
  bo.method = o.method;
  if (bo.method.value_or(p.belt.compensation.method) == compensation::Method::kNone) {
    bo.method = compensation::Method::kExact;  // γ means nothing without compensation
  }
  bo.cancel = o.cancel;
  bo.uncompensated = false;  // only the taught data is read (onPlants simulates each plant)
  bo.analytic_check = false;
  auto run = runBelt(p, bo);
  if (!run) return fail(run.error().withContext("γ " + formatNumber(gamma) + " rad/s"));
  auto m = onPlants(*run, J_L, threads, o.cancel);
  if (!m) return fail(m.error());
  return std::all_of(m->begin(), m->end(), [&](const PlantMetrics& x) { return passes(x, o); });
}

// The safe γ: a log scan from the gentlest γ up, the first failure bounding the answer, then a
// bisection between the last passing and the first failing scan γ.
Result<void> searchSafeGamma(const io::Project& project, const BeltRun& run,
                             const std::vector<double>& J_L, const MultiRunOptions& options,
                             int threads, InertiaStudy& s) {
  const GammaRange range = defaultGammaRange(project, run.objective.move_time);
  s.gamma_min = options.gamma_min > 0 ? options.gamma_min : range.min;
  s.gamma_max = options.gamma_max > 0 ? options.gamma_max : range.max;
  if (s.gamma_max <= s.gamma_min) {
    return fail(ErrorCode::kInvalidArgument, "the safe-γ scan range is empty (gamma_min " +
                                                 formatNumber(s.gamma_min) + " rad/s, gamma_max " +
                                                 formatNumber(s.gamma_max) + " rad/s)");
  }
  const int n = options.gamma_points;
  auto scanGamma = [&](int i) {
    return s.gamma_min * std::pow(s.gamma_max / s.gamma_min, static_cast<double>(i) / (n - 1));
  };
  int last_pass = -1;
  for (int i = 0; i < n; ++i) {
    auto ok = allPassAt(project, scanGamma(i), J_L, options, threads);
    if (!ok) return fail(ok.error());
    if (!*ok) break;
    last_pass = i;
  }
  if (last_pass < 0) {
    s.safe_gamma_fails = s.gamma_min;
    s.safe_gamma_reason = "even the gentlest γ of the scan (" + formatNumber(s.gamma_min) +
                          " rad/s) leaves a J_L of the table above the threshold";
    return {};
  }
  if (last_pass == n - 1) {
    s.safe_gamma = s.gamma_max;
    s.safe_gamma_at_scan_edge = true;
    s.safe_gamma_reason = "every γ of the scan passes for every J_L: the top of the scan range";
    return {};
  }
  double lo = scanGamma(last_pass), hi = scanGamma(last_pass + 1);
  for (int k = 0; k < kBisections; ++k) {
    const double mid = std::sqrt(lo * hi);
    auto ok = allPassAt(project, mid, J_L, options, threads);
    if (!ok) return fail(ok.error());
    (*ok ? lo : hi) = mid;
  }
  s.safe_gamma = lo;
  s.safe_gamma_fails = hi;
  s.safe_gamma_reason =
      "the largest γ whose residual stays below the threshold for every J_L "
      "of the table over the travel (bisection between the last passing and "
      "the first failing scan γ)";
  return {};
}

}  // namespace

Result<InertiaStudy> inertiaStudy(const io::Project& project, const BeltRun& run,
                                  const io::LoadInertiaTable& table, const MultiRunOptions& options,
                                  std::vector<Warning>& warnings) {
  InertiaStudy s;
  const double D = project.belt.motion.distance;
  s.position_low = std::min(0.0, D);
  s.position_high = std::max(0.0, D);
  s.nominal_J_L = project.belt.drive.J_L;
  s.gamma = project.belt.compensation.gamma;
  s.threshold_ratio = options.threshold_ratio;
  s.residual_threshold = options.residual_threshold;
  if (s.position_low < table.position.front() || s.position_high > table.position.back()) {
    warnings.push_back({"inertia_table_short",
                        "load_inertia_table covers [" + formatNumber(table.position.front()) +
                            ", " + formatNumber(table.position.back()) +
                            "] rad but the travel is [" + formatNumber(s.position_low) + ", " +
                            formatNumber(s.position_high) +
                            "] rad; J_L is held at the table's end value beyond it"});
  }
  const std::vector<double> x =
      studyPositions(s.position_low, s.position_high, table, options.inertia_points);
  std::vector<double> J_L;
  for (double p : x) J_L.push_back(table.at(p));
  const int threads = studyThreads(options.threads);
  auto m = onPlants(run, J_L, threads, options.cancel);
  if (!m) return fail(m.error());
  s.J_L_min = *std::min_element(J_L.begin(), J_L.end());
  s.J_L_max = *std::max_element(J_L.begin(), J_L.end());
  s.all_within = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const PlantMetrics& pm = (*m)[i];
    InertiaSample smp{
        x[i],           J_L[i],         pm.residual_vibration, pm.residual_vibration_uncompensated,
        pm.final_error, pm.peak_torque, passes(pm, options)};
    s.all_within = s.all_within && smp.within;
    if (!s.samples.empty() && smp.residual_vibration > s.samples[s.worst].residual_vibration) {
      s.worst = s.samples.size();
    }
    s.samples.push_back(smp);
  }
  if (!s.all_within) {
    const InertiaSample& w = s.worstSample();
    warnings.push_back({"inertia_threshold_exceeded",
                        "residual vibration " + formatNumber(w.residual_vibration) +
                            " rad at J_L " + formatNumber(w.J_L) + " kg·m² (position " +
                            formatNumber(w.position) + " rad) exceeds the threshold at γ " +
                            formatNumber(s.gamma) + " rad/s"});
  }
  if (!options.safe_gamma) {
    s.safe_gamma_reason = "not searched";
    return s;
  }
  s.safe_gamma_searched = true;

  if (auto r = searchSafeGamma(project, run, J_L, options, threads, s); !r) return fail(r.error());
  return s;
}

}  // namespace flexteach::pipeline::detail
