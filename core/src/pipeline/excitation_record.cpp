// The excitation run as an experiment-log record, as exporter input and as JSON.
#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/storage/records.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::addSeries;
using nlohmann::json;

json limitJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json peakJson(double peak, const std::optional<double>& limit) {
  return {{"peak", peak},
          {"limit", limitJson(limit)},
          {"ratio", limit ? json(peak / *limit) : json(nullptr)}};
}

json peaksJson(const ExcitationRun& run) {
  const auto& p = run.peaks;
  const auto& l = run.project.belt.motion.motor_limits;
  return {{"command_velocity", peakJson(p.command_velocity, l.velocity)},
          {"motor_velocity", peakJson(p.motor_velocity, l.velocity)},
          {"command_acceleration", peakJson(p.command_acceleration, l.acceleration)},
          {"motor_acceleration", peakJson(p.motor_acceleration, l.acceleration)},
          {"motor_torque", peakJson(p.motor_torque, l.torque)}};
}

double lineSpacing(const ExcitationRun& run) {
  const auto& sp = run.design.spectrum.f_hz;
  return sp.size() > 1 ? sp[1] - sp[0] : 0.0;
}

json warningsJson(const std::vector<Warning>& ws) {
  json out = json::array();
  for (const auto& w : ws) out.push_back({{"code", w.code}, {"message", w.message}});
  return out;
}
}  // namespace

storage::RunRecord excitationRunRecord(const io::Project& project, const ExcitationRun& run) {
  storage::RunRecord r;
  r.kind = "excitation";
  r.name = project.name + " (excitation)";
  r.notes = project.notes;
  r.project_json = io::serializeProject(effectiveProject(run));
  const io::ExcitationSection& s = run.section;
  const excitation::ExcitationSignal& sig = run.design.signal;
  r.parameters = {{"kind", std::string(excitation::signalKindName(s.kind))},
                  {"f_low_hz", s.f_low_hz},
                  {"f_high_hz", s.f_high_hz},
                  {"T", run.T},
                  {"amplitude", run.design.amplitude},
                  {"periodic", sig.periodic},
                  {"period_samples", sig.period_samples},
                  {"periods", sig.periods},
                  {"discard_periods", s.discard_periods},
                  {"signal_samples", run.signal_samples},
                  {"duration_s", static_cast<double>(run.signal_samples) * run.T},
                  {"margin", s.margin},
                  {"prbs_order", s.prbs_order},
                  {"divider", s.divider},
                  {"fade_s", s.fade_s},
                  {"base", std::string(io::excitationBaseName(s.base))},
                  {"start_position", s.start_position},
                  {"spectrum", {{"f0_hz", 0.0}, {"df_hz", lineSpacing(run)}}}};
  const auto& l = run.project.belt.motion.motor_limits;
  r.metrics = {{"crest_factor", sig.crest_factor},
               {"lines", sig.lines.size()},
               {"binding_limit", run.design.binding_limit},
               {"peaks", peaksJson(run)},
               {"limits",
                {{"velocity", limitJson(l.velocity)},
                 {"acceleration", limitJson(l.acceleration)},
                 {"torque", limitJson(l.torque)}}}};
  r.status = run.warnings.empty() ? storage::RunStatus::kOk : storage::RunStatus::kWarnings;
  addSeries(r, "u", "rad", run.T, 0.0, run.u);
  addSeries(r, "excitation", "rad", run.T, 0.0, sig.e);
  addSeries(r, "sim_motor_pos", "rad", run.T, 0.0, run.motor_pos);
  addSeries(r, "sim_load_pos", "rad", run.T, 0.0, run.load_pos);
  addSeries(r, "spectrum", "rad", lineSpacing(run), 0.0, run.design.spectrum.amplitude);
  return r;
}

Result<io::exporting::ExportData> excitationExportData(const ExcitationRun& run,
                                                       io::exporting::SignalKind signal) {
  using io::exporting::SignalKind;
  if (run.u.size() < 2) {
    return fail(ErrorCode::kInvalidArgument, "the excitation has fewer than 2 samples");
  }
  const io::Project p = effectiveProject(run);
  io::exporting::ExportData d;
  d.signal.T = run.T;
  d.meta.project_name = p.name;
  d.meta.project_hash = io::projectHash(p);
  const std::string what = std::string(excitation::signalKindName(run.section.kind)) + " " +
                           formatNumber(run.section.f_low_hz) + "–" +
                           formatNumber(run.section.f_high_hz) + " Hz, amplitude " +
                           formatNumber(run.design.amplitude) + " rad";
  switch (signal) {
    case SignalKind::kTaught:
      d.signal.values = run.u;
      d.meta.signal_name = "u";
      d.meta.signal_description = "excitation taught data u = start (+ move) + e (rad), " + what;
      break;
    case SignalKind::kObjective:
      d.signal.values = run.base;
      d.meta.signal_name = "r";
      d.meta.signal_description = "excitation base: start position (+ move) without e (rad)";
      break;
    case SignalKind::kMotor:
      return fail(ErrorCode::kInvalidArgument,
                  "signal motor is the arm's motor angle; an excitation exports u or r");
  }
  // e held at its last value past its end, as u.
  Eigen::VectorXd e = run.u - run.base;
  d.series.push_back({"excitation", "rad", e});
  d.series.push_back({"sim_motor_pos", "rad", run.motor_pos});
  d.series.push_back({"sim_load_pos", "rad", run.load_pos});
  return d;
}

json toJson(const ExcitationRun& run) {
  const io::ExcitationSection& s = run.section;
  const excitation::ExcitationSignal& sig = run.design.signal;
  return {{"project", run.project.name},
          {"kind", std::string(excitation::signalKindName(s.kind))},
          {"band", {{"f_low_hz", s.f_low_hz}, {"f_high_hz", s.f_high_hz}}},
          {"T", run.T},
          {"samples", run.u.size()},
          {"signal_samples", run.signal_samples},
          {"duration_s", static_cast<double>(run.u.size()) * run.T},
          {"periodic", sig.periodic},
          {"period_samples", sig.period_samples},
          {"periods", sig.periods},
          {"discard_periods", s.discard_periods},
          {"line_spacing_hz", lineSpacing(run)},
          {"lines", sig.lines.size()},
          {"amplitude", run.design.amplitude},
          {"requested_amplitude", s.amplitude},
          {"margin", s.margin},
          {"base", std::string(io::excitationBaseName(s.base))},
          {"start_position", s.start_position},
          {"crest_factor", sig.crest_factor},
          {"peaks", peaksJson(run)},
          {"binding_limit",
           run.design.binding_limit.empty() ? json(nullptr) : json(run.design.binding_limit)},
          {"warnings", warningsJson(run.warnings)}};
}

}  // namespace flexteach::pipeline
