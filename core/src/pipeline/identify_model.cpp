#include "flexteach/pipeline/identify_model.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "record_support.hpp"
#include "require_belt.hpp"

namespace flexteach::pipeline {

namespace {
using detail::toVector;

using identification::BeltParam;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::optional<std::size_t> findInput(const io::LogTable& t) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const std::string n = lower(t.columns[i].name);
    if (n == "u") return i;
  }
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const std::string n = lower(t.columns[i].name);
    for (const char* k : {"taught", "input", "reference", "command"}) {
      if (n.find(k) != std::string::npos) return i;
    }
  }
  return std::nullopt;
}

std::string joinFree(const std::vector<BeltParam>& free) {
  std::string s;
  for (BeltParam p : free) s += (s.empty() ? "" : ", ") + std::string(beltParamName(p));
  return s;
}

// The common part: data on the input's axis, the fit, the identified project.
Result<ModelIdentification> run(const io::Project& project, identification::IdentifyData data,
                                bool input_from_project, const std::string& source,
                                const IdentifyModelOptions& o) {
  identification::IdentifyParams ip;
  ip.initial = project.belt.drive;
  ip.free = o.free;
  ip.bounds = o.bounds;
  ip.max_offset_s = o.max_offset_s;
  ip.cancel = o.cancel;
  auto fit = identification::identifyBelt(data, ip);
  if (!fit) return fail(fit.error());
  ModelIdentification out;
  out.project = project;
  out.source = source;
  out.input_from_project = input_from_project;
  out.T = data.T;
  out.warnings = fit->warnings;
  out.identified = project;
  out.identified.belt.drive = fit->params;
  out.identified.name = project.name + " (identified)";
  std::ostringstream notes;
  notes << "Drive model identified from the log \"" << source << "\" (free: " << joinFree(o.free)
        << "; input: " << (input_from_project ? "the project's taught data" : "the log's column")
        << "; RMS residual";
  for (const auto& c : fit->channels)
    notes << " " << c.channel << " " << formatNumber(c.rms) << " rad";
  notes << ").";
  if (!project.notes.empty()) notes << " Original notes: " << project.notes;
  out.identified.notes = notes.str();
  out.fit = std::move(*fit);
  return out;
}

Result<void> requireBelt(const io::Project& project) {
  if (auto k = detail::requireBeltKind(project, "model identification"); !k) return fail(k.error());
  return project.validate();
}

// The project's own taught data (runBelt's compensated u) at its T.
Result<std::pair<Eigen::VectorXd, double>> projectInput(const io::Project& project,
                                                        const IdentifyModelOptions& o) {
  BeltRunOptions ro;
  ro.cancel = o.cancel;
  ro.uncompensated = false;  // only the taught data is read
  ro.analytic_check = false;
  auto r = runBelt(project, ro);
  if (!r) return fail(r.error());
  return std::pair{std::move(r->compensated.u), r->objective.T};
}

}  // namespace

IdentifyColumns guessIdentifyColumns(const io::LogTable& table) {
  IdentifyColumns out;
  const auto input = findInput(table);
  // Guess the rest on a header-only copy without the input column, then map indices back.
  io::LogTable rest;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    if (input && i == *input) continue;
    rest.columns.push_back({table.columns[i].name, table.columns[i].unit, {}});
    index.push_back(i);
  }
  storage::ChannelMap m = storage::guessChannelMap(rest);
  auto back = [&](storage::ChannelSpec& s) {
    const std::size_t k = std::stoul(s.column.substr(1)) - 1;
    if (k < index.size()) s.column = "#" + std::to_string(index[k] + 1);
  };
  back(m.time);
  if (m.motor) back(*m.motor);
  if (m.load) back(*m.load);
  out.channels = m;
  if (input) out.input = storage::ChannelSpec{"#" + std::to_string(*input + 1), std::nullopt};
  return out;
}

Result<IdentifyColumns> parseIdentifyColumns(const io::LogTable& table, std::string_view text) {
  IdentifyColumns out = guessIdentifyColumns(table);
  out.channels.motor.reset();
  out.channels.load.reset();
  out.input.reset();
  std::stringstream ss{std::string(text)};
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      return fail(ErrorCode::kInvalidArgument,
                  "the column map expects role=COLUMN items (roles time, input, motor, load), "
                  "got \"" +
                      item + "\"");
    }
    const std::string role = item.substr(0, eq), col = item.substr(eq + 1);
    if (auto c = storage::findColumn(table, col); !c) return fail(c.error());
    const storage::ChannelSpec spec{col, std::nullopt};
    if (role == "time") {
      out.channels.time = spec;
    } else if (role == "input" || role == "u") {
      out.input = spec;
    } else if (role == "motor") {
      out.channels.motor = spec;
    } else if (role == "load") {
      out.channels.load = spec;
    } else {
      return fail(ErrorCode::kInvalidArgument,
                  "unknown role \"" + role + "\" in the column map (time, input, motor or load)");
    }
  }
  return out;
}

Result<ModelIdentification> identifyModel(const io::Project& project, const io::LogTable& table,
                                          const IdentifyColumns& columns,
                                          const std::string& source_name,
                                          const IdentifyModelOptions& options) {
  if (auto r = requireBelt(project); !r) return fail(r.error());
  // The same mapping and unit conversion as `log import`.
  auto m = storage::makeMeasurement(0, table, columns.channels, source_name, "");
  if (!m) return fail(m.error());
  identification::IdentifyData data;
  const storage::Series* t = storage::findSeries(m->series, "t");
  data.t = toVector(t->values);
  if (const auto* s = storage::findSeries(m->series, "motor_pos")) data.motor = toVector(s->values);
  if (const auto* s = storage::findSeries(m->series, "load_pos")) data.load = toVector(s->values);
  bool from_project = true;
  if (columns.input) {
    auto i = storage::findColumn(table, columns.input->column);
    if (!i) return fail(i.error());
    const io::LogColumn& col = table.columns[*i];
    double scale = 1.0;
    if (columns.input->scale) {
      scale = *columns.input->scale;
    } else {
      auto sc = storage::unitScale(col.unit, false);
      if (!sc) return fail(sc.error().withContext("column \"" + col.name + "\""));
      scale = *sc;
    }
    if (col.values.size() != static_cast<std::size_t>(data.t.size())) {  // another time base
      return fail(ErrorCode::kInvalidArgument,
                  "input column \"" + col.name + "\" has " + std::to_string(col.values.size()) +
                      " values, the measurement " + std::to_string(data.t.size()) +
                      " (a channel of another time base?)");
    }
    data.u = toVector(col.values) * scale;
    const Eigen::Index n = data.t.size();
    data.T = n > 1 ? (data.t[n - 1] - data.t[0]) / static_cast<double>(n - 1) : 0.0;
    from_project = false;
  } else {
    auto u = projectInput(project, options);
    if (!u) return fail(u.error());
    data.u = std::move(u->first);
    data.T = u->second;
  }
  auto out = run(project, std::move(data), from_project, source_name, options);
  if (out && !from_project && std::abs(out->T - project.belt.motion.T) > 1e-6 * out->T) {
    out->warnings.push_back(
        {"log_period_differs", "the log's period " + formatNumber(out->T) +
                                   " s differs from the project's servo period " +
                                   formatNumber(project.belt.motion.T) +
                                   " s: the model holds the logged input for one log period"});
  }
  return out;
}

Result<ModelIdentification> identifyModel(const io::Project& project,
                                          const storage::MeasurementRecord& measurement,
                                          const IdentifyModelOptions& options) {
  if (auto r = requireBelt(project); !r) return fail(r.error());
  const storage::Series* t = storage::findSeries(measurement.series, "t");
  if (t == nullptr) {
    return fail(ErrorCode::kInvalidArgument, "the measurement has no time series \"t\"");
  }
  identification::IdentifyData data;
  data.t = toVector(t->values);
  if (const auto* s = storage::findSeries(measurement.series, "motor_pos"))
    data.motor = toVector(s->values);
  if (const auto* s = storage::findSeries(measurement.series, "load_pos"))
    data.load = toVector(s->values);
  auto u = projectInput(project, options);
  if (!u) return fail(u.error());
  data.u = std::move(u->first);
  data.T = u->second;
  return run(project, std::move(data), true, measurement.source_name, options);
}

Result<ModelIdentification> identifyModel(const storage::RunRecord& run,
                                          const storage::MeasurementRecord& measurement,
                                          const IdentifyModelOptions& options) {
  if (measurement.run_id != run.id) {
    return fail(ErrorCode::kInvalidArgument,
                "measurement " + std::to_string(measurement.id) + " belongs to run " +
                    std::to_string(measurement.run_id) + ", not to run " + std::to_string(run.id));
  }
  if (!run.project_json) {
    return fail(ErrorCode::kInvalidArgument,
                "run " + std::to_string(run.id) + " has no stored project to start from");
  }
  auto project = io::parseProject(*run.project_json);
  if (!project) return fail(project.error().withContext("run " + std::to_string(run.id)));
  return identifyModel(*project, measurement, options);
}

nlohmann::json toJson(const ModelIdentification& r) {
  using nlohmann::json;
  const auto& f = r.fit;
  json params = json::array();
  for (const auto& p : f.identified) {
    params.push_back({{"name", beltParamName(p.param)},
                      {"unit", beltParamUnit(p.param)},
                      {"project", p.initial},
                      {"identified", p.value},
                      {"std_error", p.std_error},
                      {"ci95", {p.ci_low, p.ci_high}},
                      {"at_bound", p.at_bound}});
  }
  json channels = json::array();
  for (const auto& c : f.channels) {
    channels.push_back({{"channel", c.channel}, {"rms", c.rms}, {"samples", c.residual.size()}});
  }
  json matrix = json::array();
  for (Eigen::Index i = 0; i < f.correlation.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < f.correlation.cols(); ++j) row.push_back(f.correlation(i, j));
    matrix.push_back(row);
  }
  json warnings = json::array();
  for (const auto& w : r.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  const auto& d = f.params;
  return {{"source", r.source},
          {"input", r.input_from_project ? "project" : "log"},
          {"T", r.T},
          {"parameters", params},
          {"offset",
           {{"s", f.offset_s},
            {"samples", r.T > 0 ? f.offset_s / r.T : 0.0},
            {"initial_s", f.offset_initial_s},
            {"std_error", f.offset_std_error},
            {"fitted", f.offset_fitted}}},
          {"channels", channels},
          {"correlation", {{"names", f.names}, {"matrix", matrix}}},
          {"condition_number", f.condition_number},
          {"sigma", f.sigma},
          {"residuals", f.residuals},
          {"iterations", f.iterations},
          {"evaluations", f.evaluations},
          {"converged", f.converged},
          {"stop_reason", f.stop_reason},
          {"drive",
           {{"Kp", d.Kp},
            {"Kv", d.Kv},
            {"J_M", d.J_M},
            {"J_L", d.J_L},
            {"K_L", d.K_L},
            {"D_L", d.D_L}}},
          {"warnings", warnings}};
}

}  // namespace flexteach::pipeline
