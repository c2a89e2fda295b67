#include "flexteach/pipeline/export_run.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "flexteach/compensation/compensator.hpp"

namespace flexteach::pipeline {

namespace {
using io::exporting::ExportData;
using io::exporting::ExportSeries;
using io::exporting::SignalKind;

void addSeries(ExportData& d, const std::string& name, const std::string& unit,
               const Eigen::VectorXd& v) {
  if (v.size() != 0) d.series.push_back(ExportSeries{name, unit, v});
}

void addBeltSeries(ExportData& d, const std::string& prefix, const BeltSeries& s) {
  addSeries(d, prefix + "u", "rad", s.u);
  addSeries(d, prefix + "motor_pos", "rad", s.motor_pos);
  addSeries(d, prefix + "motor_vel", "rad/s", s.motor_vel);
  addSeries(d, prefix + "motor_acc", "rad/s^2", s.motor_acc);
  addSeries(d, prefix + "load_pos", "rad", s.load_pos);
  addSeries(d, prefix + "load_vel", "rad/s", s.load_vel);
  addSeries(d, prefix + "load_acc", "rad/s^2", s.load_acc);
  addSeries(d, prefix + "motor_torque", "N*m", s.motor_torque);
  addSeries(d, prefix + "load_error", "rad", s.load_error);
}
// The closed form of u (method exact), if it reproduces the run's samples.
void attachExactTaughtData(ExportData& d, const BeltRun& run) {
  const auto& c = run.project.compensation;
  if (c.method != compensation::Method::kExact) return;
  const auto f = compensation::makeCompensator(run.model, c.gamma, c.target);
  auto exact = compensation::ExactResponse::make(f, run.objective.exact);
  if (!exact) return;
  auto shared = std::make_shared<const compensation::ExactResponse>(std::move(*exact));
  const Eigen::VectorXd& u = run.compensated.u;
  const double tol = 1e-9 * std::max(1.0, std::abs(run.objective.exact.finalPosition()));
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    if (std::abs(shared->evaluate(static_cast<double>(k) * run.objective.T).pos - u[k]) > tol) {
      return;
    }
  }
  d.signal.exact_position = [shared](double t) { return shared->evaluate(t).pos; };
  d.signal.exact_velocity = [shared](double t) { return shared->evaluate(t).vel; };
  d.signal.exact_form = "closed form u = F r (docs/design.md §5)";
}
}  // namespace

Result<ExportData> beltExportData(const io::Project& project, const BeltRun& run,
                                  SignalKind signal) {
  const trajectory::Trajectory& obj = run.objective;
  if (obj.size() < 2) {
    return fail(ErrorCode::kInvalidArgument, "the belt run has fewer than 2 samples");
  }
  ExportData d;
  d.signal.T = obj.T;
  d.meta.project_name = project.name;
  d.meta.project_hash = io::projectHash(project);
  switch (signal) {
    case SignalKind::kTaught:
      d.signal.values = run.compensated.u;
      if (run.compensated.motor_torque.size() == d.signal.values.size()) {
        d.signal.torque = run.compensated.motor_torque;  // for CiA 402 torque feed-forward
      }
      attachExactTaughtData(d, run);
      d.meta.signal_name = "u";
      d.meta.signal_description =
          "u = F r, motor position reference (rad), method " +
          std::string(compensation::methodName(run.project.compensation.method));
      break;
    case SignalKind::kObjective: {
      d.signal.values = obj.pos;
      d.signal.velocity = obj.vel;
      const trajectory::PiecewiseQuadratic exact = obj.exact;
      d.signal.exact_position = [exact](double t) { return exact.evaluate(t).pos; };
      d.signal.exact_velocity = [exact](double t) { return exact.evaluate(t).vel; };
      d.signal.exact_form = "piecewise-quadratic objective (docs/design.md §3)";
      d.meta.signal_name = "r";
      d.meta.signal_description = "objective trajectory r (rad)";
      break;
    }
    case SignalKind::kMotor:
      return fail(ErrorCode::kInvalidArgument,
                  "signal motor is the arm's motor angle (gear_ratio × hub angle); a belt project "
                  "exports u (the motor position reference) or r");
  }
  addSeries(d, "r", "rad", obj.pos);
  addSeries(d, "r_vel", "rad/s", obj.vel);
  addSeries(d, "r_acc", "rad/s^2", obj.acc);
  addSeries(d, "load_ideal", "rad", run.load_ideal);
  addBeltSeries(d, "", run.compensated);
  addBeltSeries(d, "uncomp_", run.uncompensated);
  return d;
}

Result<ExportData> armExportData(const io::Project& project, const ArmRun& run, SignalKind signal) {
  if (run.hub.size() < 2) {
    return fail(ErrorCode::kInvalidArgument, "the arm run has fewer than 2 samples");
  }
  ExportData d;
  d.signal.T = run.T();
  d.meta.project_name = project.name;
  d.meta.project_hash = io::projectHash(project);
  const double g = run.project.arm.gear_ratio;
  switch (signal) {
    case SignalKind::kTaught:
      d.signal.values = run.hub;
      d.signal.velocity = run.hub_vel;
      d.meta.signal_name = "u";
      d.meta.signal_description = "hub angle theta for the desired tip trajectory (rad)";
      break;
    case SignalKind::kObjective:
      d.signal.values = run.tip_target;
      d.meta.signal_name = "r";
      d.meta.signal_description = "desired tip trajectory W_s/l (rad)";
      break;
    case SignalKind::kMotor:
      d.signal.values = run.motor;
      d.signal.velocity = g * run.hub_vel;
      d.meta.signal_name = "motor";
      d.meta.signal_description =
          "motor angle gear_ratio * hub angle (rad), gear_ratio " + std::to_string(g);
      break;
  }
  addSeries(d, "tip_target", "rad", run.tip_target);
  addSeries(d, "hub", "rad", run.hub);
  addSeries(d, "hub_vel", "rad/s", run.hub_vel);
  addSeries(d, "hub_acc", "rad/s^2", run.hub_acc);
  addSeries(d, "motor", "rad", run.motor);
  addSeries(d, "tip_forward", "rad", run.tip_forward);
  addSeries(d, "tip_rigid", "rad", run.tip_rigid);
  addSeries(d, "hub_error_estimate", "rad", run.hub_error_estimate);
  return d;
}

}  // namespace flexteach::pipeline
