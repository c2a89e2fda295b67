#include "flexteach/pipeline/arm_report.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "record_support.hpp"

namespace flexteach::pipeline {

using nlohmann::json;

using detail::finiteOrNull;

namespace {

// The method per region: runs of consecutive samples with the same method.
json methodRegions(const ArmRun& run) {
  static const char* const kNames[] = {"series", "switch_integral", "ilt"};
  json regions = json::array();
  const auto n = run.hub_method.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && run.hub_method[j + 1] == run.hub_method[i]) ++j;
    const auto code =
        static_cast<std::size_t>(std::min<int>(2, std::max<int>(0, run.hub_method[i])));
    regions.push_back({{"from", run.t[static_cast<Eigen::Index>(i)]},
                       {"to", run.t[static_cast<Eigen::Index>(j)]},
                       {"method", kNames[code]},
                       {"samples", j - i + 1}});
    i = j + 1;
  }
  return regions;
}

}  // namespace

json armReport(const ArmRun& run) {
  const ArmMetrics& m = run.metrics;
  json freq = json::array(), zeta = json::array(), part = json::array();
  for (std::size_t i = 0; i < run.modes.size() && i < 5; ++i) {
    freq.push_back(run.modes[i].omega / (2.0 * std::numbers::pi));
    zeta.push_back(run.modes[i].zeta);
    part.push_back(run.modes[i].participation);
  }
  json zeros = json::array(), zeros_lhp = json::array();
  for (const auto& z : run.zeros) {
    zeros.push_back(z.positive);
    zeros_lhp.push_back(z.negative);
  }
  json removed = json::array(), residues = json::array();
  for (const auto& p : run.removed_poles) {
    removed.push_back(p.pole.real());
    residues.push_back(p.residue.real());
  }
  json warnings = json::array();
  for (const auto& w : run.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  const auto wz = run.model.imaginaryZero();
  const bool motor_empty = run.motor.size() == 0;
  return json{
      {"name", run.name},
      {"natural_frequencies_hz", freq},
      {"damping_ratios", zeta},
      {"participation_factors", part},
      {"zeros", zeros},
      {"zeros_lhp", zeros_lhp},
      {"imaginary_zero_rad_s", wz ? json(*wz) : json(nullptr)},
      {"h2", run.model.h2()},
      {"tip",
       {{"profile", std::string(arm::tipProfileName(run.project.tip_motion.profile))},
        {"start", run.tip.start},
        {"end", run.tip.end},
        {"final_value", run.tip.final_value}}},
      {"hub",
       {{"min", m.hub_min},
        {"max", m.hub_max},
        {"min_velocity", m.hub_min_velocity},
        {"max_velocity", m.hub_max_velocity}}},
      {"motor",
       {{"min", motor_empty ? 0.0 : run.motor.minCoeff()},
        {"max", motor_empty ? 0.0 : run.motor.maxCoeff()}}},
      {"swing_back", m.swing_back},
      {"pre_actuation_s", m.pre_actuation_s},
      {"post_actuation_s", m.post_actuation_s},
      {"forward_check_max_error", m.forward_check_max_error},
      {"rigid_input_residual_vibration", m.rigid_input_residual_vibration},
      {"compensated_residual_vibration", m.compensated_residual_vibration},
      {"method",
       {{"name", m.method},
        {"fallback_reason", m.fallback_reason},
        {"regions", methodRegions(run)},
        {"series_samples", m.series_samples},
        {"switch_samples", m.switch_samples},
        {"series_terms", m.series_terms},
        {"series_tail_bound", m.series_tail_bound},
        {"error_estimate", m.fast_error_estimate},
        {"velocity_error_estimate", m.fast_velocity_error}}},
      {"hub_fast_vs_ilt", finiteOrNull(m.hub_fast_vs_ilt)},
      {"hub_fast_vs_ilt_points", m.hub_fast_vs_ilt_points},
      {"hub_fast_vs_ilt_ilt_error_estimate", m.hub_fast_vs_ilt_ilt_error},
      {"ilt",
       {{"a", m.ilt_a},
        {"k", m.ilt_k},
        {"m", m.ilt_m},
        {"removed_poles", removed},
        {"residues", residues},
        {"error_estimate", m.ilt_error_estimate},
        {"tolerance_met", m.ilt_tolerance_met},
        {"shift", m.ilt_shift}}},
      {"samples", run.t.size()},
      {"T", run.T()},
      {"warnings", warnings},
      {"compute_seconds", run.compute_seconds},
  };
}

}  // namespace flexteach::pipeline
