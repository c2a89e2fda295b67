// TuneParams' validation and the JSON of tune's results (tune_gamma.hpp); the study itself is
// tune_gamma.cpp.
#include "flexteach/pipeline/tune_gamma.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "flexteach/common/validate.hpp"

namespace flexteach::pipeline {

Result<void> TuneParams::validate() const {
  if (auto r = requirePositive("tune.tolerance", tolerance, "rad"); !r) return r;
  if (auto r = requireNonNegative("tune.gamma_min", gamma_min, "rad/s"); !r) return r;
  if (auto r = requireNonNegative("tune.gamma_max", gamma_max, "rad/s"); !r) return r;
  if (gamma_min > 0 && gamma_max > 0 && gamma_max <= gamma_min) {
    return fail(ErrorCode::kInvalidArgument, "tune.gamma_max (" + formatNumber(gamma_max) +
                                                 " rad/s) must exceed tune.gamma_min (" +
                                                 formatNumber(gamma_min) + " rad/s)");
  }
  if (scan_points < 5 || scan_points > 401) {
    return fail(ErrorCode::kInvalidArgument,
                "tune.scan_points must be in [5, 401], got " + std::to_string(scan_points));
  }
  if (auto r = requireInRange("tune.margin", margin, 0.0, 0.5, ""); !r) return r;
  if (threads < 0 || threads > 256) {
    return fail(ErrorCode::kInvalidArgument,
                "tune.threads must be in [0, 256], got " + std::to_string(threads));
  }
  if (limits) {
    const std::pair<const char*, const std::optional<double>*> fields[] = {
        {"tune.limits.velocity", &limits->velocity},
        {"tune.limits.acceleration", &limits->acceleration},
        {"tune.limits.torque", &limits->torque},
        {"tune.limits.torque_rate", &limits->torque_rate},
        {"tune.limits.spike", &limits->spike}};
    for (const auto& [name, value] : fields) {
      if (*value) {
        if (auto r = requirePositive(name, **value, ""); !r) return r;
      }
    }
  }
  return {};
}

nlohmann::json toJson(const TunePoint& p) {
  return {{"gamma_rad_s", p.gamma},
          {"settling_time_s", p.settling_time ? nlohmann::json(*p.settling_time) : nullptr},
          {"peak_torque_Nm", p.peak_torque},
          {"peak_torque_rate_Nm_s", p.peak_torque_rate},
          {"taught_peak_velocity_rad_s", p.taught_peak_velocity},
          {"taught_peak_acceleration_rad_s2", p.taught_peak_acceleration},
          {"motor_peak_velocity_rad_s", p.motor_peak_velocity},
          {"motor_peak_acceleration_rad_s2", p.motor_peak_acceleration},
          {"spike_height_rad_s", p.spike_height},
          {"residual_vibration_rad", p.residual_vibration},
          {"feasible", p.feasible()},
          {"violations", p.violations}};
}

nlohmann::json toJson(const TuneResult& r) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  nlohmann::json scan = nlohmann::json::array(), refinement = nlohmann::json::array();
  for (const auto& p : r.scan) scan.push_back(toJson(p));
  for (const auto& p : r.refinement) refinement.push_back(toJson(p));
  return {{"tolerance_rad", r.params.tolerance},
          {"gamma_min_rad_s", r.params.gamma_min},
          {"gamma_max_rad_s", r.params.gamma_max},
          {"margin", r.params.margin},
          {"limits",
           {{"velocity_rad_s", opt(r.limits.velocity)},
            {"acceleration_rad_s2", opt(r.limits.acceleration)},
            {"torque_Nm", opt(r.limits.torque)},
            {"torque_rate_Nm_s", opt(r.limits.torque_rate)},
            {"spike_rad_s", opt(r.limits.spike)}}},
          {"recommended", r.recommended ? toJson(*r.recommended) : nlohmann::json(nullptr)},
          {"reason", r.reason},
          {"at_scan_edge", r.at_scan_edge},
          {"project", r.project_point ? toJson(*r.project_point) : nlohmann::json(nullptr)},
          {"scan", scan},
          {"refinement", refinement}};
}

nlohmann::json toJson(const MaxLimitsResult& r) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  return {{"gamma_rad_s", r.gamma},
          {"max_a_max_rad_s2", opt(r.max_a_max)},
          {"a_max_unbounded", r.a_max_unbounded},
          {"max_v_max_rad_s", opt(r.max_v_max)},
          {"v_max_unbounded", r.v_max_unbounded}};
}

}  // namespace flexteach::pipeline
