// The schema, as forward-only migrations. Never edit a released migration: add the next one.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "log_impl.hpp"

namespace flexteach::storage::detail {

namespace {

// Version 1: projects, runs with tags, and the runs' series.
constexpr const char* kMigration1 = R"sql(
CREATE TABLE projects (
  id INTEGER PRIMARY KEY,
  hash TEXT NOT NULL UNIQUE,
  json TEXT NOT NULL CHECK (json_valid(json)),
  created_at TEXT NOT NULL
) STRICT;
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  created_at TEXT NOT NULL,
  kind TEXT NOT NULL,
  name TEXT NOT NULL DEFAULT '',
  notes TEXT NOT NULL DEFAULT '',
  software_version TEXT NOT NULL,
  project_id INTEGER REFERENCES projects(id),
  parameters TEXT NOT NULL CHECK (json_valid(parameters)),
  metrics TEXT NOT NULL CHECK (json_valid(metrics)),
  status TEXT NOT NULL CHECK (status IN ('ok', 'warnings', 'failed'))
) STRICT;
CREATE INDEX runs_created ON runs(created_at);
CREATE INDEX runs_project ON runs(project_id);
CREATE TABLE run_tags (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  tag TEXT NOT NULL,
  PRIMARY KEY (run_id, tag)
) STRICT, WITHOUT ROWID;
CREATE INDEX run_tags_tag ON run_tags(tag);
CREATE TABLE series (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  unit TEXT NOT NULL,
  dtype TEXT NOT NULL CHECK (dtype = 'f64le'),
  dt REAL NOT NULL,
  t0 REAL NOT NULL,
  count INTEGER NOT NULL CHECK (count >= 0),
  checksum TEXT NOT NULL
) STRICT;
CREATE UNIQUE INDEX series_run_name ON series(run_id, name);
CREATE TABLE series_chunks (
  series_id INTEGER NOT NULL REFERENCES series(id) ON DELETE CASCADE,
  seq INTEGER NOT NULL CHECK (seq >= 0),
  data BLOB NOT NULL CHECK (length(data) <= 65536),
  PRIMARY KEY (series_id, seq)
) STRICT;
)sql";

// Version 2: measurements (imported logs, their series in `series` with measurement_id),
// exports, and the trash.
constexpr const char* kMigration2 = R"sql(
CREATE TABLE measurements (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  imported_at TEXT NOT NULL,
  source_name TEXT NOT NULL,
  source_hash TEXT NOT NULL,
  format TEXT NOT NULL,
  channel_map TEXT NOT NULL CHECK (json_valid(channel_map)),
  notes TEXT NOT NULL DEFAULT ''
) STRICT;
CREATE INDEX measurements_run ON measurements(run_id);
ALTER TABLE series ADD COLUMN measurement_id INTEGER
  REFERENCES measurements(id) ON DELETE CASCADE;
DROP INDEX series_run_name;
CREATE UNIQUE INDEX series_owner_name ON series(run_id, ifnull(measurement_id, 0), name);
CREATE INDEX series_measurement ON series(measurement_id);
ALTER TABLE runs ADD COLUMN trashed_at TEXT;
CREATE TABLE exports (
  id INTEGER PRIMARY KEY,
  run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
  created_at TEXT NOT NULL,
  what TEXT NOT NULL,
  destination TEXT NOT NULL,
  settings TEXT NOT NULL CHECK (json_valid(settings))
) STRICT;
CREATE INDEX exports_run ON exports(run_id);
)sql";

constexpr std::array<const char*, 2> kMigrations = {kMigration1, kMigration2};
static_assert(kMigrations.size() == static_cast<std::size_t>(kSchemaVersion));

}  // namespace

std::vector<std::string> schemaTables(int version) {
  std::vector<std::string> out;
  if (version < 1 || version > kSchemaVersion) return out;
  const std::string_view sql = kMigrations[static_cast<std::size_t>(version - 1)];
  constexpr std::string_view kCreate = "CREATE TABLE ";
  for (std::size_t at = sql.find(kCreate); at != std::string_view::npos;
       at = sql.find(kCreate, at + 1)) {
    const std::size_t begin = at + kCreate.size();
    out.emplace_back(sql.substr(begin, sql.find_first_of(" (", begin) - begin));
  }
  return out;
}

Result<void> migrate(const sql::Db& db) {
  auto current = db.queryInt("PRAGMA user_version");
  if (!current) return fail(current.error());
  if (*current >= kSchemaVersion) return {};  // nothing to do: take no write lock
  for (int target = 1; target <= kSchemaVersion; ++target) {
    auto txn = sql::Transaction::beginImmediate(db);
    if (!txn) return fail(txn.error());
    auto version = db.queryInt("PRAGMA user_version");
    if (!version) return fail(version.error());
    if (*version >= target) continue;  // done already (perhaps by another process)
    if (*version != target - 1) {
      return fail(ErrorCode::kInternal, "migration order: at version " + std::to_string(*version) +
                                            ", next " + std::to_string(target));
    }
    if (target == 1) {
      if (auto r = db.exec("PRAGMA application_id = " + std::to_string(kApplicationId)); !r) {
        return fail(r.error());
      }
    }
    if (auto r = db.exec(kMigrations[static_cast<std::size_t>(target - 1)]); !r) {
      return fail(r.error().withContext("migration to schema " + std::to_string(target)));
    }
    if (auto r = db.exec("PRAGMA user_version = " + std::to_string(target)); !r) {
      return fail(r.error());
    }
    if (auto r = txn->commit(); !r) return fail(r.error());
  }
  return {};
}

}  // namespace flexteach::storage::detail
