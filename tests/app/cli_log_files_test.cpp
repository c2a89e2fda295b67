// `flexteach-cli log …` with files that cannot serve as a log, a damaged or inconsistent log,
// and measured logs that `log compare` would refuse (issue 18). Exit codes as documented in the
// README ("Experiment log"): 2 when the file named is unusable (a folder, not SQLite, foreign or
// half-made, newer, empty, missing, read-only), 1 when a usable log fails (a full disk, a damaged
// series), each message naming the file and the cause.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/storage/storage_test_util.hpp"
#include "support/cli_runner.hpp"
#include "support/small_tmpfs.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;
using nlohmann::json;
namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

CliResult onLog(const fs::path& db, const std::string& args) {
  return runCli("log --db '" + db.string() + "' " + args);
}

void expectExit(const CliResult& r, int status, const std::string& part, const std::string& what) {
  EXPECT_EQ(r.status, status) << what << "\n" << r.err;
  EXPECT_TRUE(has(r.err, part)) << what << "\n" << r.err;
  EXPECT_EQ(r.out, "") << what;
}

std::int64_t addRun(const fs::path& db) {
  const CliResult r = onLog(db, "add " + example("paper-belt.json"));
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? json::parse(r.out)["id"].get<std::int64_t>() : 0;
}

TEST(CliLogFiles, UnusableFilesExitTwoNamingTheFileAndTheCause) {
  const TempDir tmp;
  expectExit(onLog(tmp.path(), "list"), 2, tmp.path().string() + " is a folder", "a folder");
  const fs::path junk = tmp / "junk.sqlite";
  std::ofstream(junk) << std::string(4096, 'x');
  expectExit(onLog(junk, "list"), 2, "not an SQLite database, so not a FlexTeach experiment log",
             "junk");
  expectExit(onLog(junk, "add " + example("paper-belt.json")), 2, "junk.sqlite", "junk add");
  // Missing: only `log add` creates a log; the others refuse and create nothing.
  const fs::path missing = tmp / "missing.sqlite";
  expectExit(onLog(missing, "list"), 2, "missing.sqlite: no such experiment log", "missing");
  EXPECT_FALSE(fs::exists(missing));
  // Empty (0 bytes): refused by reading commands (a log that lost its content?), a new log for
  // `log add`.
  const fs::path empty = tmp / "empty.sqlite";
  std::ofstream{empty};
  expectExit(onLog(empty, "check"), 2, "empty.sqlite is empty (0 bytes)", "empty check");
  EXPECT_EQ(fs::file_size(empty), 0u);
  EXPECT_GT(addRun(empty), 0);
  EXPECT_EQ(onLog(empty, "check").status, 0);
  // Half-made (the header's version does not match the tables) and newer.
  flexteach::storage::test::rawExec(empty, "PRAGMA user_version = 0");
  expectExit(onLog(empty, "list"), 2, "is a foreign or half-made database", "half-made");
  flexteach::storage::test::rawExec(empty, "PRAGMA user_version = 99");
  expectExit(onLog(empty, "list"), 2, "newer than this program's", "newer");
}

TEST(CliLogFiles, AReadOnlyFileSystemExitsTwoAFullDiskOne) {
  flexteach::test::SmallTmpfs disk("2m");
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const fs::path db = disk / "log.sqlite";
  ASSERT_GT(addRun(db), 0);
  ASSERT_TRUE(disk.fill(16 << 10));
  expectExit(onLog(db, "add " + example("paper-belt.json")), 1, "log.sqlite: the disk is full",
             "full");
  fs::remove(disk / "fill");
  const CliResult check = onLog(db, "check");
  ASSERT_EQ(check.status, 0) << check.err;  // nothing half-written
  EXPECT_EQ(json::parse(onLog(db, "list").out).size(), 1u);
  ASSERT_TRUE(disk.remountReadOnly());
  expectExit(onLog(db, "add " + example("paper-belt.json")), 2, "read-only file system",
             "read-only add");
  const CliResult ro = onLog(db, "add " + example("paper-belt.json"));
  EXPECT_TRUE(has(ro.err, "log.sqlite")) << ro.err;
}

// `show` verifies what `check` verifies: a damaged measurement series, a dt = 0 axis.
TEST(CliLogFiles, ShowAndCheckFailAlikeOnADamagedMeasurementOrAxis) {
  const TempDir tmp;
  const fs::path db = tmp / "log.sqlite";
  const std::string run = std::to_string(addRun(db));
  const fs::path csv = tmp / "m.csv";
  {
    std::ofstream out(csv);
    out << "t [s],load [rad]\n";
    for (int i = 0; i < 100; ++i) out << 0.001 * i << "," << 0.01 * i << "\n";
  }
  ASSERT_EQ(onLog(db, "import " + run + " " + csv.string()).status, 0);
  ASSERT_EQ(onLog(db, "show " + run).status, 0);
  flexteach::storage::test::flipChunkBit(
      db,
      "series_id = (SELECT id FROM series WHERE measurement_id IS NOT NULL AND name = 'load_pos')",
      16);
  const CliResult show = onLog(db, "show " + run);
  expectExit(show, 1, "measurement 1, series \"load_pos\": checksum mismatch", "show");
  const CliResult check = onLog(db, "check");
  EXPECT_EQ(check.status, 1);
  EXPECT_TRUE(has(check.out, "measurement 1, series \\\"load_pos\\\": checksum mismatch"))
      << check.out;

  const fs::path db2 = tmp / "log2.sqlite";
  const std::string run2 = std::to_string(addRun(db2));
  flexteach::storage::test::rawExec(db2, "UPDATE series SET dt = 0 WHERE name = 'comp_u'");
  const std::string why = "run " + run2 +
                          ", series \"comp_u\": dt = 0 s; the series of a belt run must be "
                          "sampled uniformly (dt > 0)";
  expectExit(onLog(db2, "show " + run2), 1, why, "show dt = 0");
  const CliResult check2 = onLog(db2, "check");
  EXPECT_EQ(check2.status, 1);
  EXPECT_EQ(json::parse(check2.out)["corrupt"][0]["message"], why);
}

// The importer refuses what compare would refuse, names line, column and value; the preview
// lists the same findings; binary, sparse and oversized files are refused by byte offset or size.
TEST(CliLogFiles, ImportRefusesWhatCompareRefuses) {
  const TempDir tmp;
  const fs::path db = tmp / "log.sqlite";
  const std::string run = std::to_string(addRun(db));
  const fs::path bad = tmp / "bad.csv";
  std::ofstream(bad) << "t [ms],load [deg]\n0,0\n1,nan\n2,1\n2,2\n3,3\n";
  expectExit(onLog(db, "import " + run + " " + bad.string()), 2,
             "line 3, column \"load\": NaN is not finite", "NaN");
  const CliResult preview = onLog(db, "import " + run + " " + bad.string() + " --preview");
  ASSERT_EQ(preview.status, 0) << preview.err;
  const json p = json::parse(preview.out);
  ASSERT_EQ(p["findings"].size(), 2u) << p.dump();
  EXPECT_EQ(p["findings_total"], 2);
  EXPECT_EQ(p["findings"][0]["line"], 3);
  EXPECT_EQ(p["findings"][0]["column"], "load");
  EXPECT_EQ(p["findings"][1]["message"],
            "line 5, column \"t\": 2 ms is not after the previous time 2 ms (a duplicate time)");
  EXPECT_FALSE(p["map_error"].is_null());

  const fs::path nul = tmp / "nul.csv";
  std::ofstream(nul, std::ios::binary) << std::string(
      "t,x\n0,1\n\0\0"
      "1,2\n",
      14);
  expectExit(onLog(db, "import " + run + " " + nul.string()), 2, "NUL byte at byte offset 8",
             "NUL");
  const fs::path sparse = tmp / "sparse.csv";
  std::ofstream(sparse) << "t,x\n0,1\n1,2\n";
  ASSERT_EQ(::truncate(sparse.c_str(), off_t{1} << 30), 0);
  expectExit(onLog(db, "import " + run + " " + sparse.string()), 2,
             "NUL byte at byte offset 12 (the first of more than 1048576)", "sparse");
  expectExit(onLog(db, "import " + run + " " + bad.string() + " --max-bytes 10"), 2,
             "above the limit of 10 bytes", "--max-bytes");
  expectExit(onLog(db, "import " + run + " " + bad.string() + " --max-rows 2"), 2,
             "more than 2 data rows", "--max-rows");
  const json list = json::parse(onLog(db, "list").out);
  EXPECT_EQ(list[0]["measurements"], 0);  // nothing stored
}

}  // namespace
