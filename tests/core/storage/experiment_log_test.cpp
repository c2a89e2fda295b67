// Round trips and queries of the experiment log.
#include <gtest/gtest.h>

#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/storage/series_codec.hpp"
#include "storage_test_util.hpp"

namespace flexteach::storage {
namespace {

using test::sampleRun;
using test::TempDir;

TEST(SeriesCodec, LittleEndianBitForBit) {
  const std::vector<double> v = test::awkwardValues(100);
  const auto bytes = encodeFloat64Le(v);
  ASSERT_EQ(bytes.size(), 800u);
  // 1.0 is 0x3ff0000000000000: little-endian puts 0xf0 0x3f last.
  const auto one = encodeFloat64Le(std::vector<double>{1.0});
  EXPECT_EQ(one[6], 0xf0);
  EXPECT_EQ(one[7], 0x3f);
  auto back = decodeFloat64Le(bytes);
  ASSERT_TRUE(back);
  EXPECT_TRUE(test::sameBits(*back, v));
  EXPECT_EQ(decodeFloat64Le(std::vector<unsigned char>(7)).error().code, ErrorCode::kCorrupt);
  EXPECT_EQ(checksumString(fnv1a64(std::string_view(""))), "fnv1a64:cbf29ce484222325");
}

TEST(ExperimentLog, CreatesAFreshDatabaseWithTheLatestSchema) {
  TempDir dir;
  const auto path = dir.file("sub/folder/experiments.sqlite");
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->openedSchemaVersion(), 0);
  EXPECT_TRUE(std::filesystem::exists(path));
  auto runs = log->listRuns();
  ASSERT_TRUE(runs);
  EXPECT_TRUE(runs->empty());
  auto again = ExperimentLog::open(path);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->openedSchemaVersion(), kSchemaVersion);
  auto missing = ExperimentLog::open(dir.file("none.sqlite"), OpenOptions{.create = false});
  EXPECT_EQ(missing.error().code, ErrorCode::kInvalidArgument);  // log_files_test.cpp
}

TEST(ExperimentLog, RunRoundTripIsBitIdentical) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  RunRecord run = sampleRun("first", 20000);  // 160000 bytes: three chunks
  // Chunk boundaries and the empty series.
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, kValuesPerChunk, kValuesPerChunk + 1}) {
    run.series.push_back({"n" + std::to_string(n), "", 0.001, -1.5, test::awkwardValues(n)});
  }
  auto id = log->addRun(run);
  ASSERT_TRUE(id) << id.error().message;
  auto back = log->loadRun(*id);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->kind, "belt");
  EXPECT_EQ(back->name, "first");
  EXPECT_EQ(back->notes, "notes of first");
  EXPECT_EQ(back->tags, (std::vector<std::string>{"gamma130", "paper"}));
  EXPECT_EQ(back->parameters, run.parameters);
  EXPECT_EQ(back->metrics, run.metrics);
  EXPECT_EQ(back->project_json, run.project_json);
  EXPECT_EQ(back->project_hash.size(), 16u);
  EXPECT_FALSE(back->software_version.empty());
  EXPECT_EQ(back->created_at.size(), 24u) << back->created_at;  // 2026-12-14T19:30:00.123Z
  ASSERT_EQ(back->series.size(), run.series.size());
  ASSERT_EQ(back->series_info.size(), run.series.size());
  for (std::size_t i = 0; i < run.series.size(); ++i) {
    EXPECT_EQ(back->series[i].name, run.series[i].name);
    EXPECT_EQ(back->series[i].unit, run.series[i].unit);
    EXPECT_EQ(back->series[i].dt, run.series[i].dt);
    EXPECT_EQ(back->series[i].t0, run.series[i].t0);
    EXPECT_TRUE(test::sameBits(back->series[i].values, run.series[i].values)) << run.series[i].name;
    EXPECT_EQ(back->series_info[i].count, static_cast<std::int64_t>(run.series[i].values.size()));
  }
  auto one = log->loadSeries(*id, "motor_pos");
  ASSERT_TRUE(one);
  EXPECT_TRUE(test::sameBits(one->values, run.series[0].values));
  auto none = log->loadSeries(*id, "nope");
  EXPECT_EQ(none.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(none.error().message.find("motor_pos"), std::string::npos);
  auto light = log->loadRun(*id, false);
  ASSERT_TRUE(light);
  EXPECT_TRUE(light->series.empty());
  EXPECT_EQ(light->series_info.size(), run.series.size());
  auto check = log->check();
  ASSERT_TRUE(check);
  EXPECT_TRUE(check->ok);
  EXPECT_EQ(check->series_checked, static_cast<std::int64_t>(run.series.size()));
}

TEST(ExperimentLog, InvalidRunsAreRefusedAndNothingIsStored) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  RunRecord dup = sampleRun("dup");
  dup.series.push_back(dup.series[0]);
  EXPECT_EQ(log->addRun(dup).error().code, ErrorCode::kInvalidArgument);
  RunRecord bad_dt = sampleRun("dt");
  bad_dt.series[0].dt = -1.0;
  auto r = log->addRun(bad_dt);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("dt"), std::string::npos) << r.error().message;
  RunRecord no_kind = sampleRun("kind");
  no_kind.kind.clear();
  EXPECT_FALSE(log->addRun(no_kind));
  RunRecord bad_tag = sampleRun("tag");
  bad_tag.tags = {
      "a\x1f"
      "b"};
  EXPECT_FALSE(log->addRun(bad_tag));
  EXPECT_TRUE(log->listRuns()->empty());
}

TEST(ExperimentLog, ListFiltersByTextTagKindDateAndTrash) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  RunRecord a = sampleRun("Belt A", 10);
  RunRecord b = sampleRun("arm B", 10);
  b.kind = "arm";
  b.tags = {"lab"};
  b.project_json.reset();
  const auto ida = *log->addRun(a);
  const auto idb = *log->addRun(b);
  auto all = *log->listRuns();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, idb);  // newest first
  EXPECT_EQ(all[0].series_count, 2);
  EXPECT_TRUE(all[0].project_hash.empty());
  EXPECT_EQ(log->listRuns({.text = "belt a"})->size(), 1u);  // case-insensitive
  EXPECT_EQ(log->listRuns({.text = "LAB"})->at(0).id, idb);  // tags too
  EXPECT_EQ(log->listRuns({.tag = "paper"})->at(0).id, ida);
  EXPECT_EQ(log->listRuns({.kind = "arm"})->size(), 1u);
  EXPECT_EQ(log->listRuns({.from = "2000-01-01"})->size(), 2u);
  EXPECT_TRUE(log->listRuns({.to = "2000-01-01"})->empty());
  EXPECT_EQ(log->listRuns({.limit = 1})->size(), 1u);
  EXPECT_EQ(log->listRuns({.limit = 1, .offset = 1})->at(0).id, ida);
  EXPECT_FALSE(log->listRuns({.limit = -1}));

  ASSERT_TRUE(log->setNotes(ida, "new notes"));
  ASSERT_TRUE(log->setName(ida, "renamed"));
  ASSERT_TRUE(log->setTags(ida, {"x", "y", "x"}));
  auto edited = *log->loadRun(ida, false);
  EXPECT_EQ(edited.notes, "new notes");
  EXPECT_EQ(edited.name, "renamed");
  EXPECT_EQ(edited.tags, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(log->setNotes(999, "x").error().code, ErrorCode::kInvalidArgument);

  ASSERT_TRUE(log->trashRun(ida));
  EXPECT_EQ(log->listRuns()->size(), 1u);
  EXPECT_EQ(log->listRuns({.trash = TrashFilter::kOnly})->at(0).id, ida);
  ASSERT_TRUE(log->restoreRun(ida));
  EXPECT_EQ(log->listRuns()->size(), 2u);
  ASSERT_TRUE(log->trashRun(ida));
  EXPECT_EQ(*log->emptyTrash(), 1);
  EXPECT_EQ(log->loadRun(ida).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(log->listRuns({.trash = TrashFilter::kInclude})->size(), 1u);
  EXPECT_TRUE(log->check()->ok);  // cascades left nothing behind
}

TEST(ExperimentLog, ProjectsAreStoredOnceByHash) {
  TempDir dir;
  const auto path = dir.file("log.sqlite");
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log);
  const auto id1 = *log->addRun(sampleRun("one", 10));
  const auto id2 = *log->addRun(sampleRun("two", 10));
  EXPECT_EQ(log->loadRun(id1)->project_hash, log->loadRun(id2)->project_hash);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "SELECT count(*) FROM projects", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), 1);
  sqlite3_finalize(st);
  sqlite3_close(db);
}

TEST(ExperimentLog, CorruptBlobIsReportedNeverReturned) {
  TempDir dir;
  const auto path = dir.file("log.sqlite");
  std::int64_t id = 0;
  {
    auto log = ExperimentLog::open(path);
    ASSERT_TRUE(log);
    id = *log->addRun(sampleRun("victim", 20000));
  }
  // Flip one bit in the middle of the second chunk of motor_pos, keeping its size.
  test::flipChunkBit(path,
                     "seq = 1 AND series_id = (SELECT id FROM series WHERE name = "
                     "'motor_pos')",
                     1000);
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log) << log.error().message;  // quick_check sees a valid b-tree
  auto run = log->loadRun(id);
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().code, ErrorCode::kCorrupt);
  EXPECT_NE(run.error().message.find("motor_pos"), std::string::npos) << run.error().message;
  auto s = log->loadSeries(id, "motor_pos");
  EXPECT_EQ(s.error().code, ErrorCode::kCorrupt);
  EXPECT_TRUE(log->loadSeries(id, "load_pos"));  // the others are fine
  auto check = log->check();
  ASSERT_TRUE(check);
  EXPECT_FALSE(check->ok);
  ASSERT_EQ(check->corrupt.size(), 1u);
  EXPECT_EQ(check->corrupt[0].name, "motor_pos");
  EXPECT_NE(check->corrupt[0].message.find("checksum"), std::string::npos);
  // A missing chunk and a wrong count are corruption too.
  test::rawExec(path,
                "DELETE FROM series_chunks WHERE seq = 0 AND series_id = "
                "(SELECT id FROM series WHERE name = 'load_pos')");
  EXPECT_EQ(log->loadSeries(id, "load_pos").error().code, ErrorCode::kCorrupt);
  EXPECT_EQ(log->check()->corrupt.size(), 2u);
}

TEST(ExperimentLog, MeasurementsAndExports) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  const auto run_id = *log->addRun(sampleRun("run", 100));
  MeasurementRecord m;
  m.run_id = run_id;
  m.source_name = "scope.csv";
  m.source_hash = "fnv1a64:0000000000000001";
  m.format = "csv";
  m.channel_map = {{"time", "t [ms]"}};
  m.series.push_back({"motor_pos", "rad", 0.001, 0.0, test::awkwardValues(50)});
  auto mid = log->addMeasurement(m);
  ASSERT_TRUE(mid) << mid.error().message;  // same name as the run's series: separate owner
  auto list = log->listMeasurements(run_id);
  ASSERT_TRUE(list);
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ((*list)[0].series, std::vector<std::string>{"motor_pos"});
  auto back = log->loadMeasurement(*mid);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->channel_map, m.channel_map);
  EXPECT_TRUE(test::sameBits(back->series[0].values, m.series[0].values));
  EXPECT_EQ(log->loadRun(run_id)->series.size(), 2u);  // run's own series unchanged
  EXPECT_EQ(log->listRuns()->at(0).measurement_count, 1);
  m.run_id = 999;
  EXPECT_EQ(log->addMeasurement(m).error().code, ErrorCode::kInvalidArgument);

  auto eid = log->recordExport({.run_id = run_id, .what = "csv", .destination = "/tmp/x.csv"});
  ASSERT_TRUE(eid);
  EXPECT_EQ(log->listExports(run_id)->size(), 1u);
  ASSERT_TRUE(log->trashRun(run_id));
  ASSERT_TRUE(log->emptyTrash());
  auto exports = log->listExports();
  ASSERT_EQ(exports->size(), 1u);
  EXPECT_FALSE((*exports)[0].run_id);  // the journal outlives the run
  EXPECT_TRUE(log->check()->ok);
}

// One rule for "the run's measurement" (GUI, CLI `log compare`, overlays): the last imported.
TEST(ExperimentLog, LatestMeasurementIsTheLastImported) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  const auto run_id = *log->addRun(sampleRun("run", 100));
  const auto other = *log->addRun(sampleRun("other", 100));
  auto none = log->loadLatestMeasurement(run_id);
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_FALSE(*none);
  MeasurementRecord m;
  m.source_hash = "fnv1a64:0000000000000001";
  m.format = "csv";
  m.series.push_back({"motor_pos", "rad", 0.001, 0.0, test::awkwardValues(20)});
  std::int64_t last = 0;
  for (const char* name : {"first.csv", "second.csv", "third.csv"}) {
    m.run_id = run_id;
    m.source_name = name;
    last = *log->addMeasurement(m);
    m.run_id = other;  // interleaved ids of another run do not count
    m.source_name = "other.csv";
    ASSERT_TRUE(log->addMeasurement(m));
  }
  auto latest = log->loadLatestMeasurement(run_id);
  ASSERT_TRUE(latest && *latest);
  EXPECT_EQ((*latest)->id, last);
  EXPECT_EQ((*latest)->source_name, "third.csv");
  EXPECT_EQ((*latest)->series.size(), 1u);
  EXPECT_EQ(log->loadLatestMeasurement(12345).error().code, ErrorCode::kInvalidArgument);
}

TEST(ExperimentLog, BackupIsACompleteSelfContainedCopy) {
  TempDir dir;
  auto log = ExperimentLog::open(dir.file("log.sqlite"));
  ASSERT_TRUE(log);
  const auto id = *log->addRun(sampleRun("kept", 3000));
  const auto copy = dir.file("copy.sqlite");
  ASSERT_TRUE(log->backup(copy));
  EXPECT_FALSE(std::filesystem::exists(dir.file("copy.sqlite.tmp")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("copy.sqlite-wal")));
  auto other = ExperimentLog::open(copy, OpenOptions{.create = false});
  ASSERT_TRUE(other) << other.error().message;
  EXPECT_TRUE(
      test::sameBits(other->loadRun(id)->series[0].values, log->loadRun(id)->series[0].values));
  EXPECT_EQ(log->backup(dir.file("no/such/folder/x.sqlite")).error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace flexteach::storage
