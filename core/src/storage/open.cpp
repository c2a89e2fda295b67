// Opening, checking and backing up the experiment log.

#include <algorithm>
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
  std::vector<std::string> tables;
};

// `busy_timeout_ms` as the real connection's: another process writing (or checkpointing) must
// make the probe wait, not fail (a flaky two-writer test showed it).
Result<Probe> probe(const std::filesystem::path& path, int busy_timeout_ms) {
  auto db = sql::Db::open(path, SQLITE_OPEN_READONLY);
  if (!db) return fail(db.error());
  sqlite3_busy_timeout(db->get(), busy_timeout_ms);
  // One snapshot for the header and the tables: another process may be migrating the file.
  auto snapshot = sql::Transaction::beginDeferred(*db);
  if (!snapshot) return fail(sql::namingFile(snapshot.error(), path));
  Probe p;
  auto app = db->queryInt("PRAGMA application_id");
  if (!app) return fail(sql::namingFile(app.error(), path));
  p.application_id = *app;
  auto ver = db->queryInt("PRAGMA user_version");
  if (!ver) return fail(sql::namingFile(ver.error(), path));
  p.user_version = *ver;
  auto n = db->queryInt("SELECT count(*) FROM sqlite_schema");
  if (!n) return fail(sql::namingFile(n.error(), path));
  p.objects = *n;
  auto tables = db->queryTexts(
      "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
  if (!tables) return fail(sql::namingFile(tables.error(), path));
  p.tables = std::move(*tables);
  return p;
}

// A log at schema version v has the tables of migrations 1 … v, and none of a later one
// (unknown tables of the user's own are tolerated). Otherwise it is foreign or half-made, and
// migrating it would fail half-way ("table projects already exists").
Result<void> checkTables(const std::filesystem::path& path, const Probe& p) {
  auto has = [&](const std::string& name) {
    return std::find(p.tables.begin(), p.tables.end(), name) != p.tables.end();
  };
  std::string missing, later;
  for (int v = 1; v <= kSchemaVersion; ++v) {
    for (const std::string& table : detail::schemaTables(v)) {
      std::string& list = v <= p.user_version ? missing : later;
      if ((v <= p.user_version) != has(table)) list += (list.empty() ? "" : ", ") + table;
    }
  }
  if (missing.empty() && later.empty()) return {};
  const std::string version = std::to_string(p.user_version);
  return fail(
      ErrorCode::kInvalidArgument,
      path.string() + " is a foreign or half-made database, not a usable FlexTeach " +
          "experiment log: its header says schema version " + version +
          (missing.empty() ? "" : ", but the tables " + missing + " are missing") +
          (later.empty() ? "" : ", but it has the tables " + later + " of a later version") +
          "; choose another file or restore a backup");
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
  if (p.user_version < 0) {
    return fail(ErrorCode::kInvalidArgument, path.string() + " has schema version " +
                                                 std::to_string(p.user_version) +
                                                 ": not a FlexTeach experiment log");
  }
  return checkTables(path, p);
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
      return fail(ErrorCode::kInvalidArgument,
                  "neither XDG_DATA_HOME nor HOME is set; pass --db FILE");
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

namespace {

// What the file is before SQLite sees it: a folder or a 0-byte file is refused with what to do; an
// existing log is probed (its schema version into opened_version); a missing one gets its folder.
Result<void> prepareFile(const std::filesystem::path& path, const OpenOptions& options,
                         int& opened_version) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  const bool exists = std::filesystem::exists(status);
  if (exists && !std::filesystem::is_regular_file(status)) {
    return fail(ErrorCode::kInvalidArgument,
                path.string() +
                    (std::filesystem::is_directory(status) ? " is a folder" : " is not a file") +
                    ", not an experiment log; give the log's file name (e.g. " +
                    (path / "experiments.sqlite").string() + ")");
  }
  const std::uintmax_t size = exists ? std::filesystem::file_size(path, ec) : 0;
  // A 0-byte file is a new log only where a log may be created (e.g. a name made by mktemp);
  // elsewhere it may be a log that lost its content, which must not pass as an empty one.
  if (exists && size == 0 && (!options.create || options.read_only)) {
    return fail(ErrorCode::kInvalidArgument,
                path.string() +
                    " is empty (0 bytes), not an experiment log (a truncated copy? restore a "
                    "backup); `log add` makes a new log in an empty or missing file");
  }
  if (exists && size > 0) {
    auto p = probe(path, options.busy_timeout_ms);
    if (!p) return fail(p.error());
    if (auto r = checkProbe(path, *p); !r) return fail(r.error());
    opened_version = static_cast<int>(p->user_version);
  } else if (!exists) {
    if (!options.create || options.read_only) {
      return fail(
          ErrorCode::kInvalidArgument,
          path.string() + ": no such experiment log (`log add` creates one; check the --db path)");
    }
    if (path.has_parent_path()) {
      std::filesystem::create_directories(path.parent_path(), ec);
      if (ec) {
        const bool full = ec.value() == ENOSPC || ec.value() == EDQUOT;
        return fail(full ? ErrorCode::kIo : ErrorCode::kInvalidArgument,
                    path.parent_path().string() + ": cannot create the folder for the log (" +
                        ec.message() + ")");
      }
    }
  }
  return {};
}

// WAL, full sync, foreign keys; the quick check when asked.
Result<void> configureConnection(sql::Db& db, const std::filesystem::path& path,
                                 const OpenOptions& options) {
  sqlite3_busy_timeout(db.get(), options.busy_timeout_ms);
  if (!options.read_only) {
    auto mode = db.queryTexts("PRAGMA journal_mode = WAL");
    if (!mode) return fail(sql::namingFile(mode.error(), path));
    if (mode->empty() || (*mode)[0] != "wal") {
      return fail(ErrorCode::kIo, path.string() + ": cannot switch to WAL journal mode");
    }
  }
  if (auto r = db.exec("PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;"); !r) {
    return fail(sql::namingFile(r.error(), path));
  }
  if (options.quick_check) {
    auto qc = db.queryTexts("PRAGMA quick_check");
    if (!qc) return fail(sql::namingFile(qc.error(), path));
    if (qc->size() != 1 || (*qc)[0] != "ok") {
      std::string first = qc->empty() ? "no answer" : (*qc)[0];
      return fail(ErrorCode::kCorrupt, path.string() + ": quick_check failed (" + first +
                                           "); restore a backup or run `log check`");
    }
  }
  return {};
}

}  // namespace

Result<ExperimentLog> ExperimentLog::open(const std::filesystem::path& path,
                                          const OpenOptions& options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->read_only = options.read_only;
  if (auto r = prepareFile(path, options, impl->opened_version); !r) return fail(r.error());
  if (options.read_only && impl->opened_version < kSchemaVersion) {
    return fail(ErrorCode::kVersion, path.string() + " has schema version " +
                                         std::to_string(impl->opened_version) +
                                         "; open it writable once to upgrade it");
  }
  const int flags =
      options.read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  auto db = sql::Db::open(path, flags);
  if (!db) return fail(db.error());
  if (auto r = configureConnection(*db, path, options); !r) return fail(r.error());
  if (!options.read_only && impl->opened_version < kSchemaVersion) {
    if (auto r = detail::migrate(*db); !r) return fail(sql::namingFile(r.error(), path));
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
  if (auto r = detail::checkSeries(db, std::nullopt, report); !r) return fail(r.error());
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
