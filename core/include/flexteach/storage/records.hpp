#pragma once
// Value types of the experiment log (docs/design.md §11): runs, their series, imported
// measurements, exports, and the filters and reports the log's queries take and return. Plain
// values: cheap to copy to and from a worker thread. SI units throughout (s for dt and t0).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "flexteach/common/error.hpp"

namespace flexteach::storage {

// One sampled signal. Stored as little-endian IEEE-754 float64 in BLOB chunks of at most
// 64 KiB with a checksum; read back bit for bit (NaN payloads, −0.0 and denormals included).
struct Series {
  std::string name{};            // unique within its run or measurement, 1…200 bytes
  std::string unit{};            // "rad", "rad/s", "N·m", "s", "" for dimensionless
  double dt = 0.0;               // s, sample spacing; 0: non-uniform (times in the series "t")
  double t0 = 0.0;               // s, time of the first sample
  std::vector<double> values{};  // any doubles, non-finite included
  // Errors (kInvalidArgument): empty or overlong name, dt < 0 or non-finite, t0 non-finite.
  [[nodiscard]] Result<void> validate() const;
};

// The series called `name` in `all`, or nullptr (names are unique within a run or measurement).
const Series* findSeries(const std::vector<Series>& all, std::string_view name);

// What the log knows about a stored series without reading its samples.
struct SeriesInfo {
  std::int64_t id = 0;
  std::string name{}, unit{};
  double dt = 0.0, t0 = 0.0;  // s
  std::int64_t count = 0;     // samples
  std::string checksum{};     // "fnv1a64:<16 hex digits>" of the little-endian bytes
};

enum class RunStatus { kOk, kWarnings, kFailed };
std::string_view runStatusName(RunStatus status);  // "ok", "warnings", "failed"
Result<RunStatus> parseRunStatus(std::string_view name);

// A run of the pipeline (or any experiment) as stored. Fields marked "set by the log" are
// ignored by addRun and filled by loadRun.
struct RunRecord {
  std::int64_t id = 0;                        // set by the log
  std::string created_at{};                   // set by the log: ISO 8601 UTC, ms, "…Z"
  std::string kind{};                         // "belt", "arm", … (1…64 bytes)
  std::string name{};                         // free text, may be empty
  std::string notes{};                        // free text
  std::vector<std::string> tags{};            // stored sorted and unique; each 1…64 bytes
  std::string software_version{};             // empty: this program's version
  std::optional<std::string> project_json{};  // the canonical project (io::serializeProject)
  std::string project_hash{};                 // set by the log: FNV-1a 64 of project_json
  nlohmann::json parameters = nlohmann::json::object();  // inputs worth filtering on
  nlohmann::json metrics = nlohmann::json::object();     // results (pipeline reports)
  RunStatus status = RunStatus::kOk;
  std::vector<Series> series{};             // loadRun fills it only when asked to
  std::vector<SeriesInfo> series_info{};    // set by the log (always filled by loadRun)
  std::optional<std::string> trashed_at{};  // set by the log: when moved to the trash
  // Errors (kInvalidArgument): bad kind or tag, duplicate series names, invalid series,
  // parameters/metrics not JSON objects, project_json not valid JSON.
  [[nodiscard]] Result<void> validate() const;
};

// One row of the runs table, for lists (no JSON, no samples).
struct RunSummary {
  std::int64_t id = 0;
  std::string created_at{}, kind{}, name{}, notes{};
  std::vector<std::string> tags{};
  RunStatus status = RunStatus::kOk;
  std::string project_hash{};  // empty when the run has no project
  std::int64_t series_count = 0;
  std::int64_t measurement_count = 0;
  std::optional<std::string> trashed_at{};
};

enum class TrashFilter { kExclude, kOnly, kInclude };

// Filter of listRuns; every set criterion must hold. Newest first.
struct RunFilter {
  std::string text{};                 // case-insensitive substring of name, notes or a tag
  std::optional<std::string> tag{};   // exact tag
  std::optional<std::string> kind{};  // exact kind
  std::optional<std::string> from{};  // created_at >= from (ISO 8601 prefix, e.g. "2026-12-14")
  std::optional<std::string> to{};    // created_at < to
  TrashFilter trash = TrashFilter::kExclude;
  std::int64_t limit = 0;  // 0: no limit
  std::int64_t offset = 0;
  [[nodiscard]] Result<void> validate() const;  // limit, offset >= 0
};

// A measured log imported onto a run (see io/log_import.hpp).
struct MeasurementRecord {
  std::int64_t id = 0;                                    // set by the log
  std::int64_t run_id = 0;                                // the run it belongs to
  std::string imported_at{};                              // set by the log
  std::string source_name{};                              // file name (no folder)
  std::string source_hash{};                              // "fnv1a64:…" of the file's bytes
  std::string format{};                                   // "csv", "twincat-scope"
  nlohmann::json channel_map = nlohmann::json::object();  // columns, units and scales used
  std::string notes{};
  std::vector<Series> series{};  // "t", "motor_pos", "load_pos" (SI units)
  [[nodiscard]] Result<void> validate() const;
};

struct MeasurementSummary {
  std::int64_t id = 0, run_id = 0;
  std::string imported_at{}, source_name{}, source_hash{}, format{};
  std::vector<std::string> series{};  // names
};

// Something exported from the log (taught data for a controller, a CSV, a copy).
struct ExportRecord {
  std::int64_t id = 0;                   // set by the log
  std::optional<std::int64_t> run_id{};  // the run exported, if any
  std::string created_at{};              // set by the log
  std::string what{};                    // "cia402", "galil", "csv", "backup", …
  std::string destination{};             // path or device
  nlohmann::json settings = nlohmann::json::object();
  [[nodiscard]] Result<void> validate() const;
};

struct CorruptSeries {
  std::int64_t series_id = 0;
  std::optional<std::int64_t> run_id{}, measurement_id{};
  std::string name{};
  std::string message{};
};

// Result of ExperimentLog::check(): SQLite's integrity_check and foreign_key_check, and every
// series' chunk layout, count and checksum.
struct CheckReport {
  bool ok = false;                       // everything below is clean
  std::vector<std::string> integrity{};  // integrity_check lines ("ok" when clean)
  std::int64_t foreign_key_violations = 0;
  std::int64_t series_checked = 0;
  std::vector<CorruptSeries> corrupt{};
};

// JSON views for reports (CLI, "copy" in the GUI). Series samples are never included.
nlohmann::json toJson(const RunSummary& summary);
nlohmann::json toJson(const RunRecord& run);  // without samples; series_info instead
nlohmann::json toJson(const MeasurementSummary& summary);
nlohmann::json toJson(const CheckReport& report);

}  // namespace flexteach::storage
