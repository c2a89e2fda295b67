#include "flexteach/pipeline/study_records.hpp"

#include <limits>
#include <nlohmann/json.hpp>

namespace flexteach::pipeline {

namespace {

template <typename T, typename F>
void addItemSeries(storage::RunRecord& r, const std::string& name, const std::string& unit,
                   const std::vector<T>& items, F value) {
  storage::Series s{name, unit, 0.0, 0.0, {}};
  s.values.reserve(items.size());
  for (const auto& x : items) s.values.push_back(value(x));
  r.series.push_back(std::move(s));
}

storage::RunRecord base(const io::Project& project, std::string kind) {
  storage::RunRecord r;
  r.kind = std::move(kind);
  r.name = project.name;
  r.project_json = io::serializeProject(project);
  return r;
}

}  // namespace

storage::RunRecord tuneRecord(const io::Project& project, const TuneResult& result) {
  storage::RunRecord r = base(project, "tune");
  nlohmann::json j = toJson(result);
  r.parameters = {{"tolerance_rad", j["tolerance_rad"]},
                  {"gamma_min_rad_s", j["gamma_min_rad_s"]},
                  {"gamma_max_rad_s", j["gamma_max_rad_s"]},
                  {"margin", j["margin"]},
                  {"limits", j["limits"]}};
  j.erase("scan");
  j.erase("refinement");
  r.metrics = std::move(j);
  r.status = result.recommended ? storage::RunStatus::kOk : storage::RunStatus::kWarnings;
  const auto& s = result.scan;
  addItemSeries(r, "gamma", "rad/s", s, [](const TunePoint& p) { return p.gamma; });
  addItemSeries(r, "settling_time", "s", s, [](const TunePoint& p) {
    return p.settling_time.value_or(std::numeric_limits<double>::quiet_NaN());
  });
  addItemSeries(r, "peak_torque", "N·m", s, [](const TunePoint& p) { return p.peak_torque; });
  addItemSeries(r, "peak_torque_rate", "N·m/s", s,
                [](const TunePoint& p) { return p.peak_torque_rate; });
  addItemSeries(r, "taught_peak_velocity", "rad/s", s,
                [](const TunePoint& p) { return p.taught_peak_velocity; });
  addItemSeries(r, "taught_peak_acceleration", "rad/s²", s,
                [](const TunePoint& p) { return p.taught_peak_acceleration; });
  addItemSeries(r, "spike_height", "rad/s", s, [](const TunePoint& p) { return p.spike_height; });
  addItemSeries(r, "feasible", "", s, [](const TunePoint& p) { return p.feasible() ? 1.0 : 0.0; });
  return r;
}

storage::RunRecord robustnessRecord(const io::Project& project, const RobustnessResult& result) {
  storage::RunRecord r = base(project, "robustness");
  nlohmann::json j = toJson(result);
  r.parameters = {{"grid_params", j["grid_params"]},
                  {"range", j["range"]},
                  {"points", j["points"]},
                  {"threshold_ratio", j["threshold_ratio"]},
                  {"monte_carlo", result.params.monte_carlo},
                  {"spread", result.params.spread},
                  {"seed", result.params.seed}};
  j.erase("grid");
  r.metrics = std::move(j);
  if (result.params.grid.size() == 1) {
    const auto& g = result.grid;
    addItemSeries(r, "error", "", g, [](const RobustnessSample& x) { return x.errors[0]; });
    addItemSeries(r, "residual_vibration", "rad", g,
                  [](const RobustnessSample& x) { return x.residual_vibration; });
    addItemSeries(r, "residual_vibration_uncompensated", "rad", g,
                  [](const RobustnessSample& x) { return x.residual_vibration_uncompensated; });
    addItemSeries(r, "final_error", "rad", g,
                  [](const RobustnessSample& x) { return x.final_error; });
    addItemSeries(r, "spike_height", "rad/s", g,
                  [](const RobustnessSample& x) { return x.spike_height; });
  }
  if (!result.monte_carlo.empty()) {
    addItemSeries(r, "mc_residual_vibration", "rad", result.monte_carlo,
                  [](const RobustnessSample& x) { return x.residual_vibration; });
  }
  return r;
}

storage::RunRecord shaperComparisonRecord(const io::Project& project,
                                          const ShaperComparison& comparison) {
  storage::RunRecord r = base(project, "shapers");
  r.parameters = {{"tolerance_rad", comparison.params.tolerance},
                  {"robustness_range", comparison.params.robustness_range},
                  {"threshold_ratio", comparison.params.threshold_ratio}};
  r.metrics = toJson(comparison);
  return r;
}

storage::RunRecord profileComparisonRecord(const io::Project& project,
                                           const ProfileComparison& comparison) {
  storage::RunRecord r = base(project, "profiles");
  r.parameters = {{"tolerance_rad", comparison.params.tolerance},
                  {"j_max", comparison.params.j_max.value_or(0.0)},
                  {"j_max_source", comparison.j_max_source}};
  r.metrics = toJson(comparison);
  return r;
}

}  // namespace flexteach::pipeline
