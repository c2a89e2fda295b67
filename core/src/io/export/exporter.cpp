#include "flexteach/io/export/exporter.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/version.hpp"
#include "flexteach/io/export/formats.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace detail {

std::string g17(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::string shortest(double value) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

std::string oneLine(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (std::iscntrl(static_cast<unsigned char>(c))) c = ' ';
  }
  return out;
}

std::string valueColumn(const ExportData& data, const ExportParams& params) {
  const std::string name = data.meta.signal_name.empty() ? "value" : data.meta.signal_name;
  return name + "_" + std::string(unitName(params.unit));
}

KeyValues metadata(const ExportData& data, const ExportParams& params, double source_T,
                   double cycle, std::size_t samples, std::string_view resampling,
                   std::string_view velocity_source) {
  const ExportMetadata& m = data.meta;
  KeyValues kv{
      {"format_version", std::to_string(kFileFormatVersion)},
      {"format", std::string(formatName(params.format))},
      {"project_name", oneLine(m.project_name)},
      {"project_hash", oneLine(m.project_hash)},
      {"signal", oneLine(m.signal_name)},
  };
  if (!m.signal_description.empty())
    kv.emplace_back("signal_description", oneLine(m.signal_description));
  kv.emplace_back("unit", std::string(unitName(params.unit)));
  kv.emplace_back("scale",
                  shortest(params.scale()) + " " + std::string(unitName(params.unit)) + "/rad");
  kv.emplace_back("sign", params.invert ? "-1" : "+1");
  if (params.unit == Unit::kCounts) {
    kv.emplace_back("counts_per_rev", shortest(params.counts_per_rev));
    kv.emplace_back("gear_ratio", shortest(params.gear_ratio));
    kv.emplace_back("rounding", "half away from zero, remainder carried (|error| <= 0.5 count)");
  }
  if (params.unit == Unit::kMm) kv.emplace_back("pulley_radius_m", shortest(params.pulley_radius));
  kv.emplace_back("T_s", shortest(source_T));
  kv.emplace_back("cycle_s", shortest(cycle));
  kv.emplace_back("samples", std::to_string(samples));
  kv.emplace_back("resampling", std::string(resampling));
  if (resampling == "exact" && !data.signal.exact_form.empty()) {
    kv.emplace_back("exact_form", oneLine(data.signal.exact_form));
  }
  if (velocity_source != "none") kv.emplace_back("velocity_source", std::string(velocity_source));
  kv.emplace_back("flexteach_version",
                  m.flexteach_version.empty() ? kVersionString : oneLine(m.flexteach_version));
  kv.emplace_back("created", m.created.empty() ? utcNow() : oneLine(m.created));
  return kv;
}

ExportSummary summaryOf(const ExportParams& params, const PreparedSignal& p) {
  ExportSummary s;
  s.format = params.format;
  s.samples = static_cast<std::size_t>(p.size());
  s.cycle = p.cycle;
  s.source_T = p.source_T;
  s.unit = std::string(unitName(params.unit));
  s.scale = params.scale();
  s.resampling = p.resampling;
  s.velocity_source = p.velocity_source;
  s.final_value = p.value[p.size() - 1];
  if (p.counts) {
    s.final_count = p.counts->finalCount();
    s.peak_increment = p.counts->peak_increment;
    s.max_remainder = p.counts->max_remainder;
  }
  s.warnings = p.warnings;
  return s;
}

std::string metadataLines(const KeyValues& kv, std::string_view prefix) {
  std::string out;
  for (const auto& [k, v] : kv) out += std::string(prefix) + k + "=" + v + "\n";
  return out;
}

}  // namespace detail

nlohmann::json summaryJson(const ExportSummary& s) {
  nlohmann::json j{{"format", formatName(s.format)},
                   {"file", s.file},
                   {"samples", s.samples},
                   {"cycle", s.cycle},
                   {"T", s.source_T},
                   {"unit", s.unit},
                   {"scale", s.scale},
                   {"resampling", s.resampling},
                   {"velocity_source", s.velocity_source},
                   {"final_value", s.final_value},
                   {"details", s.details}};
  if (s.final_count) j["final_count"] = *s.final_count;
  if (s.peak_increment) j["peak_increment"] = *s.peak_increment;
  if (s.max_remainder) j["max_remainder"] = *s.max_remainder;
  nlohmann::json w = nlohmann::json::array();
  for (const auto& x : s.warnings) w.push_back({{"code", x.code}, {"message", x.message}});
  j["warnings"] = w;
  return j;
}

Result<ExportSummary> Exporter::write(const ExportData& data, const ExportParams& params,
                                      const std::filesystem::path& path) const {
  auto r = render(data, params);
  if (!r) return fail(r.error());
  if (auto w = common::writeFileAtomically(path, r->text); !w) return fail(w.error());
  r->summary.file = path.string();
  return r->summary;
}

std::unique_ptr<Exporter> makeExporter(Format format) {
  switch (format) {
    case Format::kCsv:
      return std::make_unique<CsvExporter>();
    case Format::kJson:
      return std::make_unique<JsonExporter>();
    case Format::kCia402:
      return std::make_unique<Cia402Exporter>();
    case Format::kGalil:
      return std::make_unique<GalilExporter>();
    case Format::kPvt:
      return std::make_unique<PvtTableExporter>();
    case Format::kPmac:
      return std::make_unique<PmacExporter>();
    case Format::kLinuxCnc:
      return std::make_unique<LinuxCncExporter>();
    case Format::kCHeader:
      return std::make_unique<CHeaderExporter>();
    case Format::kMat:
      return std::make_unique<MatExporter>();
  }
  return std::make_unique<CsvExporter>();
}

Result<ExportSummary> exportToFile(const ExportData& data, const ExportParams& params,
                                   const std::filesystem::path& path) {
  return makeExporter(params.format)->write(data, params, path);
}

}  // namespace flexteach::io::exporting
