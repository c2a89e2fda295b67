#include "flexteach/pipeline/compare_profiles.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "require_belt.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {

io::Project withProfile(const io::Project& project, std::optional<double> j_max,
                        compensation::Method method) {
  io::Project p = project;
  p.belt.motion.j_max = j_max;
  // A per-move j_max would make a move an S-curve in the trapezoid run: one profile per run.
  for (auto& m : p.belt.motion.moves) m.j_max = j_max;
  p.belt.compensation.method = method;
  return p;
}

Result<ProfileComparisonRow> rowOf(const BeltRun& run, const std::string& profile,
                                   const std::string& compensation, double j_max,
                                   double tolerance) {
  ProfileComparisonRow row;
  row.profile = profile;
  row.compensation = compensation;
  row.j_max = j_max;
  const analysis::BeltMetrics& m = run.metrics;
  row.move_time = m.move_time;
  auto settle = detail::settlingTime(run, tolerance);
  if (!settle) return fail(settle.error());
  row.settling_time = *settle;
  row.residual_vibration = m.residual_vibration_compensated;
  row.spike_height = detail::spikeHeight(m.spikes);
  row.peak_torque = m.motor_max_abs_torque;
  row.taught_peak_velocity = m.taught_max_abs_velocity;
  row.taught_peak_acceleration = m.taught_max_abs_acceleration;
  row.objective_peak_jerk = run.objective.peak_jerk;
  return row;
}

}  // namespace

Result<void> ProfileComparisonParams::validate() const {
  if (j_max && (!std::isfinite(*j_max) || *j_max <= 0)) {
    return fail(ErrorCode::kInvalidArgument,
                "compare.j_max must be > 0 rad/s³, got " + formatNumber(*j_max));
  }
  if (!std::isfinite(tolerance) || tolerance <= 0) {
    return fail(ErrorCode::kInvalidArgument,
                "compare.tolerance must be > 0 rad, got " + formatNumber(tolerance));
  }
  return {};
}

Result<ProfileComparison> compareProfiles(const io::Project& project,
                                          const ProfileComparisonParams& params,
                                          const std::atomic<bool>* cancel) {
  if (auto k = detail::requireBeltKind(project, "compare-profiles"); !k) return fail(k.error());
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());

  ProfileComparison out;
  out.params = params;
  const trajectory::MotionParams& motion = project.belt.motion;
  if (params.j_max) {
    out.j_max_source = "option";
  } else if (motion.j_max) {
    out.params.j_max = motion.j_max;
    out.j_max_source = "project";
  } else {
    auto model = belt::makeBeltModel(project.belt.drive);
    if (!model) return fail(model.error());
    if (model->has_belt_mode) {
      out.params.j_max = motion.a_max * model->resonance_hz;
      out.j_max_source = "belt mode";
    } else {
      out.params.j_max = 4.0 * motion.a_max * motion.a_max / motion.v_max;
      out.j_max_source = "a²/v";
    }
  }
  const double j_max = *out.params.j_max;

  compensation::Method ff = project.belt.compensation.method;
  if (ff == compensation::Method::kNone) ff = compensation::Method::kExact;
  // The rows read the compensated runs' metrics and series; the plots also the feed-forward
  // runs' u = r runs. Nothing reads the analytic cross-check, and the runs without compensation
  // need no u = r run of their own (it is their compensated run).
  BeltRunOptions options;
  options.cancel = cancel;
  options.analytic_check = false;
  BeltRunOptions plain_options = options;
  plain_options.uncompensated = false;

  struct Case {
    std::string profile;
    std::optional<double> j;
  };
  const Case cases[] = {{"trapezoid", std::nullopt}, {"s-curve", j_max}};
  for (const Case& c : cases) {
    auto with_ff = runBelt(withProfile(project, c.j, ff), options);
    if (!with_ff) return fail(with_ff.error().withContext(c.profile));
    auto without = runBelt(withProfile(project, c.j, compensation::Method::kNone), plain_options);
    if (!without) return fail(without.error().withContext(c.profile));
    auto a = rowOf(*with_ff, c.profile, "feed-forward", c.j.value_or(0.0), params.tolerance);
    if (!a) return fail(a.error());
    auto b = rowOf(*without, c.profile, "none", c.j.value_or(0.0), params.tolerance);
    if (!b) return fail(b.error());
    out.rows.push_back(std::move(*a));
    out.rows.push_back(std::move(*b));
    (c.j ? out.scurve : out.trapezoid) = std::move(*with_ff);
  }
  return out;
}

nlohmann::json toJson(const ProfileComparison& comparison) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : comparison.rows) {
    rows.push_back({{"profile", r.profile},
                    {"compensation", r.compensation},
                    {"j_max_rad_s3", r.j_max},
                    {"move_time_s", r.move_time},
                    {"settling_time_s",
                     r.settling_time ? nlohmann::json(*r.settling_time) : nlohmann::json(nullptr)},
                    {"residual_vibration_rad", r.residual_vibration},
                    {"spike_height_rad_s", r.spike_height},
                    {"peak_torque_Nm", r.peak_torque},
                    {"taught_peak_velocity_rad_s", r.taught_peak_velocity},
                    {"taught_peak_acceleration_rad_s2", r.taught_peak_acceleration},
                    {"objective_peak_jerk_rad_s3", r.objective_peak_jerk}});
  }
  return {{"j_max_rad_s3", comparison.params.j_max.value_or(0.0)},
          {"j_max_source", comparison.j_max_source},
          {"tolerance_rad", comparison.params.tolerance},
          {"rows", rows}};
}

}  // namespace flexteach::pipeline
