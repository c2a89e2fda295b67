#include "flexteach/pipeline/export_multi.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/common/version.hpp"
#include "flexteach/pipeline/export_run.hpp"

namespace flexteach::pipeline {

namespace {

using io::exporting::ExportData;
using io::exporting::ExportParams;
using io::exporting::Format;
using io::exporting::SignalKind;
using io::exporting::Unit;

Result<ExportData> axisData(const AxisRun& a, SignalKind signal) {
  auto d = a.kind == io::AxisKind::kBelt ? beltExportData(a.project, *a.belt, signal)
                                         : armExportData(a.project, *a.arm, signal);
  if (!d) return fail(d.error().withContext("axis " + a.name));
  return d;
}

std::string g17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string oneLine(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return s;
}

std::string sanitise(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    s += ok ? c : '_';
  }
  return s;
}

// Output value of one sample: scaled, or rounded counts.
std::string cell(double rad, const ExportParams& params) {
  const double v = params.scale() * rad;
  if (params.unit == Unit::kCounts) return std::to_string(std::llround(v));
  return g17(v);
}

// Every value must be finite, and fit INT32 when written as counts.
Result<void> checkCombinedValues(const MultiTable& table, const ExportParams& params) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    for (Eigen::Index k = 0; k < table.columns[c].size(); ++k) {
      const double v = params.scale() * table.columns[c][k];
      if (!std::isfinite(v) || (params.unit == Unit::kCounts && std::abs(v) > 2147483647.0)) {
        return fail(ErrorCode::kInvalidArgument,
                    "axis " + table.names[c] + ": sample " + std::to_string(k) + " value " +
                        formatNumber(v) + " " + std::string(io::exporting::unitName(params.unit)) +
                        " is not finite or does not fit INT32 counts");
      }
    }
  }
  return {};
}

using Meta = std::vector<std::pair<std::string, std::string>>;

Meta combinedMeta(const io::Project& project, const MultiRun& run, const MultiTable& table,
                  const ExportParams& params, const std::string& names) {
  const std::string unit(io::exporting::unitName(params.unit));
  const std::string signal(io::exporting::signalKindName(params.signal));
  std::string offsets;
  for (std::size_t c = 0; c < run.axes.size(); ++c) {
    offsets += (c ? "," : "") + g17(run.axes[c].time_offset);
  }
  return {{"format", "flexteach-multi-export"},
          {"format_version", "1"},
          {"project", oneLine(project.name)},
          {"project_hash", io::projectHash(project)},
          {"signal", signal},
          {"unit", unit},
          {"scale", g17(params.scale())},
          {"T_s", g17(table.T)},
          {"samples", std::to_string(table.t.size())},
          {"axes", oneLine(names)},
          {"time_offsets_s", offsets},
          {"move_time_s", g17(run.move_time)},
          {"motion_start_s", g17(run.motion_start)},
          {"flexteach_version", kVersionString},
          {"created", io::exporting::utcNow()}};
}

std::string combinedCsv(const MultiTable& table, const ExportParams& params, const Meta& meta) {
  const std::string unit(io::exporting::unitName(params.unit));
  const auto n = static_cast<std::size_t>(table.t.size());
  std::string text;
  for (const auto& [k, v] : meta) text += "#" + k + "=" + v + "\n";
  text += "t_s";
  for (const auto& name : table.names) text += "," + oneLine(name) + "_" + unit;
  text += "\n";
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    text += g17(table.t[i]);
    for (const auto& col : table.columns) text += "," + cell(col[i], params);
    text += "\n";
  }
  return text;
}

std::string combinedJson(const MultiRun& run, const MultiTable& table, const ExportParams& params,
                         const Meta& meta) {
  nlohmann::json j;
  j["format"] = "flexteach-multi-export";
  j["format_version"] = 1;
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : meta) m[k] = v;
  j["metadata"] = m;
  j["t"] = std::vector<double>(table.t.data(), table.t.data() + table.t.size());
  nlohmann::json axes = nlohmann::json::array();
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    nlohmann::json values = nlohmann::json::array();
    for (Eigen::Index k = 0; k < table.columns[c].size(); ++k) {
      const double v = params.scale() * table.columns[c][k];
      if (params.unit == Unit::kCounts) {
        values.push_back(std::llround(v));
      } else {
        values.push_back(v);
      }
    }
    axes.push_back(
        {{"name", table.names[c]}, {"time_offset_s", run.axes[c].time_offset}, {"values", values}});
  }
  j["axes"] = axes;
  return j.dump(1) + "\n";
}

io::exporting::ExportSummary combinedSummary(const MultiTable& table, const ExportParams& params,
                                             const std::filesystem::path& path,
                                             const std::string& names) {
  const auto n = static_cast<std::size_t>(table.t.size());
  io::exporting::ExportSummary s;
  s.format = params.format;
  s.file = path.string();
  s.samples = n;
  s.cycle = table.T;
  s.source_T = table.T;
  s.unit = std::string(io::exporting::unitName(params.unit));
  s.scale = params.scale();
  s.resampling = "none";
  s.velocity_source = "none";
  s.final_value = table.columns.empty() ? 0.0 : params.scale() * table.columns[0][n - 1];
  nlohmann::json finals = nlohmann::json::object();
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    finals[table.names[c]] = params.scale() * table.columns[c][n - 1];
  }
  s.details = {{"axes", names}, {"final_values", finals}};
  return s;
}

Result<io::exporting::ExportSummary> writeCombined(const io::Project& project, const MultiRun& run,
                                                   const ExportParams& params,
                                                   const std::filesystem::path& path) {
  auto table = multiTable(run, params.signal);
  if (!table) return fail(table.error());
  if (params.cycle && std::abs(*params.cycle - table->T) > 1e-9 * table->T) {
    return fail(ErrorCode::kUnsupported,
                "the combined multi-axis " + std::string(io::exporting::formatName(params.format)) +
                    " export is written on the axes' period T = " + formatNumber(table->T) +
                    " s; resampling to cycle " + formatNumber(*params.cycle) +
                    " s is not supported (use a per-axis format)");
  }
  if (auto ok = checkCombinedValues(*table, params); !ok) return fail(ok.error());
  std::string names;
  for (std::size_t c = 0; c < run.axes.size(); ++c) names += (c ? "," : "") + run.axes[c].name;
  const Meta meta = combinedMeta(project, run, *table, params, names);
  const std::string text = params.format == Format::kCsv ? combinedCsv(*table, params, meta)
                                                         : combinedJson(run, *table, params, meta);
  if (auto w = common::writeFileAtomically(path, text); !w) return fail(w.error());
  return combinedSummary(*table, params, path, names);
}

}  // namespace

Result<MultiTable> multiTable(const MultiRun& run, SignalKind signal) {
  if (run.axes.empty()) return fail(ErrorCode::kInvalidArgument, "the multi-axis run has no axes");
  MultiTable t;
  std::vector<ExportData> data;
  for (const AxisRun& a : run.axes) {
    auto d = axisData(a, signal);
    if (!d) return fail(d.error());
    data.push_back(std::move(*d));
  }
  t.T = data[0].signal.T;
  for (std::size_t i = 1; i < data.size(); ++i) {
    if (std::abs(data[i].signal.T - t.T) > 1e-12 * t.T) {
      return fail(ErrorCode::kInvalidArgument,
                  "the combined export needs one period for every axis: axis " + run.axes[0].name +
                      " has T = " + formatNumber(t.T) + " s, axis " + run.axes[i].name +
                      " has T = " + formatNumber(data[i].signal.T) +
                      " s (set the same motion.T / tip_motion.T, or export a per-axis format)");
    }
  }
  std::vector<Eigen::Index> offset;
  Eigen::Index rows = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double o = run.axes[i].time_offset / t.T;
    const double r = std::round(o);
    if (std::abs(o - r) > 1e-6) {
      return fail(ErrorCode::kInvalidArgument,
                  "axis " + run.axes[i].name + ": its start " +
                      formatNumber(run.axes[i].time_offset) +
                      " s on the common time line is not a whole number of periods T = " +
                      formatNumber(t.T) + " s (make tip_motion.delay a multiple of T)");
    }
    offset.push_back(static_cast<Eigen::Index>(r));
    rows = std::max(rows, offset.back() + data[i].signal.values.size());
  }
  t.t.resize(rows);
  for (Eigen::Index k = 0; k < rows; ++k) t.t[k] = static_cast<double>(k) * t.T;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Eigen::VectorXd& v = data[i].signal.values;
    Eigen::VectorXd col(rows);
    for (Eigen::Index k = 0; k < rows; ++k) {
      col[k] = v[std::clamp<Eigen::Index>(k - offset[i], 0, v.size() - 1)];
    }
    t.names.push_back(run.axes[i].name);
    t.columns.push_back(std::move(col));
  }
  return t;
}

std::filesystem::path axisExportPath(const std::filesystem::path& path, const std::string& axis,
                                     std::string_view extension) {
  const std::string ext = path.has_extension() ? path.extension().string() : std::string(extension);
  std::filesystem::path out = path.parent_path();
  out /= path.stem().string() + "-" + sanitise(axis) + ext;
  return out;
}

Result<MultiExportResult> exportMulti(const io::Project& project, const MultiRun& run,
                                      const ExportParams& params,
                                      const std::filesystem::path& path) {
  if (auto v = params.validate(); !v) return fail(v.error());
  MultiExportResult out;
  if (params.format == Format::kCsv || params.format == Format::kJson) {
    auto s = writeCombined(project, run, params, path);
    if (!s) return fail(s.error());
    out.files.push_back({"", std::move(*s)});
    return out;
  }
  const auto exporter = io::exporting::makeExporter(params.format);
  for (const AxisRun& a : run.axes) {
    auto d = axisData(a, params.signal);
    if (!d) return fail(d.error());
    const auto file = axisExportPath(path, a.name, exporter->extension());
    auto s = exporter->write(*d, params, file);
    if (!s) return fail(s.error().withContext("axis " + a.name));
    for (const auto& w : s->warnings) out.warnings.push_back({w.code, a.name + ": " + w.message});
    out.files.push_back({a.name, std::move(*s)});
  }
  return out;
}

}  // namespace flexteach::pipeline
