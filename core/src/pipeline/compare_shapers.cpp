#include "flexteach/pipeline/compare_shapers.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/analysis/belt_accumulator.hpp"
#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/analysis/motor_limits.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"
#include "flexteach/tuning/input_shaper.hpp"
#include "require_belt.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {

constexpr double kSettleExtra = 2.0;  // s simulated after the longest reference has settled

Eigen::VectorXd extended(const Eigen::VectorXd& u, Eigen::Index n) {
  Eigen::VectorXd out(n);
  out.head(u.size()) = u;
  out.tail(n - u.size()).setConstant(u[u.size() - 1]);
  return out;
}

struct Reference {
  std::string method;
  double duration = 0.0;
  Eigen::VectorXd u;
};

// The references compared, all n samples long (n: the objective's samples and the longest
// shaper's duration plus kSettleExtra): none (u = r), the feed-forward u = F·r, and r shaped by
// each shaper designed on the model's belt mode.
Result<std::vector<Reference>> references(const io::Project& project,
                                          const trajectory::Trajectory& r,
                                          const belt::BeltModel& model,
                                          const ShaperComparisonParams& params) {
  std::vector<tuning::InputShaper> shapers;
  double longest = 0.0;
  for (tuning::ShaperType type : tuning::kAllShapers) {
    auto s = tuning::designShaper(
        {type, model.resonance_hz, model.resonance_zeta, params.vibration_tolerance});
    if (!s) return fail(s.error());
    longest = std::max(longest, s->duration());
    shapers.push_back(std::move(*s));
  }
  const double T = r.T;
  const Eigen::Index n =
      r.t.size() + static_cast<Eigen::Index>(std::ceil((longest + kSettleExtra) / T));
  std::vector<Reference> refs;
  refs.push_back({"none", 0.0, extended(r.pos, n)});
  const auto& cp = project.belt.compensation;
  auto ff =
      compensation::exactTaughtData(compensation::makeCompensator(model, cp.gamma, cp.target), r);
  if (!ff) return fail(ff.error());
  refs.push_back({"feed-forward", 0.0, extended(ff->u, n)});
  for (const auto& s : shapers) {
    refs.push_back({std::string(tuning::shaperName(s.type)), s.duration(),
                    tuning::shapeObjective(s, r.exact, T, n)});
  }
  return refs;
}

// One reference on the nominal plant: runBelt's pass and metrics (its maxima: the torque; the
// ones against r and H·r are not read, so they are taken against u itself). t: the samples'
// times.
Result<ShaperComparisonRow> nominalRow(const simulation::NumericStepper& stepper,
                                       const belt::BeltModel& model, double T, double D,
                                       const Eigen::VectorXd& t, const Reference& ref,
                                       double tolerance) {
  const Eigen::Index n = ref.u.size();
  analysis::BeltMetricsAccumulator measured(
      {ref.u[n - 1], D, T, n, 0, {}, 0.0, false, {tolerance}});
  detail::Pass pass;
  const detail::PassReference self{ref.u.data(), ref.u.data()};
  if (auto ok = detail::measureInput(stepper, model.params, D, ref.u, &self, measured, false, pass);
      !ok) {
    return fail(ok.error());
  }
  ShaperComparisonRow row;
  row.method = ref.method;
  row.shaper_duration = ref.duration;
  row.reference_end = t[measured.holdIndex()];
  const auto settle = measured.settling([&](Eigen::Index k) { return t[k]; });
  if (!settle.empty() && settle[0].time) row.settling_time = *settle[0].time;
  row.residual_vibration =
      analysis::residualEnvelope(model, analysis::stateRelativeTo(measured.atHold(), ref.u[n - 1]));
  row.peak_torque = pass.max_torque;
  return row;
}

// The references' residual vibration on the plant `q` (metrics only: O(1) memory per run).
Result<std::vector<double>> residualsOn(const belt::BeltParams& q, double T, double D,
                                        const std::vector<Reference>& refs) {
  auto plant = belt::makeBeltModel(q);
  if (!plant) return fail(plant.error());
  auto stepper = simulation::NumericStepper::make(*plant, T);
  if (!stepper) return fail(stepper.error());
  std::vector<double> out;
  for (const Reference& ref : refs) {
    const Eigen::Index n = ref.u.size();
    analysis::BeltMetricsAccumulator measured({ref.u[n - 1], D, T, n, 0, {}, 0.0, false, {}});
    detail::Pass pass;
    if (auto ok = detail::measureInput(*stepper, q, D, ref.u, nullptr, measured, false, pass);
        !ok) {
      return fail(ok.error());
    }
    out.push_back(analysis::residualEnvelope(
        *plant, analysis::stateRelativeTo(measured.atHold(), ref.u[n - 1])));
  }
  return out;
}

}  // namespace

Result<void> ShaperComparisonParams::validate() const {
  if (!std::isfinite(tolerance) || tolerance <= 0) {
    return fail(ErrorCode::kInvalidArgument,
                "compare.tolerance must be > 0 rad, got " + formatNumber(tolerance));
  }
  if (!std::isfinite(robustness_range) || robustness_range <= 0 || robustness_range > 0.9) {
    return fail(ErrorCode::kInvalidArgument, "compare.robustness_range must be in (0, 0.9], got " +
                                                 formatNumber(robustness_range));
  }
  if (robustness_points < 3 || robustness_points > 401 || robustness_points % 2 == 0) {
    return fail(ErrorCode::kInvalidArgument,
                "compare.robustness_points must be odd in [3, 401], got " +
                    std::to_string(robustness_points));
  }
  if (!std::isfinite(threshold_ratio) || threshold_ratio <= 0 || threshold_ratio >= 1) {
    return fail(ErrorCode::kInvalidArgument,
                "compare.threshold_ratio must be in (0, 1), got " + formatNumber(threshold_ratio));
  }
  return {};
}

Result<ShaperComparison> compareShapers(const io::Project& project,
                                        const ShaperComparisonParams& params) {
  if (auto k = detail::requireBeltKind(project, "compare-shapers"); !k) return fail(k.error());
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  auto r = trajectory::planTrajectory(project.belt.motion);
  if (!r) return fail(r.error());
  auto model = belt::makeBeltModel(project.belt.drive);
  if (!model) return fail(model.error());
  if (!model->has_belt_mode) {
    return fail(ErrorCode::kInvalidArgument,
                "the belt is overdamped (all four poles real): there is no mode to shape");
  }
  ShaperComparison out;
  out.params = params;
  out.mode_hz = model->resonance_hz;
  out.mode_zeta = model->resonance_zeta;
  const double T = r->T;
  const double D = r->exact.finalPosition();
  auto refs = references(project, *r, *model, params);
  if (!refs) return fail(refs.error());
  const Eigen::Index n = refs->front().u.size();
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, T * static_cast<double>(n - 1));
  auto stepper = simulation::NumericStepper::make(*model, T);
  if (!stepper) return fail(stepper.error());
  for (const Reference& ref : *refs) {
    auto row = nominalRow(*stepper, *model, T, D, t, ref, params.tolerance);
    if (!row) return fail(row.error());
    out.rows.push_back(std::move(*row));
  }
  // Robustness: the same references on plants with K_L·(1 + e).
  const int m = params.robustness_points;
  for (int j = 0; j < m; ++j) {
    const double e = params.robustness_range * (2.0 * j / (m - 1) - 1.0);
    out.errors.push_back(e);
    belt::BeltParams q = project.belt.drive;
    q.K_L *= 1.0 + e;
    auto residuals = residualsOn(q, T, D, *refs);
    if (!residuals) return fail(residuals.error());
    for (std::size_t i = 0; i < refs->size(); ++i) out.rows[i].residuals.push_back((*residuals)[i]);
  }
  for (ShaperComparisonRow& row : out.rows) {
    // Within: the residual at most threshold_ratio × that of no compensation on the same plant.
    const auto b = analysis::errorBand(out.errors, row.residuals, out.rows[0].residuals,
                                       params.threshold_ratio, analysis::BandEdge::kGridPoint);
    if (!b) continue;  // not even the nominal plant
    row.band_low = b->low;
    row.band_high = b->high;
    row.band_at_range_edge = b->low_at_edge || b->high_at_edge;
  }
  return out;
}

nlohmann::json toJson(const ShaperComparison& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : c.rows) {
    rows.push_back(
        {{"method", r.method},
         {"shaper_duration_s", r.shaper_duration},
         {"reference_end_s", r.reference_end},
         {"settling_time_s", r.settling_time ? nlohmann::json(*r.settling_time) : nullptr},
         {"residual_vibration_rad", r.residual_vibration},
         {"peak_torque_Nm", r.peak_torque},
         {"K_L_error_band", {r.band_low, r.band_high}},
         {"band_at_range_edge", r.band_at_range_edge},
         {"residuals_rad", r.residuals}});
  }
  return {{"mode_hz", c.mode_hz},
          {"mode_zeta", c.mode_zeta},
          {"tolerance_rad", c.params.tolerance},
          {"robustness_range", c.params.robustness_range},
          {"threshold_ratio", c.params.threshold_ratio},
          {"K_L_errors", c.errors},
          {"rows", rows}};
}

}  // namespace flexteach::pipeline
