// Opening, checking and backing up the experiment log.

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "flexteach/common/atomic_file.hpp"
#include "log_impl.hpp"

namespace flexteach::storage {

namespace {

std::string hex32(std::int64_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08llx", static_cast<unsigned long long>(v & 0xffffffffLL));
  return buf;
}

// Reads the header fields with a read-only connection, so that a file we end up refusing is
// not touched (no journal mode change, no checkpoint on close).
struct Probe {
  std::int64_t application_id = 0;
  std::int64_t user_version = 0;
  std::int64_t objects = 0;  // rows of sqlite_schema
};

// `busy_timeout_ms` as the real connection's: another process writing (or checkpointing) must
// make the probe wait, not fail (a flaky two-writer test showed it).
Result<Probe> probe(const std::filesystem::path& path, int busy_timeout_ms) {
  auto db = sql::Db::open(path, SQLITE_OPEN_READONLY);
  if (!db) return fail(db.error());
  sqlite3_busy_timeout(db->get(), busy_timeout_ms);
  Probe p;
  auto app = db->queryInt("PRAGMA application_id");
  if (!app) return fail(app.error().withContext(path.string()));
  p.application_id = *app;
  auto ver = db->queryInt("PRAGMA user_version");
  if (!ver) return fail(ver.error().withContext(path.string()));
  p.user_version = *ver;
  auto n = db->queryInt("SELECT count(*) FROM sqlite_schema");
  if (!n) return fail(n.error().withContext(path.string()));
  p.objects = *n;
  return p;
}

Result<void> checkProbe(const std::filesystem::path& path, const Probe& p) {
  if (p.application_id != 0 && p.application_id != kApplicationId) {
    return fail(ErrorCode::kInvalidArgument,
                path.string() + " is not a FlexTeach experiment log (application_id " +
                    hex32(p.application_id) + ", expected " + hex32(kApplicationId) + ")");
  }
  if (p.application_id == 0 && (p.user_version != 0 || p.objects != 0)) {
    return fail(ErrorCode::kInvalidArgument,
                path.string() +
                    " is an SQLite database of another program, not a FlexTeach "
                    "experiment log; choose another file");
  }
  if (p.user_version > kSchemaVersion) {
    return fail(ErrorCode::kVersion,
                path.string() + " has schema version " + std::to_string(p.user_version) +
                    ", newer than this program's " + std::to_string(kSchemaVersion) +
                    "; it was written by a newer FlexTeach and is left untouched — update "
                    "FlexTeach to open it");
  }
  return {};
}

}  // namespace

Result<void> OpenOptions::validate() const {
  if (busy_timeout_ms < 0) {
    return fail(ErrorCode::kInvalidArgument,
                "busy_timeout must be >= 0 ms, got " + std::to_string(busy_timeout_ms));
  }
  return {};
}

Result<std::filesystem::path> defaultDatabasePath() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  std::filesystem::path base;
  if (xdg != nullptr && *xdg != '\0') {
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    if (home == nullptr || *home == '\0') {
      return fail(ErrorCode::kIo, "neither XDG_DATA_HOME nor HOME is set; pass --db FILE");
    }
    base = std::filesystem::path(home) / ".local" / "share";
  }
  return base / "FlexTeach" / "experiments.sqlite";
}

ExperimentLog::ExperimentLog(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ExperimentLog::ExperimentLog(ExperimentLog&&) noexcept = default;
ExperimentLog& ExperimentLog::operator=(ExperimentLog&&) noexcept = default;
ExperimentLog::~ExperimentLog() = default;

const std::filesystem::path& ExperimentLog::path() const { return impl_->path; }
int ExperimentLog::openedSchemaVersion() const { return impl_->opened_version; }

Result<ExperimentLog> ExperimentLog::open(const std::filesystem::path& path,
                                          const OpenOptions& options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->read_only = options.read_only;
  if (exists && std::filesystem::file_size(path, ec) > 0) {
    auto p = probe(path, options.busy_timeout_ms);
    if (!p) return fail(p.error());
    if (auto r = checkProbe(path, *p); !r) return fail(r.error());
    impl->opened_version = static_cast<int>(p->user_version);
  } else if (!exists) {
    if (!options.create || options.read_only) {
      return fail(ErrorCode::kIo, path.string() + ": no such experiment log");
    }
    if (path.has_parent_path()) {
      std::filesystem::create_directories(path.parent_path(), ec);
      if (ec) {
        return fail(ErrorCode::kIo, path.parent_path().string() + ": cannot create the folder (" +
                                        ec.message() + ")");
      }
    }
  }
  if (options.read_only && impl->opened_version < kSchemaVersion) {
    return fail(ErrorCode::kVersion, path.string() + " has schema version " +
                                         std::to_string(impl->opened_version) +
                                         "; open it writable once to upgrade it");
  }
  const int flags =
      options.read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  auto db = sql::Db::open(path, flags);
  if (!db) return fail(db.error());
  sqlite3_busy_timeout(db->get(), options.busy_timeout_ms);
  if (!options.read_only) {
    auto mode = db->queryTexts("PRAGMA journal_mode = WAL");
    if (!mode) return fail(mode.error().withContext(path.string()));
    if (mode->empty() || (*mode)[0] != "wal") {
      return fail(ErrorCode::kIo, path.string() + ": cannot switch to WAL journal mode");
    }
  }
  if (auto r = db->exec("PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;"); !r) {
    return fail(r.error().withContext(path.string()));
  }
  if (options.quick_check) {
    auto qc = db->queryTexts("PRAGMA quick_check");
    if (!qc) return fail(qc.error().withContext(path.string()));
    if (qc->size() != 1 || (*qc)[0] != "ok") {
      std::string first = qc->empty() ? "no answer" : (*qc)[0];
      return fail(ErrorCode::kCorrupt, path.string() + ": quick_check failed (" + first +
                                           "); restore a backup or run `log check`");
    }
  }
  if (!options.read_only && impl->opened_version < kSchemaVersion) {
    if (auto r = detail::migrate(*db); !r) return fail(r.error().withContext(path.string()));
  }
  impl->db = std::move(*db);
  return ExperimentLog(std::move(impl));
}

Result<CheckReport> ExperimentLog::check() const {
  const sql::Db& db = impl_->db;
  CheckReport report;
  auto integrity = db.queryTexts("PRAGMA integrity_check");
  if (!integrity) return fail(integrity.error());
  report.integrity = *integrity;
  auto fk = sql::Stmt::prepare(db, "PRAGMA foreign_key_check");
  if (!fk) return fail(fk.error());
  while (true) {
    auto row = fk->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    ++report.foreign_key_violations;
  }
  auto st = sql::Stmt::prepare(
      db,
      "SELECT id, run_id, measurement_id, name, unit, dt, t0, count, checksum FROM series "
      "ORDER BY id");
  if (!st) return fail(st.error());
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    SeriesInfo info{st->columnInt(0),    st->columnText(3), st->columnText(4), st->columnDouble(5),
                    st->columnDouble(6), st->columnInt(7),  st->columnText(8)};
    CorruptSeries c{info.id, st->columnInt(1), std::nullopt, info.name, ""};
    if (!st->isNull(2)) c.measurement_id = st->columnInt(2);
    ++report.series_checked;
    auto values = detail::readSeriesValues(db, info, "series " + std::to_string(info.id));
    if (!values) {
      c.message = values.error().message;
      report.corrupt.push_back(std::move(c));
    }
  }
  report.ok = report.integrity.size() == 1 && report.integrity[0] == "ok" &&
              report.foreign_key_violations == 0 && report.corrupt.empty();
  return report;
}

namespace {

// SQLite says "database or disk is full"; the user needs to know it is the disk, and which.
Error backupError(sqlite3* db, int rc, const std::filesystem::path& dest) {
  if ((rc & 0xff) == SQLITE_FULL) return common::fileError(dest, "write the backup", ENOSPC);
  return sql::sqliteError(db, rc, dest.string() + ": cannot write the backup: SQLite backup");
}

// SQLite's online backup into the (empty) file `tmp`, left as one self-contained file.
Result<void> backupInto(sqlite3* source, const std::filesystem::path& tmp,
                        const std::filesystem::path& dest) {
  auto out = sql::Db::open(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (!out) return fail(out.error());
  sqlite3_backup* b = sqlite3_backup_init(out->get(), "main", source, "main");
  if (b == nullptr) {
    return fail(backupError(out->get(), sqlite3_errcode(out->get()), dest));
  }
  int rc = SQLITE_OK;
  for (int attempt = 0; attempt < 1000; ++attempt) {  // busy: at most ~10 s
    rc = sqlite3_backup_step(b, -1);
    if (rc != SQLITE_OK && rc != SQLITE_BUSY && rc != SQLITE_LOCKED) break;
    if (rc != SQLITE_OK) sqlite3_sleep(10);
  }
  const int finish = sqlite3_backup_finish(b);
  if (rc != SQLITE_DONE || finish != SQLITE_OK) {
    return fail(backupError(out->get(), rc != SQLITE_DONE ? rc : finish, dest));
  }
  // The copy is one self-contained file: no -wal next to it.
  if (auto r = out->exec("PRAGMA journal_mode = DELETE"); !r) {
    return fail(r.error().withContext(dest.string() + ": cannot write the backup"));
  }
  out->close();
  return {};
}

}  // namespace

Result<void> ExperimentLog::backup(const std::filesystem::path& dest) const {
  return common::writeFileAtomically(dest, [this](common::TempFile& file) -> Result<void> {
    auto r = backupInto(impl_->db.get(), file.path(), file.target());
    if (!r) {
      // A failed transaction can leave SQLite's side files next to the temporary file.
      std::error_code ec;
      for (const char* side : {"-journal", "-wal", "-shm"}) {
        std::filesystem::remove(std::filesystem::path(file.path()) += side, ec);
      }
      return fail(r.error());
    }
    return {};
  });
}

}  // namespace flexteach::storage
