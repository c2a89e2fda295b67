#include "flexteach/pipeline/run_multi.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/common/validate.hpp"
#include "multi_support.hpp"

namespace flexteach::pipeline {

namespace {

bool cancelled(const MultiRunOptions& o) { return o.cancel && o.cancel->load(); }
tl::unexpected<Error> multiCancelled() {
  return fail(ErrorCode::kCancelled, "multi-axis run cancelled");
}

std::string axisLabel(std::size_t i, const std::string& name) {
  return "axes[" + std::to_string(i) + "] (" + name + ")";
}

// The synchronisation input of one axis.
trajectory::SyncAxis syncAxis(const io::AxisProject& a) {
  trajectory::SyncAxis s;
  if (a.kind == io::AxisKind::kBelt) {
    const trajectory::MotionParams& m = a.belt.motion;
    s.distance = m.distance;
    s.v_max = m.v_max;
    s.a_max = m.a_max;
    s.j_max = m.j_max;
    s.T = m.T;
    s.mode = m.profile;
    return s;
  }
  const arm::TipMotion& t = a.arm.tip_motion;
  if (t.profile == arm::TipProfile::kBangBang) {
    s.kind = trajectory::SyncAxisKind::kFixedDuration;
    s.min_duration = t.duration;
    return s;
  }
  // The tip's rest-to-rest move in metres (restToRestTip normalises by l: the times are the same).
  s.distance = t.distance.value_or(a.arm.arm.l);
  s.v_max = t.v_max;
  s.a_max = t.a_max;
  s.j_max = t.j_max;                         // the tip's S-curve (tip_trajectory)
  s.mode = trajectory::ProfileMode::kExact;  // the tip profile is planned exact (tip_trajectory)
  return s;
}

std::optional<double> settlingAt(const analysis::BeltMetrics& m, double tol) {
  for (const auto& s : m.settling) {
    if (std::abs(s.tolerance - tol) <= 1e-12) return s.time;
  }
  return std::nullopt;
}

void summarise(MultiRun& run) {
  MultiSummary& s = run.summary;
  bool all_settled = true, any_belt = false;
  double last = 0.0;
  for (const AxisRun& a : run.axes) {
    if (a.kind == io::AxisKind::kBelt) {
      any_belt = true;
      if (s.worst_residual_axis.empty() || a.residual_vibration > s.worst_residual_vibration) {
        s.worst_residual_vibration = a.residual_vibration;
        s.worst_residual_axis = a.name;
      }
      if (s.max_peak_torque_axis.empty() || a.peak_torque > s.max_peak_torque) {
        s.max_peak_torque = a.peak_torque;
        s.max_peak_torque_axis = a.name;
      }
      if (a.settling_time) {
        last = std::max(last, *a.settling_time);
      } else {
        all_settled = false;
      }
    } else {
      s.worst_arm_residual = std::max(s.worst_arm_residual, a.residual_vibration);
    }
    if (a.inertia && !a.inertia->samples.empty()) {
      const InertiaSample& w = a.inertia->worstSample();
      if (!s.inertia_worst_residual || w.residual_vibration > *s.inertia_worst_residual) {
        s.inertia_worst_residual = w.residual_vibration;
        s.inertia_worst_axis = a.name;
        s.inertia_worst_J_L = w.J_L;
        s.inertia_worst_position = w.position;
      }
    }
  }
  if (any_belt && all_settled) s.last_settling_time = last;
}

}  // namespace

Result<void> MultiRunOptions::validate() const {
  if (inertia_points < 20 || inertia_points > 401) {
    return fail(ErrorCode::kInvalidArgument,
                "multi.inertia_points must be in [20, 401], got " + std::to_string(inertia_points));
  }
  if (!std::isfinite(threshold_ratio) || threshold_ratio <= 0 || threshold_ratio >= 1) {
    return fail(ErrorCode::kInvalidArgument,
                "multi.threshold_ratio must be in (0, 1), got " + formatNumber(threshold_ratio));
  }
  if (residual_threshold) {
    if (auto r = requirePositive("multi.residual_threshold", *residual_threshold, "rad"); !r) {
      return r;
    }
  }
  if (gamma_points < 5 || gamma_points > 201) {
    return fail(ErrorCode::kInvalidArgument,
                "multi.gamma_points must be in [5, 201], got " + std::to_string(gamma_points));
  }
  if (auto r = requireNonNegative("multi.gamma_min", gamma_min, "rad/s"); !r) return r;
  if (auto r = requireNonNegative("multi.gamma_max", gamma_max, "rad/s"); !r) return r;
  if (gamma_min > 0 && gamma_max > 0 && gamma_max <= gamma_min) {
    return fail(ErrorCode::kInvalidArgument, "multi.gamma_max (" + formatNumber(gamma_max) +
                                                 " rad/s) must exceed multi.gamma_min (" +
                                                 formatNumber(gamma_min) + " rad/s)");
  }
  if (threads < 0 || threads > 256) {
    return fail(ErrorCode::kInvalidArgument,
                "multi.threads must be in [0, 256], got " + std::to_string(threads));
  }
  return {};
}

namespace {

struct Synchronised {
  trajectory::SyncResult sync;
  double motion_start = 0.0;  // s, the arm tips' common delay (0 without arm axes)
};

Result<void> requireMulti(const io::Project& project) {
  if (project.kind == io::ProjectKind::kMulti) return {};
  return fail(ErrorCode::kInvalidArgument, "runMulti needs a multi-axis project, got kind \"" +
                                               std::string(io::projectKindName(project.kind)) +
                                               "\"");
}

Result<Synchronised> synchroniseAxes(const io::Project& project) {
  if (auto v = requireMulti(project); !v) return fail(v.error());
  if (auto v = project.multi.validate(); !v) return fail(v.error());
  trajectory::SyncParams sp;
  for (const auto& a : project.multi.axes) sp.axes.push_back(syncAxis(a));
  auto sync = trajectory::synchronise(sp);
  if (!sync) return fail(sync.error());
  Synchronised out{std::move(*sync), 0.0};
  for (const auto& a : project.multi.axes) {
    if (a.kind == io::AxisKind::kArm) {
      out.motion_start = std::max(out.motion_start, a.arm.tip_motion.delay);
    }
  }
  return out;
}

// Axis i as it runs: the stretched cruise velocity (or the arm's duration) and the common delay.
Result<io::Project> applySync(const io::Project& project, std::size_t i, const Synchronised& s) {
  auto p = io::axisProject(project, i);
  if (!p) return fail(p.error());
  const trajectory::SyncAxisResult& a = s.sync.axes[i];
  if (project.multi.axes[i].kind == io::AxisKind::kBelt) {
    p->belt.motion.v_max = a.v_max;
  } else {
    arm::TipMotion& t = p->arm.tip_motion;
    if (t.profile == arm::TipProfile::kBangBang) {
      t.duration = s.sync.move_time;
    } else {
      t.v_max = a.v_max;
    }
    t.delay = s.motion_start;  // every arm tip starts together
  }
  return p;
}

}  // namespace

Result<io::Project> synchronisedAxisProject(const io::Project& project, std::size_t index) {
  auto s = synchroniseAxes(project);
  if (!s) return fail(s.error());
  if (index >= project.multi.axes.size()) {
    return fail(ErrorCode::kInvalidArgument,
                "axis index " + std::to_string(index) + " is out of range: the project has " +
                    std::to_string(project.multi.axes.size()) + " axes");
  }
  return applySync(project, index, *s);
}

namespace {

// One belt axis of the multi run: its synchronised project `p` run by runBelt, the figures the
// summary reads, its load-inertia study, its warnings under its name.
Result<void> runBeltAxis(const io::Project& p, const io::AxisProject& a, const std::string& label,
                         const std::string& path, const MultiRunOptions& options, MultiRun& run,
                         AxisRun& ar) {
  const trajectory::SyncAxisResult& s = ar.sync;
  ar.time_offset = run.motion_start;
  if (a.belt.motion.profile == trajectory::ProfileMode::kGrid && s.duration > 0 &&
      s.duration < run.move_time - 1e-9 * run.move_time) {
    run.warnings.push_back(
        {"grid_sync_early", a.name + ": on the servo grid the stretched move lasts " +
                                formatNumber(s.duration) + " s, " +
                                formatNumber(run.move_time - s.duration) +
                                " s before the common move time (grid rounding)"});
  }
  BeltRunOptions bo;
  bo.method = options.method;
  bo.cancel = options.cancel;
  auto br = runBelt(p, bo);
  if (!br) return fail(br.error().withContext(label).under(path));
  const analysis::BeltMetrics& m = br->metrics;
  ar.move_time = m.move_time;
  ar.residual_vibration = m.residual_vibration_compensated;
  ar.peak_torque = m.motor_max_abs_torque;
  ar.final_error = m.load_final_error;
  ar.settling_time = settlingAt(m, 1e-4);
  if (options.inertia_study && a.load_inertia_table) {
    std::vector<Warning> w;
    auto study = detail::inertiaStudy(p, *br, *a.load_inertia_table, options, w);
    if (!study) return fail(study.error().withContext(label).under(path));
    ar.inertia = std::move(*study);
    for (auto& x : w) run.warnings.push_back({x.code, a.name + ": " + x.message});
  }
  for (const auto& x : br->warnings) run.warnings.push_back({x.code, a.name + ": " + x.message});
  ar.belt = std::move(*br);
  return {};
}

// One arm axis of the multi run: runArm on its synchronised project `p`.
Result<void> runArmAxis(const io::Project& p, const std::string& label, const std::string& path,
                        const MultiRunOptions& options, MultiRun& run, AxisRun& ar) {
  const std::string& name = ar.name;
  ArmRunOptions ao;
  ao.cancel = options.cancel;
  auto rr = runArm(p, ao);
  if (!rr) return fail(rr.error().withContext(label).under(path));
  ar.move_time = rr->tip.end - rr->tip.start;
  ar.residual_vibration = rr->metrics.compensated_residual_vibration;
  ar.final_error = rr->metrics.forward_check_max_error;
  for (const auto& x : rr->warnings) run.warnings.push_back({x.code, name + ": " + x.message});
  ar.arm = std::move(*rr);
  return {};
}

}  // namespace

Result<MultiRun> runMulti(const io::Project& project, const MultiRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (auto v = requireMulti(project); !v) return fail(v.error());
  if (auto v = options.validate(); !v) return fail(v.error());
  const auto& axes = project.multi.axes;

  // 1. Synchronisation.
  auto synced = synchroniseAxes(project);
  if (!synced) return fail(synced.error());
  const trajectory::SyncResult* sync = &synced->sync;
  MultiRun run;
  run.name = project.name;
  run.move_time = sync->move_time;
  run.slowest_axis = sync->slowest_axis;
  run.motion_start = synced->motion_start;

  // 2. The synchronised single-axis projects, run by the single-axis pipelines.
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (cancelled(options)) return multiCancelled();
    const io::AxisProject& a = axes[i];
    const std::string label = axisLabel(i, a.name);
    // An axis' error names its field from the axis ("motion.v_max"); the field's path in the
    // project is under the axis (the message keeps the label in front).
    const std::string path = "axes[" + std::to_string(i) + "]";
    auto p = applySync(project, i, *synced);
    if (!p) return fail(p.error());
    AxisRun ar;
    ar.name = a.name;
    ar.kind = a.kind;
    ar.sync = sync->axes[i];
    if (a.kind == io::AxisKind::kBelt) {
      if (auto r = runBeltAxis(*p, a, label, path, options, run, ar); !r) return fail(r.error());
    } else {
      if (auto r = runArmAxis(*p, label, path, options, run, ar); !r) return fail(r.error());
    }
    ar.project = std::move(*p);
    run.axes.push_back(std::move(ar));
  }
  summarise(run);
  run.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

nlohmann::json toJson(const InertiaStudy& s) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& x : s.samples) {
    samples.push_back({{"position_rad", x.position},
                       {"J_L_kgm2", x.J_L},
                       {"residual_vibration_rad", x.residual_vibration},
                       {"residual_vibration_uncompensated_rad", x.residual_vibration_uncompensated},
                       {"final_error_rad", x.final_error},
                       {"peak_torque_Nm", x.peak_torque},
                       {"within", x.within}});
  }
  nlohmann::json j = {{"position_range_rad", {s.position_low, s.position_high}},
                      {"J_L_range_kgm2", {s.J_L_min, s.J_L_max}},
                      {"nominal_J_L_kgm2", s.nominal_J_L},
                      {"gamma_rad_s", s.gamma},
                      {"threshold_ratio", s.threshold_ratio},
                      {"residual_threshold_rad", opt(s.residual_threshold)},
                      {"all_within", s.all_within},
                      {"safe_gamma_rad_s", opt(s.safe_gamma)},
                      {"safe_gamma_fails_rad_s", opt(s.safe_gamma_fails)},
                      {"safe_gamma_at_scan_edge", s.safe_gamma_at_scan_edge},
                      {"gamma_scan_rad_s", {s.gamma_min, s.gamma_max}},
                      {"safe_gamma_reason", s.safe_gamma_reason},
                      {"samples", samples}};
  if (!s.samples.empty()) {
    const InertiaSample& w = s.worstSample();
    j["worst"] = {{"position_rad", w.position},
                  {"J_L_kgm2", w.J_L},
                  {"residual_vibration_rad", w.residual_vibration},
                  {"residual_vibration_uncompensated_rad", w.residual_vibration_uncompensated}};
  }
  return j;
}

nlohmann::json toJson(const MultiRun& run) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  nlohmann::json axes = nlohmann::json::array();
  for (const AxisRun& a : run.axes) {
    nlohmann::json j = {{"name", a.name},
                        {"kind", std::string(io::axisKindName(a.kind))},
                        {"stretch_factor", a.sync.stretch_factor},
                        {"min_move_time_s", a.sync.min_duration},
                        {"slowest", a.sync.slowest},
                        {"move_time_s", a.move_time},
                        {"time_offset_s", a.time_offset},
                        {"residual_vibration", a.residual_vibration},
                        {"peak_torque_Nm", a.peak_torque},
                        {"final_error", a.final_error},
                        {"settling_time_s", opt(a.settling_time)}};
    if (a.kind == io::AxisKind::kBelt) {
      j["v_max_rad_s"] = a.sync.v_max;
      j["residual_unit"] = "rad";
      j["final_error_unit"] = "rad (load, end of run)";
    } else {
      j["tip_duration_s"] = a.project.arm.tip_motion.duration;
      j["tip_v_max_m_s"] = a.project.arm.tip_motion.v_max;
      j["residual_unit"] = "relative to the final value";
      j["final_error_unit"] = "relative (forward check)";
    }
    if (a.inertia) j["inertia"] = toJson(*a.inertia);
    axes.push_back(std::move(j));
  }
  const MultiSummary& s = run.summary;
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : run.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  return {{"name", run.name},
          {"move_time_s", run.move_time},
          {"motion_start_s", run.motion_start},
          {"slowest_axis", run.axes.empty() ? "" : run.axes[run.slowest_axis].name},
          {"axes", axes},
          {"summary",
           {{"worst_residual_vibration_rad", s.worst_residual_vibration},
            {"worst_residual_axis", s.worst_residual_axis},
            {"worst_arm_residual_relative", s.worst_arm_residual},
            {"max_peak_torque_Nm", s.max_peak_torque},
            {"max_peak_torque_axis", s.max_peak_torque_axis},
            {"last_settling_time_s", opt(s.last_settling_time)},
            {"inertia_worst_residual_rad", opt(s.inertia_worst_residual)},
            {"inertia_worst_axis", s.inertia_worst_axis},
            {"inertia_worst_J_L_kgm2", s.inertia_worst_J_L},
            {"inertia_worst_position_rad", s.inertia_worst_position}}},
          {"warnings", warnings},
          {"compute_seconds", run.compute_seconds}};
}

}  // namespace flexteach::pipeline
