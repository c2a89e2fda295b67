#pragma once
// Opening the experiment log for the commands that read a stored measurement (frf, fit-frf,
// identify --measurement): one place for the default path and "must exist" rule.
#include <cstdint>
#include <string>

#include "flexteach/common/error.hpp"
#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::cli {

// The log at `db` (empty: the user's default). create: a missing or empty (0-byte) file becomes
// a new log (only commands that create logs pass true). Errors: those of
// storage::defaultDatabasePath and ExperimentLog::open, each naming the file and the cause
// (kInvalidArgument — exit 2 — for a file that cannot serve as a log; kIo — exit 1 — for a full
// disk or an I/O error).
Result<storage::ExperimentLog> openLogAt(const std::string& db, bool create);
// openLogAt(db, false): the log must exist.
Result<storage::ExperimentLog> openExistingLog(const std::string& db);

struct MeasuredRun {
  storage::MeasurementRecord measurement;
  storage::RunRecord run;  // the run the measurement belongs to, with its series
};

// The measurement `measurement_id` and its run. Errors: openExistingLog's, unknown ids.
Result<MeasuredRun> loadMeasuredRun(const std::string& db, std::int64_t measurement_id);

}  // namespace flexteach::cli
