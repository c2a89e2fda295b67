#pragma once
// Small RAII wrappers over the SQLite C API (private to the storage area). Every function
// returns Result<>; SQLite's messages are kept in the error text.

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::storage::sql {

// Maps a SQLite result code to an Error that names the database file (when db has one) and the
// cause, with SQLite's own text in parentheses. The kind decides the CLI's exit code
// (docs/experiment-log.md): kInvalidArgument when the file cannot serve as a log — a folder, not an
// SQLite database (NOTADB), a read-only file, folder or file system (READONLY, EROFS, EACCES),
// cannot be opened (CANTOPEN); kIo for a full disk (FULL, ENOSPC) and other I/O errors;
// kCorrupt for a damaged database (CORRUPT).
Error sqliteError(sqlite3* db, int rc, std::string_view what);
// The same from the parts: `file` may be empty, system_errno 0 when unknown.
Error classifyError(const std::filesystem::path& file, int rc, int system_errno,
                    const std::string& detail);
// The main database file of a connection ("" for none or an in-memory one).
std::filesystem::path fileOf(sqlite3* db);
// `e` with the file named in front unless its message names it already.
inline Error namingFile(const Error& e, const std::filesystem::path& file) {
  std::error_code ec;
  for (const auto& name :
       {file, std::filesystem::absolute(file, ec), std::filesystem::weakly_canonical(file, ec)}) {
    if (!name.empty() && e.message.find(name.string()) != std::string::npos) return e;
  }
  return e.withContext(file.string());
}

class Db {
 public:
  Db() = default;
  explicit Db(sqlite3* db) : db_(db) {}
  Db(Db&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}
  Db& operator=(Db&& other) noexcept {
    if (this != &other) {
      close();
      db_ = std::exchange(other.db_, nullptr);
    }
    return *this;
  }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  ~Db() { close(); }

  // flags: SQLITE_OPEN_* (FULLMUTEX is not added: one connection per thread).
  static Result<Db> open(const std::filesystem::path& path, int flags);

  [[nodiscard]] sqlite3* get() const { return db_; }
  // Runs one or more statements without results.
  Result<void> exec(std::string_view sql) const;
  // Runs a statement returning one integer (e.g. a PRAGMA).
  Result<std::int64_t> queryInt(std::string_view sql) const;
  // Runs a statement returning rows of one text column.
  Result<std::vector<std::string>> queryTexts(std::string_view sql) const;
  [[nodiscard]] std::int64_t lastInsertId() const { return sqlite3_last_insert_rowid(db_); }
  [[nodiscard]] int changes() const { return sqlite3_changes(db_); }
  void close();

 private:
  sqlite3* db_ = nullptr;
};

// A prepared statement. Bind indexes are 1-based; column indexes 0-based.
class Stmt {
 public:
  Stmt() = default;
  Stmt(Stmt&& other) noexcept : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)) {}
  Stmt& operator=(Stmt&& other) noexcept {
    if (this != &other) {
      sqlite3_finalize(stmt_);
      db_ = other.db_;
      stmt_ = std::exchange(other.stmt_, nullptr);
    }
    return *this;
  }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt() { sqlite3_finalize(stmt_); }

  static Result<Stmt> prepare(const Db& db, std::string_view sql);

  Result<void> bind(int index, std::int64_t value);
  Result<void> bind(int index, double value);
  Result<void> bind(int index, std::string_view value);
  Result<void> bind(int index, std::span<const unsigned char> blob);
  Result<void> bindNull(int index);
  Result<void> bind(int index, const std::optional<std::string>& value) {
    return value ? bind(index, std::string_view(*value)) : bindNull(index);
  }

  // true: a row is available; false: done.
  Result<bool> step();
  // Steps once and expects SQLITE_DONE.
  Result<void> run();
  Result<void> reset();

  [[nodiscard]] bool isNull(int col) const {
    return sqlite3_column_type(stmt_, col) == SQLITE_NULL;
  }
  [[nodiscard]] std::int64_t columnInt(int col) const { return sqlite3_column_int64(stmt_, col); }
  [[nodiscard]] double columnDouble(int col) const { return sqlite3_column_double(stmt_, col); }
  [[nodiscard]] std::string columnText(int col) const;
  [[nodiscard]] std::span<const unsigned char> columnBlob(int col) const;

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE … COMMIT; rolled back by the destructor unless committed.
class Transaction {
 public:
  static Result<Transaction> beginImmediate(const Db& db);
  static Result<Transaction> beginDeferred(const Db& db);
  Transaction(Transaction&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}
  Transaction& operator=(Transaction&&) = delete;
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  Result<void> commit();

 private:
  explicit Transaction(const Db* db) : db_(db) {}
  const Db* db_ = nullptr;
};

}  // namespace flexteach::storage::sql
