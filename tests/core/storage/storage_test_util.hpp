#pragma once
// Helpers of the storage tests: a fresh temporary folder per test, raw SQLite access.

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::storage::test {

// A folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("flexteach_storage_" + std::to_string(::getpid()) + "_" +
             (info != nullptr ? std::string(info->name()) : std::string("x")));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Runs SQL on the file with a plain connection (no FlexTeach checks).
inline void rawExec(const std::filesystem::path& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  EXPECT_EQ(rc, SQLITE_OK) << (err != nullptr ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

// Flips the lowest bit of one byte of series_chunks.data in the row chosen by `where`, with
// SQLite's incremental BLOB I/O (the size and the b-tree stay valid: only the checksum can tell).
inline void flipChunkBit(const std::filesystem::path& db_path, const std::string& where,
                         int byte_offset) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db_path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  const std::string sql = "SELECT rowid FROM series_chunks WHERE " + where;
  ASSERT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  const sqlite3_int64 rowid = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_blob* blob = nullptr;
  ASSERT_EQ(sqlite3_blob_open(db, "main", "series_chunks", "data", rowid, 1, &blob), SQLITE_OK);
  unsigned char byte = 0;
  ASSERT_EQ(sqlite3_blob_read(blob, &byte, 1, byte_offset), SQLITE_OK);
  byte ^= 1u;
  ASSERT_EQ(sqlite3_blob_write(blob, &byte, 1, byte_offset), SQLITE_OK);
  sqlite3_blob_close(blob);
  sqlite3_close(db);
}

inline bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Values that a lossy round trip would change: signed zero, NaN payloads, denormals, inf.
inline std::vector<double> awkwardValues(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(0.001 * static_cast<double>(i)) / 3.0;
  if (n > 6) {
    v[0] = -0.0;
    v[1] = std::numeric_limits<double>::denorm_min();
    v[2] = std::numeric_limits<double>::infinity();
    v[3] = -std::numeric_limits<double>::quiet_NaN();
    std::uint64_t payload = 0x7ff0000000000abcULL;  // a signalling NaN with a payload
    std::memcpy(&v[4], &payload, sizeof payload);
    v[5] = std::numeric_limits<double>::max();
  }
  return v;
}

inline RunRecord sampleRun(const std::string& name, std::size_t samples = 1000) {
  RunRecord r;
  r.kind = "belt";
  r.name = name;
  r.notes = "notes of " + name;
  r.tags = {"paper", "gamma130"};
  r.project_json = R"({"format":"flexteach-project","name":"p"})";
  r.parameters = {{"gamma", 130.0}, {"method", "exact"}};
  r.metrics = {{"move_time", 0.27222}};
  r.series.push_back({"motor_pos", "rad", 0.00025, 0.0, awkwardValues(samples)});
  r.series.push_back({"load_pos", "rad", 0.00025, 0.0, awkwardValues(samples / 2)});
  return r;
}

}  // namespace flexteach::storage::test
