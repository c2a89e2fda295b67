#pragma once
// Internals shared by the experiment log's source files.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flexteach/storage/experiment_log.hpp"
#include "sqlite.hpp"

namespace flexteach::storage {

struct ExperimentLog::Impl {
  sql::Db db;
  std::filesystem::path path;
  int opened_version = 0;
  bool read_only = false;
};

namespace detail {

// SQL expression for the current time: ISO 8601 UTC with milliseconds.
inline constexpr const char* kNowSql = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";

// Applies the migrations from the database's user_version up to kSchemaVersion, each in its own
// IMMEDIATE transaction (re-reading user_version inside it, so that two processes opening an old
// file at once migrate it once).
Result<void> migrate(const sql::Db& db);
// The tables that migration `version` (1 … kSchemaVersion) creates, read from its SQL.
std::vector<std::string> schemaTables(int version);

// Inserts a series row and its chunks (inside the caller's transaction).
Result<void> writeSeries(const sql::Db& db, std::int64_t run_id,
                         std::optional<std::int64_t> measurement_id, const Series& series);
// Series infos of a run's own series (measurement_id null) or of a measurement.
Result<std::vector<SeriesInfo>> listSeriesInfo(const sql::Db& db, std::int64_t run_id,
                                               std::optional<std::int64_t> measurement_id);
// Reads and verifies the samples (chunk order, sizes, count, checksum). `context` prefixes the
// kCorrupt message ("run 3, series \"motor_pos\"").
Result<std::vector<double>> readSeriesValues(const sql::Db& db, const SeriesInfo& info,
                                             const std::string& context);
Series toSeries(const SeriesInfo& info, std::vector<double> values);

// Checks the checksum and time axis of every series (run_id: of that run only) into report
// (series_checked, corrupt); ExperimentLog::check() states the rules.
Result<void> checkSeries(const sql::Db& db, std::optional<std::int64_t> run_id,
                         CheckReport& report);

// Error for a missing row.
Error notFound(const std::string& what, std::int64_t id);
// Checks that a run exists.
Result<void> requireRun(const sql::Db& db, std::int64_t run_id);

}  // namespace detail
}  // namespace flexteach::storage
