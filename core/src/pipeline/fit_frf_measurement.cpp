// The FRF fit of a measured excitation run (see the header).

#include "flexteach/pipeline/fit_frf_measurement.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "flexteach/io/project.hpp"
#include "flexteach/storage/records.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {
namespace {
using detail::toVector;

Result<io::Project> storedProject(const storage::RunRecord& run) {
  if (!run.project_json) {
    return fail(ErrorCode::kInvalidArgument,
                "run " + std::to_string(run.id) + " has no stored project to start the fit from");
  }
  auto project = io::parseProject(*run.project_json);
  if (!project) return fail(project.error().withContext("run " + std::to_string(run.id)));
  if (project->kind != io::ProjectKind::kBelt) {
    return fail(ErrorCode::kInvalidArgument, "run " + std::to_string(run.id) +
                                                 " is not of a belt project (the FRF fit fits the "
                                                 "belt model)");
  }
  return project;
}

// identifyBelt on the run's u and the measured positions, from the same start as the FRF fit.
Result<identification::IdentifyResult> timeDomainFit(const storage::RunRecord& run,
                                                     const storage::MeasurementRecord& m,
                                                     const FitFrfMeasurement& r) {
  const storage::Series* t = storage::findSeries(m.series, "t");
  const storage::Series* u = nullptr;
  for (const auto& s : run.series) {
    if (s.name == "u") u = &s;
  }
  if (t == nullptr || u == nullptr || t->values.empty()) {
    return fail(ErrorCode::kInvalidArgument,
                "time domain: the run has no u or the measurement no t");
  }
  if (t->values.front() != 0.0) {
    return fail(ErrorCode::kInvalidArgument,
                "time domain: measurement " + std::to_string(m.id) +
                    " starts at t0 = " + std::to_string(t->values.front()) +
                    " s; the comparison needs a log that starts at u's first sample (t0 = 0)");
  }
  identification::IdentifyData data;
  data.u = toVector(u->values);
  data.T = r.frf.T;
  data.t = toVector(t->values);
  if (const auto* s = storage::findSeries(m.series, "motor_pos")) data.motor = toVector(s->values);
  if (const auto* s = storage::findSeries(m.series, "load_pos")) data.load = toVector(s->values);
  identification::IdentifyParams p;
  p.initial = r.initial;
  p.free.clear();  // the parameters the FRF fit freed, so both fits estimate the same ones
  for (const auto& q : r.fit.identified) p.free.push_back(q.param);
  if (p.free.empty()) p.free = identification::defaultFreeParams();
  auto fit = identification::identifyBelt(data, p);
  if (!fit) return fail(fit.error().withContext("time domain"));
  return fit;
}

}  // namespace

Result<void> FitFrfMeasurementParams::validate() const {
  if (auto v = frf.validate(); !v) return v;
  return fit.validate();
}

Result<FitFrfMeasurement> fitFrfOfMeasurement(const storage::RunRecord& run,
                                              const storage::MeasurementRecord& measurement,
                                              const FitFrfMeasurementParams& params) {
  if (auto v = params.validate(); !v) return fail(v.error());
  FitFrfMeasurement r;
  auto project = storedProject(run);
  if (!project) return fail(project.error());
  r.initial = project->belt.drive;
  auto frf = frfOfMeasurement(run, measurement, params.frf);
  if (!frf) return fail(frf.error());
  r.frf = std::move(*frf);
  auto data = frfDataFromEstimate(r.frf.frf, r.frf.T, params.roles);
  if (!data) return fail(data.error());
  identification::FitFrfParams fp = params.fit;
  fp.initial = r.initial;
  auto fit = identification::fitFrf(*data, fp);
  if (!fit) return fail(fit.error());
  r.fit = std::move(*fit);
  r.fitted = std::move(*project);
  r.fitted.belt.drive = r.fit.params;
  r.fitted.name += " (FRF fit)";
  r.warnings = r.frf.warnings;
  r.warnings.insert(r.warnings.end(), r.fit.warnings.begin(), r.fit.warnings.end());
  if (params.compare_time_domain) {
    auto time = timeDomainFit(run, measurement, r);
    if (!time) return fail(time.error());
    auto comparison = compareFits(r.fit, *time);
    if (!comparison) return fail(comparison.error());
    r.time_domain = std::move(*time);
    r.comparison = std::move(*comparison);
  }
  return r;
}

nlohmann::json toJson(const FitFrfMeasurement& r) {
  using nlohmann::json;
  json frf = toJson(r.frf);
  frf.erase("channels");  // the per-line estimate is `frf`'s output; the fit carries its lines
  const belt::BeltParams& d = r.initial;
  json warnings = json::array();
  for (const auto& w : r.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  json out = {{"run_id", r.frf.run_id},
              {"measurement_id", r.frf.measurement_id},
              {"frf", frf},
              {"initial",
               {{"Kp", d.Kp},
                {"Kv", d.Kv},
                {"J_M", d.J_M},
                {"J_L", d.J_L},
                {"K_L", d.K_L},
                {"D_L", d.D_L}}},
              {"fit", toJson(r.fit)},
              {"warnings", warnings}};
  if (r.comparison) out["comparison"] = toJson(*r.comparison);
  return out;
}

}  // namespace flexteach::pipeline
