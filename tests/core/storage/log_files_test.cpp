// Files that cannot serve as an experiment log, and logs that break a rule of `log check`
// (issue 18): each error names the file and the cause, with the kind that decides the CLI's exit
// code (kInvalidArgument: the file is unusable, exit 2; kIo: a full disk, exit 1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "flexteach/storage/experiment_log.hpp"
#include "storage_test_util.hpp"
#include "support/small_tmpfs.hpp"

namespace flexteach::storage {
namespace {

using test::sampleRun;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// open()'s error, expecting one.
Error openError(const std::filesystem::path& path, OpenOptions options = {}) {
  auto log = ExperimentLog::open(path, options);
  EXPECT_FALSE(log) << path;
  return log ? Error{} : log.error();
}

TEST(LogFiles, AFolderAJunkFileAndAMissingLogAreNamedWithTheCause) {
  test::TempDir dir;
  const Error folder = openError(dir.path());
  EXPECT_EQ(folder.code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(folder.message, dir.path().string() + " is a folder, not an experiment log"))
      << folder.message;
  const auto junk = dir.file("junk.sqlite");
  std::ofstream(junk) << std::string(4096, 'x');
  const Error not_sqlite = openError(junk);
  EXPECT_EQ(not_sqlite.code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(not_sqlite.message, "junk.sqlite")) << not_sqlite.message;
  EXPECT_TRUE(has(not_sqlite.message, "not an SQLite database, so not a FlexTeach experiment log"))
      << not_sqlite.message;
  const Error missing = openError(dir.file("none.sqlite"), OpenOptions{.create = false});
  EXPECT_EQ(missing.code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(missing.message, "none.sqlite: no such experiment log")) << missing.message;
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.sqlite")));
}

// A 0-byte file is a new log only where logs may be created: elsewhere it may be a log that
// lost its content.
TEST(LogFiles, AnEmptyFileIsANewLogOnlyWhereLogsAreCreated) {
  test::TempDir dir;
  const auto empty = dir.file("empty.sqlite");
  std::ofstream{empty};
  const Error refused = openError(empty, OpenOptions{.create = false});
  EXPECT_EQ(refused.code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(refused.message, "empty.sqlite is empty (0 bytes), not an experiment log"))
      << refused.message;
  EXPECT_EQ(std::filesystem::file_size(empty), 0u);  // left as it was
  auto created = ExperimentLog::open(empty);
  ASSERT_TRUE(created) << created.error().message;
  EXPECT_TRUE(created->addRun(sampleRun("first", 10)));
  EXPECT_TRUE(ExperimentLog::open(empty, OpenOptions{.create = false}));
}

// A header that does not match the tables: a foreign tool's file with FlexTeach's id, or a log
// whose user_version was reset. Migrating it would fail half-way; it is refused up front.
TEST(LogFiles, AForeignOrHalfMadeDatabaseIsRefusedBeforeAnyMigration) {
  test::TempDir dir;
  const auto path = dir.file("log.sqlite");
  ASSERT_TRUE(ExperimentLog::open(path)->addRun(sampleRun("run", 10)));
  auto expectRefused = [&](const std::string& sql, const std::string& part) {
    test::rawExec(path, sql);
    const Error e = openError(path);
    EXPECT_EQ(e.code, ErrorCode::kInvalidArgument) << sql;
    EXPECT_TRUE(has(e.message, path.string() + " is a foreign or half-made database")) << e.message;
    EXPECT_TRUE(has(e.message, part)) << e.message;
  };
  expectRefused("PRAGMA user_version = 1",
                "says schema version 1, but it has the tables measurements, exports of a later "
                "version");
  expectRefused("PRAGMA user_version = 0", "the tables projects, runs, run_tags, series");
  expectRefused("PRAGMA user_version = 2; DROP TABLE exports", "the tables exports are missing");
  // None of these was changed by the refusals (no migration ran).
  test::rawExec(path, "CREATE TABLE exports (x)");
  EXPECT_TRUE(ExperimentLog::open(path));
}

TEST(LogFiles, AReadOnlyFileSystemAndAFullDiskAreNamed) {
  flexteach::test::SmallTmpfs disk("1m");
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const auto path = disk / "log.sqlite";
  {
    auto log = ExperimentLog::open(path);
    ASSERT_TRUE(log);
    ASSERT_TRUE(log->addRun(sampleRun("small", 10)));
    ASSERT_TRUE(disk.fill());
    auto full = log->addRun(sampleRun("big", 200000));
    ASSERT_FALSE(full);
    EXPECT_EQ(full.error().code, ErrorCode::kIo);
    EXPECT_TRUE(has(full.error().message, "log.sqlite: the disk is full")) << full.error().message;
    EXPECT_EQ(log->listRuns()->size(), 1u);  // nothing of it stored
  }
  // With room again the log closes cleanly (no -wal left), then the disk turns read-only.
  std::filesystem::remove(disk / "fill");
  ASSERT_TRUE(ExperimentLog::open(path));
  ASSERT_TRUE(disk.remountReadOnly());
  auto ro = ExperimentLog::open(path);
  ASSERT_FALSE(ro);
  EXPECT_EQ(ro.error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(ro.error().message, "log.sqlite")) << ro.error().message;
  EXPECT_TRUE(has(ro.error().message, "read-only file system")) << ro.error().message;
}

TEST(LogFiles, AReadOnlyFileIsNamedWhenNotRoot) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes to read-only files (see the tmpfs test)";
  test::TempDir dir;
  const auto path = dir.file("log.sqlite");
  ASSERT_TRUE(ExperimentLog::open(path)->addRun(sampleRun("run", 10)));
  std::filesystem::permissions(path, std::filesystem::perms::owner_read);
  auto log = ExperimentLog::open(path);
  Error e = log ? log->addRun(sampleRun("more", 10)).error() : log.error();
  EXPECT_EQ(e.code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(e.message, "log.sqlite")) << e.message;
  EXPECT_TRUE(has(e.message, "read-only")) << e.message;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
}

// check() and checkRun() refuse unusable time axes, naming the run, the series and the value.
TEST(LogFiles, CheckRefusesUnusableTimeAxes) {
  test::TempDir dir;
  const auto path = dir.file("log.sqlite");
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log);
  const std::int64_t run = *log->addRun(sampleRun("run", 10));
  MeasurementRecord m{.run_id = run, .source_name = "m.csv", .source_hash = "h", .format = "csv"};
  m.series.push_back({"t", "s", 0.0, 0.0, {0.0, 0.001, 0.003}});
  m.series.push_back({"motor_pos", "rad", 0.0, 0.0, {0.0, 1.0, 2.0}});
  const std::int64_t mid = *log->addMeasurement(m);
  RunRecord study = sampleRun("study", 10);
  study.kind = "tune";
  study.series[0].dt = 0.0;  // a study's item series: no time axis, allowed
  ASSERT_TRUE(log->addRun(study));
  ASSERT_TRUE(log->check()->ok) << toJson(*log->check()).dump();
  ASSERT_TRUE(log->checkRun(run)->ok);

  test::rawExec(
      path, "UPDATE series SET dt = 0 WHERE name = 'load_pos' AND run_id = " + std::to_string(run));
  test::rawExec(path,
                "UPDATE series SET t0 = -1e999 WHERE name = 'motor_pos' AND "
                "measurement_id IS NULL AND run_id = " +
                    std::to_string(run));
  auto c = log->check();
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->ok);
  ASSERT_EQ(c->corrupt.size(), 2u) << toJson(*c).dump();
  EXPECT_EQ(c->corrupt[0].message, "run " + std::to_string(run) +
                                       ", series \"motor_pos\": t0 = -inf s; t0 must be finite");
  EXPECT_EQ(c->corrupt[1].message,
            "run " + std::to_string(run) +
                ", series \"load_pos\": dt = 0 s; the series of a belt run must be sampled "
                "uniformly (dt > 0)");
  EXPECT_EQ(log->checkRun(run)->corrupt.size(), 2u);
  // A measurement's sample times must increase strictly; a negative dt is never an axis.
  // (addMeasurement refuses dt < 0 itself: the file is changed behind its back.)
  m.series[0].values = {0.0, 0.002, 0.002};
  auto added = log->addMeasurement(m);
  ASSERT_TRUE(added) << added.error().message;
  const std::int64_t bad = *added;
  test::rawExec(path,
                "UPDATE series SET dt = -0.001 WHERE name = 'motor_pos' AND "
                "measurement_id = " +
                    std::to_string(bad));
  auto r = log->checkRun(run);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->corrupt.size(), 4u) << toJson(*r).dump();
  const std::string who = "run " + std::to_string(run) + ", measurement " + std::to_string(bad);
  EXPECT_EQ(r->corrupt[2].message, who +
                                       ", series \"t\": t[2] = 0.002 s is not after t[1] = "
                                       "0.002 s; sample times must increase strictly");
  EXPECT_EQ(r->corrupt[3].message,
            who + ", series \"motor_pos\": dt = -0.001 s; dt must be finite and >= 0");
  EXPECT_EQ(r->corrupt[2].measurement_id, bad);
  EXPECT_NE(mid, bad);
  EXPECT_EQ(log->checkRun(424242).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace flexteach::storage
