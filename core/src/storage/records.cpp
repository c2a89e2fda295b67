#include "flexteach/storage/records.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "flexteach/common/validate.hpp"

namespace flexteach::storage {

namespace {

Result<void> checkLength(std::string_view field, std::string_view value, std::size_t lo,
                         std::size_t hi) {
  if (value.size() < lo || value.size() > hi) {
    return fail(ErrorCode::kInvalidArgument, std::string(field) + " must have " +
                                                 std::to_string(lo) + "…" + std::to_string(hi) +
                                                 " bytes, got " + std::to_string(value.size()) +
                                                 " (\"" + std::string(value.substr(0, 40)) + "\")");
  }
  return {};
}

Result<void> checkSeriesList(std::string_view owner, const std::vector<Series>& series) {
  std::set<std::string> names;
  for (const auto& s : series) {
    if (auto r = s.validate(); !r) return fail(r.error().withContext(owner));
    if (!names.insert(s.name).second) {
      return fail(ErrorCode::kInvalidArgument,
                  std::string(owner) + ": the series name \"" + s.name + "\" is used twice");
    }
  }
  return {};
}

Result<void> checkObject(std::string_view field, const nlohmann::json& j) {
  if (!j.is_object()) {
    return fail(ErrorCode::kInvalidArgument,
                std::string(field) + " must be a JSON object, got " + j.type_name());
  }
  return {};
}

}  // namespace

const Series* findSeries(const std::vector<Series>& all, std::string_view name) {
  for (const Series& s : all) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

Result<void> Series::validate() const {
  if (auto r = checkLength("series name", name, 1, 200); !r) return r;
  if (auto r = checkLength("series \"" + name + "\" unit", unit, 0, 64); !r) return r;
  if (auto r = requireNonNegative("series \"" + name + "\" dt", dt, "s"); !r) return r;
  return requireFinite("series \"" + name + "\" t0", t0, "s");
}

std::string_view runStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kWarnings:
      return "warnings";
    case RunStatus::kFailed:
      return "failed";
  }
  return "ok";
}

Result<RunStatus> parseRunStatus(std::string_view name) {
  if (name == "ok") return RunStatus::kOk;
  if (name == "warnings") return RunStatus::kWarnings;
  if (name == "failed") return RunStatus::kFailed;
  return fail(ErrorCode::kParse,
              "run status must be ok, warnings or failed, got \"" + std::string(name) + "\"");
}

Result<void> RunRecord::validate() const {
  if (auto r = checkLength("run kind", kind, 1, 64); !r) return r;
  if (auto r = checkLength("run name", name, 0, 1000); !r) return r;
  if (auto r = checkLength("software version", software_version, 0, 64); !r) return r;
  for (const auto& t : tags) {
    if (auto r = checkLength("tag", t, 1, 64); !r) return r;
  }
  if (auto r = checkObject("run parameters", parameters); !r) return r;
  if (auto r = checkObject("run metrics", metrics); !r) return r;
  if (project_json && !nlohmann::json::accept(*project_json)) {
    return fail(ErrorCode::kInvalidArgument, "the run's project is not valid JSON");
  }
  return checkSeriesList("run", series);
}

Result<void> RunFilter::validate() const {
  if (limit < 0) return fail(ErrorCode::kInvalidArgument, "limit must be >= 0");
  if (offset < 0) return fail(ErrorCode::kInvalidArgument, "offset must be >= 0");
  return {};
}

Result<void> MeasurementRecord::validate() const {
  if (run_id <= 0) return fail(ErrorCode::kInvalidArgument, "measurement needs a run id");
  if (auto r = checkLength("measurement source name", source_name, 1, 1000); !r) return r;
  if (auto r = checkLength("measurement format", format, 1, 64); !r) return r;
  if (auto r = checkObject("measurement channel map", channel_map); !r) return r;
  if (series.empty()) {
    return fail(ErrorCode::kInvalidArgument, "a measurement needs at least one series");
  }
  return checkSeriesList("measurement", series);
}

Result<void> ExportRecord::validate() const {
  if (auto r = checkLength("export kind", what, 1, 64); !r) return r;
  if (auto r = checkLength("export destination", destination, 1, 4096); !r) return r;
  return checkObject("export settings", settings);
}

namespace {
nlohmann::json optionalText(const std::optional<std::string>& s) {
  return s ? nlohmann::json(*s) : nlohmann::json(nullptr);
}
nlohmann::json seriesInfoJson(const SeriesInfo& s) {
  return {{"name", s.name}, {"unit", s.unit},   {"dt", s.dt},
          {"t0", s.t0},     {"count", s.count}, {"checksum", s.checksum}};
}
}  // namespace

nlohmann::json toJson(const RunSummary& s) {
  return {{"id", s.id},
          {"created_at", s.created_at},
          {"kind", s.kind},
          {"name", s.name},
          {"notes", s.notes},
          {"tags", s.tags},
          {"status", runStatusName(s.status)},
          {"project_hash", s.project_hash},
          {"series", s.series_count},
          {"measurements", s.measurement_count},
          {"trashed_at", optionalText(s.trashed_at)}};
}

nlohmann::json toJson(const RunRecord& run) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : run.series_info) series.push_back(seriesInfoJson(s));
  return {{"id", run.id},
          {"created_at", run.created_at},
          {"kind", run.kind},
          {"name", run.name},
          {"notes", run.notes},
          {"tags", run.tags},
          {"status", runStatusName(run.status)},
          {"software_version", run.software_version},
          {"project_hash", run.project_hash},
          {"parameters", run.parameters},
          {"metrics", run.metrics},
          {"series", series},
          {"trashed_at", optionalText(run.trashed_at)}};
}

nlohmann::json toJson(const MeasurementSummary& m) {
  return {{"id", m.id},
          {"run_id", m.run_id},
          {"imported_at", m.imported_at},
          {"source_name", m.source_name},
          {"source_hash", m.source_hash},
          {"format", m.format},
          {"series", m.series}};
}

nlohmann::json toJson(const CheckReport& r) {
  nlohmann::json corrupt = nlohmann::json::array();
  for (const auto& c : r.corrupt) {
    corrupt.push_back({{"series_id", c.series_id},
                       {"run_id", c.run_id ? nlohmann::json(*c.run_id) : nlohmann::json()},
                       {"measurement_id",
                        c.measurement_id ? nlohmann::json(*c.measurement_id) : nlohmann::json()},
                       {"name", c.name},
                       {"message", c.message}});
  }
  return {{"ok", r.ok},
          {"integrity", r.integrity},
          {"foreign_key_violations", r.foreign_key_violations},
          {"series_checked", r.series_checked},
          {"corrupt", corrupt}};
}

}  // namespace flexteach::storage
