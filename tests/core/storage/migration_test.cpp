// Schema migrations, refusal of newer and foreign databases.
#include <gtest/gtest.h>

#include "flexteach/storage/experiment_log.hpp"
#include "storage_test_util.hpp"

namespace flexteach::storage {
namespace {

using test::TempDir;

const std::filesystem::path kFixtures =
    std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "tests/core/storage/fixtures";

std::vector<double> fixtureValues() {
  std::vector<double> v = {
      0.0, 0.25, -0.0, 1e-310, 3.141592653589793, std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 8192; ++i) v.push_back(i * 0.001);
  return v;
}

TEST(Migration, Version1FixtureUpgradesToTheLatestKeepingEverything) {
  TempDir dir;
  const auto path = dir.file("v1.sqlite");
  test::rawExec(path, test::readBytes(kFixtures / "schema_v1.sql"));
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->openedSchemaVersion(), 1);
  auto run = log->loadRun(1);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->name, "old run");
  EXPECT_EQ(run->tags, (std::vector<std::string>{"paper", "v1"}));
  EXPECT_EQ(run->metrics["move_time"], 0.27222);
  ASSERT_EQ(run->series.size(), 1u);
  EXPECT_TRUE(test::sameBits(run->series[0].values, fixtureValues()));
  EXPECT_EQ(run->series[0].dt, 0.00025);
  EXPECT_FALSE(run->trashed_at);  // column added by version 2
  EXPECT_EQ(log->listRuns()->size(), 2u);
  // Version 2 features work on the migrated file.
  MeasurementRecord m{.run_id = 1, .source_name = "a.csv", .source_hash = "h", .format = "csv"};
  m.series.push_back({"pos", "rad", 0.001, 0.0, {1.0, 2.0}});  // same name as the run's series
  ASSERT_TRUE(log->addMeasurement(m));
  ASSERT_TRUE(log->trashRun(2));
  auto check = log->check();
  ASSERT_TRUE(check);
  EXPECT_TRUE(check->ok) << toJson(*check).dump();
  auto again = ExperimentLog::open(path);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->openedSchemaVersion(), kSchemaVersion);
}

TEST(Migration, NewerDatabaseIsRefusedAndLeftUntouched) {
  TempDir dir;
  const auto path = dir.file("newer.sqlite");
  {
    auto log = ExperimentLog::open(path);
    ASSERT_TRUE(log);
    ASSERT_TRUE(log->addRun(test::sampleRun("from the future", 10)));
  }
  test::rawExec(path, "PRAGMA wal_checkpoint(TRUNCATE); PRAGMA user_version = " +
                          std::to_string(kSchemaVersion + 1));
  test::rawExec(path, "PRAGMA journal_mode = DELETE");
  const std::string before = test::readBytes(path);
  auto log = ExperimentLog::open(path);
  ASSERT_FALSE(log);
  EXPECT_EQ(log.error().code, ErrorCode::kVersion);
  EXPECT_NE(log.error().message.find("schema version " + std::to_string(kSchemaVersion + 1)),
            std::string::npos)
      << log.error().message;
  EXPECT_NE(log.error().message.find("newer"), std::string::npos);
  EXPECT_EQ(test::readBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("newer.sqlite-wal")));
  EXPECT_FALSE(ExperimentLog::open(path, OpenOptions{.read_only = true}));
}

TEST(Migration, ForeignDatabasesAndGarbageAreRefused) {
  TempDir dir;
  const auto other = dir.file("other.sqlite");
  test::rawExec(other, "CREATE TABLE t (x); INSERT INTO t VALUES (1);");
  const std::string before = test::readBytes(other);
  auto a = ExperimentLog::open(other);
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message.find("another program"), std::string::npos);
  EXPECT_EQ(test::readBytes(other), before);

  const auto app = dir.file("app.sqlite");
  test::rawExec(app, "PRAGMA application_id = 1234;");
  EXPECT_NE(ExperimentLog::open(app).error().message.find("not a FlexTeach"), std::string::npos);

  const auto junk = dir.file("junk.sqlite");
  std::ofstream(junk, std::ios::binary) << std::string(5000, 'x');
  auto c = ExperimentLog::open(junk);
  ASSERT_FALSE(c);
  // Not an SQLite file: not a log at all, so bad input (the CLI's exit 2), not a damaged log.
  EXPECT_EQ(c.error().code, ErrorCode::kInvalidArgument) << c.error().message;
  EXPECT_NE(c.error().message.find("not an SQLite database"), std::string::npos);
}

TEST(Migration, ReadOnlyOpensWithoutWriting) {
  TempDir dir;
  const auto path = dir.file("ro.sqlite");
  {
    auto log = ExperimentLog::open(path);
    ASSERT_TRUE(log);
    ASSERT_TRUE(log->addRun(test::sampleRun("r", 10)));
  }
  auto ro = ExperimentLog::open(path, OpenOptions{.read_only = true});
  ASSERT_TRUE(ro) << ro.error().message;
  EXPECT_EQ(ro->listRuns()->size(), 1u);
  EXPECT_FALSE(ro->addRun(test::sampleRun("no", 10)));
  EXPECT_FALSE(ExperimentLog::open(path, OpenOptions{.busy_timeout_ms = -1}));
}

}  // namespace
}  // namespace flexteach::storage
