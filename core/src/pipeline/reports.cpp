#include "flexteach/pipeline/reports.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace flexteach::pipeline {

using nlohmann::json;

json planReport(const trajectory::Trajectory& tr) {
  json switches = json::array();
  for (const auto& s : tr.switches()) switches.push_back(s.t);
  json moves = json::array();
  for (const auto& m : tr.moves) {
    moves.push_back({{"distance", m.distance},
                     {"t_start", m.t_start},
                     {"duration", m.duration()},
                     {"kind", std::string(trajectory::profileKindName(m.kind))},
                     {"t_a", m.t_a},
                     {"t_c", m.t_c},
                     {"acceleration", m.acceleration},
                     {"peak_velocity", m.peak_velocity},
                     {"t_j", m.t_j},
                     {"jerk", m.jerk}});
  }
  return json{{"move_time", tr.move_time},
              {"samples", tr.size()},
              {"motion_samples", tr.motion_samples},
              {"T", tr.T},
              {"kind", std::string(trajectory::profileKindName(tr.kind))},
              {"peak_velocity", tr.peak_velocity},
              {"peak_acceleration", tr.peak_acceleration},
              {"peak_jerk", tr.peak_jerk},
              {"switch_times", switches},
              {"moves", moves}};
}

namespace {
json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
}  // namespace

json beltReport(const BeltRun& run) {
  const analysis::BeltMetrics& m = run.metrics;
  json poles = json::array();
  for (const auto& p : run.model.poles) poles.push_back({p.real(), p.imag()});
  json spikes = json::array();
  for (const auto& s : m.spikes) {
    spikes.push_back({{"switch_time", s.switch_time},
                      {"last_switch_time", s.last_switch_time},
                      {"switch_count", s.switch_count},
                      {"delta_a", s.delta_a},
                      {"peak", s.peak},
                      {"t_peak", s.t_peak},
                      {"max", s.max},
                      {"t_max", s.t_max},
                      {"min", s.min},
                      {"t_min", s.t_min},
                      {"peak_to_peak", s.peak_to_peak},
                      {"predicted_peak", optionalNumber(s.predicted_peak)}});
  }
  json settling = json::object();
  for (const auto& s : m.settling) {
    char key[16];
    std::snprintf(key, sizeof key, "%.0e", s.tolerance);
    settling[key] = s.time ? json(*s.time) : json("not settled");
  }
  json warnings = json::array();
  for (const auto& w : run.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  const auto& cp = run.project.compensation;
  return json{
      {"name", run.name},
      {"poles", poles},
      {"resonance_hz", run.model.has_belt_mode ? json(run.model.resonance_hz) : json(nullptr)},
      {"resonance_zeta", run.model.has_belt_mode ? json(run.model.resonance_zeta) : json(nullptr)},
      {"move_time", m.move_time},
      {"samples", m.samples},
      {"T", run.objective.T},
      {"objective",
       {{"kind", std::string(trajectory::profileKindName(run.objective.kind))},
        {"peak_velocity", run.objective.peak_velocity},
        {"peak_acceleration", run.objective.peak_acceleration},
        {"peak_jerk", run.objective.peak_jerk},
        {"j_max", optionalNumber(run.project.motion.j_max)}}},
      {"compensation",
       {{"method", std::string(compensation::methodName(cp.method))},
        {"gamma", cp.gamma},
        {"target", std::string(compensation::targetName(cp.target))},
        {"max_abs_difference_to_exact", optionalNumber(m.compensation_vs_exact)}}},
      {"taught",
       {{"min", m.taught_min},
        {"max", m.taught_max},
        {"max_abs_velocity", m.taught_max_abs_velocity},
        {"max_abs_acceleration", m.taught_max_abs_acceleration},
        {"t_hold", m.t_hold}}},
      {"motor",
       {{"max_velocity", m.motor_max_velocity},
        {"max_abs_acceleration", m.motor_max_abs_acceleration},
        {"max_abs_torque", m.motor_max_abs_torque}}},
      {"load",
       {{"error_at_end_of_motion", m.load_error_at_end_of_motion},
        {"final_error", m.load_final_error},
        {"max_tracking_error_vs_r", m.load_max_tracking_error_vs_r},
        {"max_tracking_error_vs_Hr", m.load_max_tracking_error_vs_Hr}}},
      {"spikes", spikes},
      {"residual_vibration",
       {{"compensated", m.residual_vibration_compensated},
        {"uncompensated", m.residual_vibration_uncompensated}}},
      {"settling_time", settling},
      {"numerical_vs_analytical",
       {{"position", m.numerical_vs_analytical_position},
        {"velocity", m.numerical_vs_analytical_velocity}}},
      {"warnings", warnings},
      {"compute_seconds", run.compute_seconds}};
}

}  // namespace flexteach::pipeline
