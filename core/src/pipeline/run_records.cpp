#include "flexteach/pipeline/run_records.hpp"

#include <nlohmann/json.hpp>

#include "flexteach/pipeline/arm_report.hpp"
#include "flexteach/pipeline/reports.hpp"

namespace flexteach::pipeline {

namespace {

void add(storage::RunRecord& r, const std::string& name, const std::string& unit, double dt,
         const Eigen::VectorXd& v) {
  r.series.push_back({name, unit, dt, 0.0, std::vector<double>(v.data(), v.data() + v.size())});
}

void addBeltSeries(storage::RunRecord& r, const std::string& prefix, double dt,
                   const BeltSeries& s) {
  add(r, prefix + "u", "rad", dt, s.u);
  add(r, prefix + "motor_pos", "rad", dt, s.motor_pos);
  add(r, prefix + "motor_vel", "rad/s", dt, s.motor_vel);
  add(r, prefix + "motor_acc", "rad/s²", dt, s.motor_acc);
  add(r, prefix + "load_pos", "rad", dt, s.load_pos);
  add(r, prefix + "load_vel", "rad/s", dt, s.load_vel);
  add(r, prefix + "load_acc", "rad/s²", dt, s.load_acc);
  add(r, prefix + "motor_torque", "N·m", dt, s.motor_torque);
  add(r, prefix + "load_error", "rad", dt, s.load_error);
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
  add(r, "r", "rad", dt, run.objective.pos);
  add(r, "r_vel", "rad/s", dt, run.objective.vel);
  add(r, "r_acc", "rad/s²", dt, run.objective.acc);
  add(r, "load_ideal", "rad", dt, run.load_ideal);
  addBeltSeries(r, "comp_", dt, run.compensated);
  addBeltSeries(r, "uncomp_", dt, run.uncompensated);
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
  add(r, "tip_target", "rad", dt, run.tip_target);
  add(r, "tip_forward", "rad", dt, run.tip_forward);
  add(r, "tip_rigid", "rad", dt, run.tip_rigid);
  add(r, "hub", "rad", dt, run.hub);
  add(r, "hub_vel", "rad/s", dt, run.hub_vel);
  add(r, "hub_acc", "rad/s²", dt, run.hub_acc);
  add(r, "motor", "rad", dt, run.motor);
  add(r, "hub_error_estimate", "rad", dt, run.hub_error_estimate);
  return r;
}

}  // namespace flexteach::pipeline
