#include "sqlite.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

namespace flexteach::storage::sql {

namespace {

std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

bool readOnlyFileSystem(const std::filesystem::path& file) {
  struct statvfs fs {};
  return ::statvfs(folderOf(file).c_str(), &fs) == 0 && (fs.f_flag & ST_RDONLY) != 0;
}

// Why the file system refuses to let `file` be written, as far as it can be told.
std::string readOnlyCause(const std::filesystem::path& file) {
  const std::filesystem::path dir = folderOf(file);
  if (readOnlyFileSystem(file)) return "it is on a read-only file system";
  if (::access(file.c_str(), F_OK) == 0 && ::access(file.c_str(), W_OK) != 0) {
    return "the file is read-only (no write permission)";
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    return "its folder is read-only (SQLite creates the -wal and -shm files beside the log)";
  }
  return "the file, its folder or its file system is read-only";
}

}  // namespace

Error classifyError(const std::filesystem::path& file, int rc, int system_errno,
                    const std::string& detail) {
  const int primary = rc & 0xff;
  // errno is only the cause of errors that come from a system call (else it may be stale).
  if (primary != SQLITE_IOERR && primary != SQLITE_CANTOPEN && primary != SQLITE_FULL &&
      primary != SQLITE_READONLY) {
    system_errno = 0;
  }
  const std::string where = file.empty() ? "" : file.string() + ": ";
  std::error_code ec;
  if (!file.empty() && std::filesystem::is_directory(file, ec)) {
    return Error{ErrorCode::kInvalidArgument,
                 where + "is a folder, not an experiment log; give a file name (" + detail + ")"};
  }
  if (primary == SQLITE_FULL || system_errno == ENOSPC || system_errno == EDQUOT) {
    return Error{ErrorCode::kIo, where +
                                     "the disk is full (No space left on device); nothing was "
                                     "stored: free some space or choose another file (" +
                                     detail + ")"};
  }
  if (primary == SQLITE_READONLY || system_errno == EROFS || system_errno == EACCES ||
      system_errno == EPERM) {
    return Error{ErrorCode::kInvalidArgument,
                 where + "cannot write: " + readOnlyCause(file) + " (" + detail + ")"};
  }
  if (primary == SQLITE_CANTOPEN) {
    const bool ro = readOnlyFileSystem(file);
    return Error{ErrorCode::kInvalidArgument,
                 where + "cannot open the file" +
                     (ro ? ": it is on a read-only file system (SQLite needs to write the -shm "
                           "file beside the log)"
                         : "") +
                     " (" + detail + ")"};
  }
  if (primary == SQLITE_NOTADB) {
    return Error{ErrorCode::kInvalidArgument,
                 where +
                     "not an SQLite database, so not a FlexTeach experiment log (or one whose "
                     "first page is damaged: restore a backup) (" +
                     detail + ")"};
  }
  if (primary == SQLITE_CORRUPT) {
    return Error{ErrorCode::kCorrupt, where + "the database is damaged (" + detail +
                                          "): run `log check` or restore a backup"};
  }
  std::string sys = system_errno != 0 ? std::string(", ") + std::strerror(system_errno) : "";
  return Error{ErrorCode::kIo, where + detail + sys};
}

Error sqliteError(sqlite3* db, int rc, std::string_view what) {
  std::string detail(what);
  detail += ": ";
  detail += (db != nullptr && sqlite3_errcode(db) == rc) ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  return classifyError(fileOf(db), rc, db != nullptr ? sqlite3_system_errno(db) : 0, detail);
}

std::filesystem::path fileOf(sqlite3* db) {
  const char* name = db != nullptr ? sqlite3_db_filename(db, "main") : nullptr;
  return name != nullptr ? std::filesystem::path(name) : std::filesystem::path();
}

Result<Db> Db::open(const std::filesystem::path& path, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) {
    // The failed handle may not know its file name: name the one asked for.
    return fail(classifyError(
        path, rc, raw != nullptr ? sqlite3_system_errno(raw) : 0,
        std::string("open: ") + (raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc))));
  }
  sqlite3_extended_result_codes(raw, 1);
  return db;
}

void Db::close() {
  if (db_ != nullptr) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
  }
}

Result<void> Db::exec(std::string_view sql) const {
  const std::string text(sql);
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string msg = err != nullptr ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    return fail(classifyError(fileOf(db_), rc, sqlite3_system_errno(db_), msg));
  }
  return {};
}

Result<std::int64_t> Db::queryInt(std::string_view sql) const {
  auto st = Stmt::prepare(*this, sql);
  if (!st) return fail(st.error());
  auto row = st->step();
  if (!row) return fail(row.error());
  if (!*row) return fail(ErrorCode::kInternal, std::string(sql) + ": no row");
  return st->columnInt(0);
}

Result<std::vector<std::string>> Db::queryTexts(std::string_view sql) const {
  auto st = Stmt::prepare(*this, sql);
  if (!st) return fail(st.error());
  std::vector<std::string> rows;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    rows.push_back(st->columnText(0));
  }
  return rows;
}

Result<Stmt> Stmt::prepare(const Db& db, std::string_view sql) {
  Stmt st;
  st.db_ = db.get();
  if (sql.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    return fail(ErrorCode::kInternal, "statement too long");
  }
  const int rc =
      sqlite3_prepare_v2(db.get(), sql.data(), static_cast<int>(sql.size()), &st.stmt_, nullptr);
  if (rc != SQLITE_OK) return fail(sqliteError(db.get(), rc, "prepare"));
  return st;
}

namespace {
Result<void> check(sqlite3* db, int rc, std::string_view what) {
  if (rc != SQLITE_OK) return fail(sqliteError(db, rc, what));
  return {};
}
}  // namespace

Result<void> Stmt::bind(int index, std::int64_t value) {
  return check(db_, sqlite3_bind_int64(stmt_, index, value), "bind");
}
Result<void> Stmt::bind(int index, double value) {
  return check(db_, sqlite3_bind_double(stmt_, index, value), "bind");
}
Result<void> Stmt::bind(int index, std::string_view value) {
  return check(
      db_,
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
      "bind");
}
Result<void> Stmt::bind(int index, std::span<const unsigned char> blob) {
  // A zero-length blob must still be a BLOB, not NULL: pass a non-null pointer.
  static const unsigned char kEmpty = 0;
  const void* data = blob.empty() ? &kEmpty : blob.data();
  return check(db_, sqlite3_bind_blob64(stmt_, index, data, blob.size(), SQLITE_TRANSIENT), "bind");
}
Result<void> Stmt::bindNull(int index) {
  return check(db_, sqlite3_bind_null(stmt_, index), "bind");
}

Result<bool> Stmt::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return fail(sqliteError(db_, rc, "step"));
}

Result<void> Stmt::run() {
  auto r = step();
  if (!r) return fail(r.error());
  if (*r) return fail(ErrorCode::kInternal, "statement returned a row");
  return reset();
}

Result<void> Stmt::reset() {
  sqlite3_reset(stmt_);
  return check(db_, sqlite3_clear_bindings(stmt_), "reset");
}

std::string Stmt::columnText(int col) const {
  const auto* p = sqlite3_column_text(stmt_, col);
  const int n = sqlite3_column_bytes(stmt_, col);
  return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p), n);
}

std::span<const unsigned char> Stmt::columnBlob(int col) const {
  const auto* p = static_cast<const unsigned char*>(sqlite3_column_blob(stmt_, col));
  const int n = sqlite3_column_bytes(stmt_, col);
  if (p == nullptr || n <= 0) return {};
  return {p, static_cast<std::size_t>(n)};
}

Result<Transaction> Transaction::beginImmediate(const Db& db) {
  auto r = db.exec("BEGIN IMMEDIATE");
  if (!r) return fail(r.error().withContext("begin transaction"));
  return Transaction(&db);
}

Result<Transaction> Transaction::beginDeferred(const Db& db) {
  auto r = db.exec("BEGIN");
  if (!r) return fail(r.error().withContext("begin transaction"));
  return Transaction(&db);
}

Transaction::~Transaction() {
  if (db_ != nullptr && sqlite3_get_autocommit(db_->get()) == 0) {
    (void)db_->exec("ROLLBACK");
  }
}

Result<void> Transaction::commit() {
  auto r = db_->exec("COMMIT");
  if (!r) return fail(r.error().withContext("commit"));
  db_ = nullptr;
  return {};
}

}  // namespace flexteach::storage::sql
