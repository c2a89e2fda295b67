#pragma once
// The experiment log: one SQLite database holding every run, its project, parameters, metrics
// and series, the measurements imported onto runs, and the exports made (docs/design.md §11).
//
// Guarantees
// - Opening sets WAL, synchronous=FULL, foreign_keys=ON and busy_timeout, checks the
//   application_id and runs quick_check; migrations are forward-only (PRAGMA user_version), each
//   in one transaction. A database newer than this program is refused (kVersion) and never
//   modified; a file that is not a FlexTeach log is refused (kCorrupt or kInvalidArgument).
// - Every add (run, measurement, export) is one transaction: after a crash or power loss it is
//   either entirely there or not at all.
// - A series read back is bit-identical to what was written; its checksum, count and chunk
//   layout are verified on every read and a mismatch is an error (kCorrupt), never data.
//
// Threads and processes: an ExperimentLog is one SQLite connection; use it from one thread at a
// time (move it into a worker, or open one per thread). Any number of connections, in this or
// other processes, may share the file: readers never block the writer and see the last commit
// (WAL); writers wait up to busy_timeout for each other.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::storage {

inline constexpr std::int32_t kApplicationId = 0x46544c47;  // "FTLG"
inline constexpr int kSchemaVersion = 2;                    // PRAGMA user_version written

struct OpenOptions {
  bool create = true;          // create the file and its folder when missing
  bool read_only = false;      // no writes, no migrations (an old schema is then kVersion)
  int busy_timeout_ms = 5000;  // ms to wait for another writer, >= 0
  bool quick_check = true;     // run PRAGMA quick_check on open (kCorrupt on failure)
  [[nodiscard]] Result<void> validate() const;
};

// $XDG_DATA_HOME/FlexTeach/experiments.sqlite, else $HOME/.local/share/FlexTeach/…
// Errors: kIo when neither variable is set.
Result<std::filesystem::path> defaultDatabasePath();

class ExperimentLog {
 public:
  // Opens (creating and migrating as needed). Errors: kIo (cannot open or create), kVersion
  // (schema newer than kSchemaVersion; message names both versions), kCorrupt (quick_check
  // failed, or not a database), kInvalidArgument (a SQLite file of another application).
  static Result<ExperimentLog> open(const std::filesystem::path& path,
                                    const OpenOptions& options = {});

  ExperimentLog(ExperimentLog&&) noexcept;
  ExperimentLog& operator=(ExperimentLog&&) noexcept;
  ~ExperimentLog();

  [[nodiscard]] const std::filesystem::path& path() const;
  // user_version found when opening (before any migration).
  [[nodiscard]] int openedSchemaVersion() const;

  // Runs ----------------------------------------------------------------------------------
  // Stores the run, its project (deduplicated by hash), tags and series in one transaction and
  // returns its id. Errors: those of RunRecord::validate(), kIo (disk full, busy too long).
  Result<std::int64_t> addRun(const RunRecord& run);
  // Newest first. Errors: those of RunFilter::validate(), kIo.
  Result<std::vector<RunSummary>> listRuns(const RunFilter& filter = {}) const;
  // The run with its series_info; with_series also reads and verifies every sample.
  // Errors: kInvalidArgument (no such run), kCorrupt (a series failed its checksum).
  Result<RunRecord> loadRun(std::int64_t run_id, bool with_series = true) const;
  // One series of a run, verified. Errors: kInvalidArgument (no such run or series), kCorrupt.
  Result<Series> loadSeries(std::int64_t run_id, const std::string& name) const;
  Result<void> setName(std::int64_t run_id, const std::string& name);
  Result<void> setNotes(std::int64_t run_id, const std::string& notes);
  Result<void> setTags(std::int64_t run_id, const std::vector<std::string>& tags);
  // Trash: a trashed run is hidden from listRuns (by default) until restored or the trash is
  // emptied, which deletes it with its series and measurements for good.
  Result<void> trashRun(std::int64_t run_id);
  Result<void> restoreRun(std::int64_t run_id);
  Result<std::int64_t> emptyTrash();  // returns the number of runs deleted

  // Measurements and exports --------------------------------------------------------------
  // Errors: kInvalidArgument (no such run, invalid record), kIo.
  Result<std::int64_t> addMeasurement(const MeasurementRecord& measurement);
  Result<std::vector<MeasurementSummary>> listMeasurements(std::int64_t run_id) const;
  // With its series, verified (kCorrupt as for loadSeries).
  Result<MeasurementRecord> loadMeasurement(std::int64_t measurement_id) const;
  // The run's latest measurement (the largest id: the last imported), loaded as above; nullopt
  // when the run has none. The one rule for "the run's measurement" (GUI, CLI, overlays).
  Result<std::optional<MeasurementRecord>> loadLatestMeasurement(std::int64_t run_id) const;
  Result<std::int64_t> recordExport(const ExportRecord& record);
  // All exports, or those of one run; newest first.
  Result<std::vector<ExportRecord>> listExports(std::optional<std::int64_t> run_id = {}) const;

  // Maintenance ---------------------------------------------------------------------------
  // Full integrity_check, foreign_key_check and every series' checksum and time axis. Errors
  // only when the checks cannot run; findings are in the report. Time axes: dt and t0 finite,
  // dt >= 0; dt > 0 for the series of belt, arm, multi and excitation runs (a study's item
  // series have dt = 0); a measurement's series have dt > 0, or dt = 0 with a series "t" of the
  // same length; "t" is finite and strictly increasing (common/sampled_series.hpp). Each finding
  // names the run, the measurement, the series and the value.
  Result<CheckReport> check() const;
  // The same series checks for one run's own series and its measurements' (integrity and
  // foreign keys are left out; `log show`). Errors: kInvalidArgument for an unknown run.
  Result<CheckReport> checkRun(std::int64_t run_id) const;
  // A consistent copy made with SQLite's online backup API while others keep writing; written
  // with common::writeFileAtomically, so dest is complete or as it was (a full disk leaves no
  // temporary file). Errors: kIo naming dest and the cause.
  Result<void> backup(const std::filesystem::path& dest) const;

  struct Impl;

 private:
  explicit ExperimentLog(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexteach::storage
