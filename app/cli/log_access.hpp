#pragma once
// Opening the experiment log for the commands that read a stored measurement (frf, fit-frf,
// identify --measurement): one place for the default path and "must exist" rule.
#include <cstdint>
#include <string>

#include "flexteach/common/error.hpp"
#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::cli {

// The log at `db` (empty: the user's default), which must exist. Errors: those of
// storage::defaultDatabasePath and ExperimentLog::open (kIo for a missing file).
Result<storage::ExperimentLog> openExistingLog(const std::string& db);

struct MeasuredRun {
  storage::MeasurementRecord measurement;
  storage::RunRecord run;  // the run the measurement belongs to, with its series
};

// The measurement `measurement_id` and its run. Errors: openExistingLog's, unknown ids.
Result<MeasuredRun> loadMeasuredRun(const std::string& db, std::int64_t measurement_id);

}  // namespace flexteach::cli
