#include "sqlite.hpp"

#include <limits>

namespace flexteach::storage::sql {

Error sqliteError(sqlite3* db, int rc, std::string_view what) {
  std::string msg(what);
  msg += ": ";
  msg += (db != nullptr && sqlite3_errcode(db) == rc) ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  const int primary = rc & 0xff;
  const ErrorCode code = (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB)
                             ? ErrorCode::kCorrupt
                             : ErrorCode::kIo;
  return Error{code, std::move(msg)};
}

Result<Db> Db::open(const std::filesystem::path& path, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) return fail(sqliteError(raw, rc, path.string()));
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
    const int primary = rc & 0xff;
    return fail((primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB) ? ErrorCode::kCorrupt
                                                                        : ErrorCode::kIo,
                msg);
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
