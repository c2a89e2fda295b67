#include "flexteach/pipeline/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "flexteach/analysis/motor_limits.hpp"
#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "require_belt.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {

double& field(belt::BeltParams& p, PlantParam which) {
  switch (which) {
    case PlantParam::kKL:
      return p.K_L;
    case PlantParam::kJL:
      return p.J_L;
    case PlantParam::kDL:
      return p.D_L;
    case PlantParam::kJM:
      return p.J_M;
    case PlantParam::kKp:
      return p.Kp;
    case PlantParam::kKv:
      return p.Kv;
  }
  return p.K_L;
}

std::string describe(const std::vector<PlantParam>& which, const std::vector<double>& e) {
  std::string s;
  for (std::size_t i = 0; i < which.size(); ++i) {
    if (i) s += ", ";
    s += std::string(plantParamName(which[i])) + " " + formatNumber(100.0 * e[i]) + " %";
  }
  return s;
}

Result<RobustnessSample> sample(const BeltRun& run, const std::vector<PlantParam>& which,
                                std::vector<double> errors) {
  belt::BeltParams plant = run.project.drive;
  for (std::size_t i = 0; i < which.size(); ++i) field(plant, which[i]) *= 1.0 + errors[i];
  auto m = detail::metricsOnPlant(run, plant);
  if (!m) return fail(m.error().withContext("plant with " + describe(which, errors)));
  RobustnessSample s;
  s.errors = std::move(errors);
  s.residual_vibration = m->residual_vibration;
  s.residual_vibration_uncompensated = m->residual_vibration_uncompensated;
  s.final_error = m->final_error;
  s.spike_height = m->spike_height;
  s.peak_torque = m->peak_torque;
  return s;
}

Percentiles percentiles(std::vector<double> x) {
  Percentiles p;
  if (x.empty()) return p;
  std::sort(x.begin(), x.end());
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(x.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < x.size() ? x[i] * (1 - f) + x[i + 1] * f : x[i];
  };
  p.p50 = at(0.5);
  p.p95 = at(0.95);
  p.max = x.back();
  return p;
}

// The band around the error nearest 0 on a one-parameter grid.
Band band(const std::vector<RobustnessSample>& g, double ratio) {
  std::vector<double> errors, residual, uncompensated;
  for (const RobustnessSample& s : g) {
    errors.push_back(s.errors[0]);
    residual.push_back(s.residual_vibration);
    uncompensated.push_back(s.residual_vibration_uncompensated);
  }
  Band b;
  const auto e = analysis::errorBand(errors, residual, uncompensated, ratio,
                                     analysis::BandEdge::kInterpolated);
  if (!e) return b;
  b.low = e->low;
  b.high = e->high;
  b.low_at_edge = e->low_at_edge;
  b.high_at_edge = e->high_at_edge;
  return b;
}

// The Monte Carlo samples' percentiles and the fraction within the threshold.
void summariseMonteCarlo(double ratio, RobustnessResult& out) {
  std::vector<double> res, fin, spk;
  int within = 0;
  for (const auto& s : out.monte_carlo) {
    res.push_back(s.residual_vibration);
    fin.push_back(std::abs(s.final_error));
    spk.push_back(s.spike_height);
    within += s.within(ratio) ? 1 : 0;
  }
  out.mc_residual = percentiles(std::move(res));
  out.mc_final_error = percentiles(std::move(fin));
  out.mc_spike = percentiles(std::move(spk));
  out.mc_fraction_within =
      static_cast<double>(within) / static_cast<double>(out.monte_carlo.size());
}

}  // namespace

std::string_view plantParamName(PlantParam p) {
  switch (p) {
    case PlantParam::kKL:
      return "K_L";
    case PlantParam::kJL:
      return "J_L";
    case PlantParam::kDL:
      return "D_L";
    case PlantParam::kJM:
      return "J_M";
    case PlantParam::kKp:
      return "Kp";
    case PlantParam::kKv:
      return "Kv";
  }
  return "K_L";
}

Result<PlantParam> parsePlantParam(std::string_view name) {
  for (PlantParam p : kAllPlantParams) {
    if (name == plantParamName(p)) return p;
  }
  return fail(ErrorCode::kInvalidArgument,
              "robustness parameter must be one of K_L, J_L, D_L, J_M, Kp, Kv, got \"" +
                  std::string(name) + "\"");
}

Result<void> RobustnessParams::validate() const {
  if (grid.size() > 2) {
    return fail(ErrorCode::kInvalidArgument,
                "robustness.grid takes at most 2 parameters, got " + std::to_string(grid.size()));
  }
  if (grid.size() == 2 && grid[0] == grid[1]) {
    return fail(ErrorCode::kInvalidArgument,
                "robustness.grid names " + std::string(plantParamName(grid[0])) + " twice");
  }
  if (auto r = requireInRange("robustness.range_low", range_low, -0.9, 10.0, ""); !r) return r;
  if (auto r = requireInRange("robustness.range_high", range_high, -0.9, 10.0, ""); !r) return r;
  if (range_low <= -0.9 || range_high <= range_low) {
    return fail(ErrorCode::kInvalidArgument,
                "robustness range must satisfy -0.9 < low < high, got " + formatNumber(range_low) +
                    " : " + formatNumber(range_high));
  }
  const int max_points = grid.size() == 2 ? 101 : 401;
  if (points < 3 || points > max_points) {
    return fail(ErrorCode::kInvalidArgument, "robustness.points must be in [3, " +
                                                 std::to_string(max_points) + "], got " +
                                                 std::to_string(points));
  }
  if (monte_carlo < 0 || monte_carlo > 100000) {
    return fail(ErrorCode::kInvalidArgument, "robustness.monte_carlo must be in [0, 100000], got " +
                                                 std::to_string(monte_carlo));
  }
  if (monte_carlo > 0 && monte_carlo_params.empty()) {
    return fail(ErrorCode::kInvalidArgument, "robustness.monte_carlo_params is empty");
  }
  if (auto r = requireInRange("robustness.spread", spread, 1e-6, 0.9, ""); !r) return r;
  if (!std::isfinite(threshold_ratio) || threshold_ratio <= 0 || threshold_ratio >= 1) {
    return fail(ErrorCode::kInvalidArgument, "robustness.threshold_ratio must be in (0, 1), got " +
                                                 formatNumber(threshold_ratio));
  }
  if (threads < 0 || threads > 256) {
    return fail(ErrorCode::kInvalidArgument,
                "robustness.threads must be in [0, 256], got " + std::to_string(threads));
  }
  if (grid.empty() && monte_carlo == 0) {
    return fail(ErrorCode::kInvalidArgument,
                "robustness needs a grid parameter or Monte Carlo samples (monte_carlo > 0)");
  }
  return {};
}

Result<RobustnessResult> robustness(const io::Project& project, const RobustnessParams& params,
                                    const StudyProgress& progress,
                                    const std::atomic<bool>* cancel) {
  if (auto k = detail::requireBeltKind(project, "robustness"); !k) return fail(k.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  BeltRunOptions options;
  options.cancel = cancel;
  // No u = r run: metricsOnPlant makes it on every plant, the nominal one included.
  options.uncompensated = false;
  auto run = runBelt(project, options);
  if (!run) return fail(run.error());
  RobustnessResult out;
  out.params = params;
  out.end_time = run->t()[run->t().size() - 1];
  out.settle_time = project.belt.motion.settle_time;
  auto nominal = sample(*run, {}, {});
  if (!nominal) return fail(nominal.error());
  out.nominal = std::move(*nominal);

  // Every plant's errors first (the Monte Carlo draws in order, so the seed alone fixes them),
  // then the simulations in parallel into their own slots.
  struct Job {
    const std::vector<PlantParam>* which;
    std::vector<double> errors;
  };
  std::vector<Job> jobs;
  const int m = params.points;
  auto axis = [&](int j) {
    return params.range_low + (params.range_high - params.range_low) * j / (m - 1);
  };
  if (params.grid.size() == 1) {
    for (int j = 0; j < m; ++j) jobs.push_back({&params.grid, {axis(j)}});
  } else if (params.grid.size() == 2) {
    for (int j = 0; j < m; ++j) {
      for (int k = 0; k < m; ++k) jobs.push_back({&params.grid, {axis(j), axis(k)}});
    }
  }
  const std::size_t n_grid = jobs.size();
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> dist(-params.spread, params.spread);
  for (int i = 0; i < params.monte_carlo; ++i) {
    std::vector<double> e;
    for (std::size_t k = 0; k < params.monte_carlo_params.size(); ++k) e.push_back(dist(rng));
    jobs.push_back({&params.monte_carlo_params, std::move(e)});
  }
  std::vector<Result<RobustnessSample>> results(jobs.size(), fail(ErrorCode::kCancelled, ""));
  std::atomic<int> done{0};
  const int total = static_cast<int>(jobs.size());
  parallelFor(jobs.size(), detail::studyThreads(params.threads), [&](std::size_t i) {
    if (cancel && cancel->load()) return;  // slots stay kCancelled
    results[i] = sample(*run, *jobs[i].which, jobs[i].errors);
    const int d = ++done;
    if (progress) progress(d, total);
  });
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i]) {
      if (results[i].error().code == ErrorCode::kCancelled) {
        return fail(ErrorCode::kCancelled, "robustness study cancelled");
      }
      return fail(results[i].error());
    }
    (i < n_grid ? out.grid : out.monte_carlo).push_back(std::move(*results[i]));
  }
  if (params.grid.size() == 1) out.band = band(out.grid, params.threshold_ratio);
  if (!out.monte_carlo.empty()) summariseMonteCarlo(params.threshold_ratio, out);
  return out;
}

nlohmann::json toJson(const RobustnessResult& r) {
  auto names = [](const std::vector<PlantParam>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (PlantParam p : v) a.push_back(plantParamName(p));
    return a;
  };
  auto sampleJson = [](const RobustnessSample& s) {
    return nlohmann::json{
        {"errors", s.errors},
        {"residual_vibration_rad", s.residual_vibration},
        {"residual_vibration_uncompensated_rad", s.residual_vibration_uncompensated},
        {"final_error_rad", s.final_error},
        {"spike_height_rad_s", s.spike_height},
        {"peak_torque_Nm", s.peak_torque}};
  };
  auto pct = [](const Percentiles& p) {
    return nlohmann::json{{"p50", p.p50}, {"p95", p.p95}, {"max", p.max}};
  };
  nlohmann::json grid = nlohmann::json::array();
  for (const auto& s : r.grid) grid.push_back(sampleJson(s));
  nlohmann::json out = {
      {"grid_params", names(r.params.grid)}, {"range", {r.params.range_low, r.params.range_high}},
      {"points", r.params.points},           {"threshold_ratio", r.params.threshold_ratio},
      {"nominal", sampleJson(r.nominal)},    {"grid", grid},
      {"final_error_at_s", r.end_time},      {"settle_time_s", r.settle_time}};
  if (r.band) {
    auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
    out["band"] = {{"low", opt(r.band->low)},
                   {"high", opt(r.band->high)},
                   {"low_at_range_edge", r.band->low_at_edge},
                   {"high_at_range_edge", r.band->high_at_edge}};
  }
  if (!r.monte_carlo.empty()) {
    out["monte_carlo"] = {{"samples", r.monte_carlo.size()},
                          {"params", names(r.params.monte_carlo_params)},
                          {"spread", r.params.spread},
                          {"seed", r.params.seed},
                          {"residual_vibration_rad", pct(r.mc_residual)},
                          {"abs_final_error_rad", pct(r.mc_final_error)},
                          {"spike_height_rad_s", pct(r.mc_spike)},
                          {"fraction_within_threshold", r.mc_fraction_within}};
  }
  return out;
}

}  // namespace flexteach::pipeline
