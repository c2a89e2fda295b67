#include "log_access.hpp"

#include <filesystem>
#include <utility>

namespace flexteach::cli {

Result<storage::ExperimentLog> openLogAt(const std::string& db, bool create) {
  std::filesystem::path path = db;
  if (path.empty()) {
    auto def = storage::defaultDatabasePath();
    if (!def) return fail(def.error());
    path = *def;
  }
  storage::OpenOptions open;
  open.create = create;
  return storage::ExperimentLog::open(path, open);
}

Result<storage::ExperimentLog> openExistingLog(const std::string& db) {
  return openLogAt(db, false);
}

Result<MeasuredRun> loadMeasuredRun(const std::string& db, std::int64_t measurement_id) {
  auto log = openExistingLog(db);
  if (!log) return fail(log.error());
  auto m = log->loadMeasurement(measurement_id);
  if (!m) return fail(m.error());
  auto run = log->loadRun(m->run_id, true);
  if (!run) return fail(run.error());
  return MeasuredRun{std::move(*m), std::move(*run)};
}

}  // namespace flexteach::cli
