#include "flexteach/pipeline/run_records.hpp"

#include <nlohmann/json.hpp>

#include "flexteach/pipeline/arm_report.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::addSeries;

void addBeltRecordSeries(storage::RunRecord& r, const std::string& prefix, double dt,
                         const BeltSeries& s) {
  addSeries(r, prefix + "u", "rad", dt, 0.0, s.u);
  addSeries(r, prefix + "motor_pos", "rad", dt, 0.0, s.motor_pos);
  addSeries(r, prefix + "motor_vel", "rad/s", dt, 0.0, s.motor_vel);
  addSeries(r, prefix + "motor_acc", "rad/s²", dt, 0.0, s.motor_acc);
  addSeries(r, prefix + "load_pos", "rad", dt, 0.0, s.load_pos);
  addSeries(r, prefix + "load_vel", "rad/s", dt, 0.0, s.load_vel);
  addSeries(r, prefix + "load_acc", "rad/s²", dt, 0.0, s.load_acc);
  addSeries(r, prefix + "motor_torque", "N·m", dt, 0.0, s.motor_torque);
  addSeries(r, prefix + "load_error", "rad", dt, 0.0, s.load_error);
}

}  // namespace

storage::RunRecord beltRunRecord(const io::Project& project, const BeltRun& run) {
  storage::RunRecord r;
  r.kind = "belt";
  r.name = run.name.empty() ? project.name : run.name;
  r.notes = project.notes;
  r.project_json = io::serializeProject(project);
  const auto& m = run.project.motion;
  nlohmann::json comp = nlohmann::json::parse(io::serializeProject(project), nullptr, false);
  r.parameters = {{"T", m.T}, {"distance", m.distance}, {"v_max", m.v_max}, {"a_max", m.a_max}};
  if (comp.is_object() && comp.contains("compensation")) {
    r.parameters["compensation"] = comp["compensation"];
  }
  r.metrics = beltReport(run);
  if (!r.metrics.is_object()) r.metrics = {{"report", r.metrics}};
  r.status = run.warnings.empty() ? storage::RunStatus::kOk : storage::RunStatus::kWarnings;
  const double dt = m.T;
  addSeries(r, "r", "rad", dt, 0.0, run.objective.pos);
  addSeries(r, "r_vel", "rad/s", dt, 0.0, run.objective.vel);
  addSeries(r, "r_acc", "rad/s²", dt, 0.0, run.objective.acc);
  addSeries(r, "load_ideal", "rad", dt, 0.0, run.load_ideal);
  addBeltRecordSeries(r, "comp_", dt, run.compensated);
  addBeltRecordSeries(r, "uncomp_", dt, run.uncompensated);
  return r;
}

storage::RunRecord armRunRecord(const io::Project& project, const ArmRun& run) {
  storage::RunRecord r;
  r.kind = "arm";
  r.name = run.name.empty() ? project.name : run.name;
  r.notes = project.notes;
  r.project_json = io::serializeProject(project);
  const arm::ArmParams& a = run.project.arm;
  const arm::TipMotion& m = run.project.tip_motion;
  r.parameters = {{"T", m.T},
                  {"profile", std::string(arm::tipProfileName(m.profile))},
                  {"duration", m.duration},
                  {"delay", m.delay},
                  {"distance", m.distance ? nlohmann::json(*m.distance) : nlohmann::json()},
                  {"gear_ratio", a.gear_ratio},
                  {"M_p", a.M_p},
                  {"J_p", a.J_p},
                  {"c", a.c},
                  {"l", a.l}};
  r.metrics = armReport(run);
  if (!r.metrics.is_object()) r.metrics = {{"report", r.metrics}};
  r.status = run.warnings.empty() ? storage::RunStatus::kOk : storage::RunStatus::kWarnings;
  const double dt = m.T;
  addSeries(r, "tip_target", "rad", dt, 0.0, run.tip_target);
  addSeries(r, "tip_forward", "rad", dt, 0.0, run.tip_forward);
  addSeries(r, "tip_rigid", "rad", dt, 0.0, run.tip_rigid);
  addSeries(r, "hub", "rad", dt, 0.0, run.hub);
  addSeries(r, "hub_vel", "rad/s", dt, 0.0, run.hub_vel);
  addSeries(r, "hub_acc", "rad/s²", dt, 0.0, run.hub_acc);
  addSeries(r, "motor", "rad", dt, 0.0, run.motor);
  addSeries(r, "hub_error_estimate", "rad", dt, 0.0, run.hub_error_estimate);
  return r;
}

storage::RunRecord multiRunRecord(const io::Project& project, const MultiRun& run) {
  storage::RunRecord r;
  r.kind = "multi";
  r.name = run.name.empty() ? project.name : run.name;
  r.notes = project.notes;
  r.project_json = io::serializeProject(project);
  nlohmann::json axes = nlohmann::json::array();
  for (const AxisRun& a : run.axes) {
    // The axis' own record, its series regrouped under the axis' name.
    storage::RunRecord one = a.belt  ? beltRunRecord(a.project, *a.belt)
                             : a.arm ? armRunRecord(a.project, *a.arm)
                                     : storage::RunRecord{};
    for (storage::Series& s : one.series) {
      s.name = "axes/" + a.name + "/" + s.name;
      s.t0 += a.time_offset;
      r.series.push_back(std::move(s));
    }
    axes.push_back({{"name", a.name},
                    {"kind", a.kind == io::AxisKind::kArm ? "arm" : "belt"},
                    {"time_offset", a.time_offset},
                    {"T", one.parameters.value("T", 0.0)}});
  }
  r.parameters = {{"move_time", run.move_time}, {"motion_start", run.motion_start}, {"axes", axes}};
  r.metrics = toJson(run);
  if (!r.metrics.is_object()) r.metrics = {{"report", r.metrics}};
  r.status = run.warnings.empty() ? storage::RunStatus::kOk : storage::RunStatus::kWarnings;
  return r;
}

}  // namespace flexteach::pipeline
