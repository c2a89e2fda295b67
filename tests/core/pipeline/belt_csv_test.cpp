// `flexteach-cli belt --csv` is written while the run streams (runBeltWritingCsv, issue 22): the
// file must be byte for byte the one written from the stored series (writeBeltCsv) on every belt
// example and on the cases that take runBelt's other paths (several chunks, a discrete method
// that stores, a run that does not settle and starts over with series); and a run or a disk that
// fails must leave no new file and an existing one untouched.

#include "flexteach/pipeline/belt_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/io/project.hpp"
#include "support/belt_cases.hpp"
#include "support/small_tmpfs.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::pipeline {
namespace {

namespace fs = std::filesystem;
using test::slurp;

using CsvCase = test::BeltCase;

std::vector<CsvCase> csvCases() {
  std::vector<CsvCase> out = test::beltPathCases();
  io::Project unsettled = io::defaultProject();
  unsettled.belt.motion.settle_time = 0.0;  // the streamed run starts over with series
  out.push_back({"unsettled", unsettled});
  return out;
}

TEST(BeltCsv, TheStreamedFileIsTheStoredSeriesFileByteForByte) {
  const test::TempDir dir;
  for (const CsvCase& c : csvCases()) {
    SCOPED_TRACE(c.name);
    auto stored = runBelt(c.project);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_TRUE(writeBeltCsv(*stored, dir / "stored.csv"));
    BeltRunOptions streamed;
    streamed.series = false;
    auto run = runBeltWritingCsv(c.project, streamed, dir / "streamed.csv");
    ASSERT_TRUE(run.has_value()) << run.error().message;
    EXPECT_EQ(run->compensated.load_pos.size(), 0) << "no series kept";
    EXPECT_EQ(run->metrics.samples, stored->metrics.samples);
    const std::string a = slurp(dir / "stored.csv"), b = slurp(dir / "streamed.csv");
    EXPECT_EQ(a.substr(0, a.find('\n')),
              "t,r,r_vel,r_acc,u,motor_pos,motor_vel,motor_acc,load_pos,load_vel,load_acc,"
              "load_ideal");
    EXPECT_EQ(static_cast<std::size_t>(std::count(a.begin(), a.end(), '\n')),
              stored->metrics.samples + 1);
    EXPECT_TRUE(a == b) << "the files differ (sizes " << a.size() << ", " << b.size() << ")";
  }
}

TEST(BeltCsv, AStoredRunWritesThroughTheSinkToo) {
  const test::TempDir dir;
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;
  auto stored = runBelt(p);
  ASSERT_TRUE(stored && writeBeltCsv(*stored, dir / "a.csv"));
  ASSERT_TRUE(runBeltWritingCsv(p, BeltRunOptions{}, dir / "b.csv"));  // series = true
  EXPECT_TRUE(slurp(dir / "a.csv") == slurp(dir / "b.csv"));
  BeltRunOptions metrics_only;
  metrics_only.series = false;
  auto none = runBelt(p, metrics_only);
  ASSERT_TRUE(none.has_value());
  auto refused = writeBeltCsv(*none, dir / "c.csv");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::kInvalidArgument);
  EXPECT_FALSE(fs::exists(dir / "c.csv"));
}

TEST(BeltCsv, ACancelledOrFailingRunLeavesTheOldFileAndNoOther) {
  const test::TempDir dir;
  const fs::path file = dir / "run.csv";
  std::ofstream(file) << "old\n";
  std::atomic<bool> cancel{true};
  BeltRunOptions o;
  o.series = false;
  o.cancel = &cancel;
  auto r = runBeltWritingCsv(io::defaultProject(), o, file);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
  io::Project bad = io::defaultProject();
  bad.belt.motion.T = -1.0;
  auto b = runBeltWritingCsv(bad, BeltRunOptions{}, file);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(slurp(file), "old\n");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"run.csv"});
}

// The disk fills up in the middle of the run (41,000 rows, ~8 MB, on a 256 KiB disk).
TEST(BeltCsv, AFullDiskMidRunNamesTheFileAndLeavesTheOldOne) {
  test::SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const fs::path file = disk / "run.csv";
  ASSERT_TRUE(common::writeFileAtomically(file, "old\n"));
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;
  BeltRunOptions o;
  o.series = false;
  auto r = runBeltWritingCsv(p, o, file);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().message.find(file.string() + ": cannot write (No space left on device)"),
            std::string::npos)
      << r.error().message;
  EXPECT_EQ(slurp(file), "old\n");
  EXPECT_EQ(disk.others({"run.csv"}), std::vector<std::string>{});
}

TEST(BeltCsv, AReadOnlyFolderNamesTheFileAndWritesNothing) {
  test::SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  if (!disk.remountReadOnly()) GTEST_SKIP() << "cannot remount the tmpfs read-only";
  const fs::path file = disk / "run.csv";
  BeltRunOptions o;
  o.series = false;
  auto r = runBeltWritingCsv(io::defaultProject(), o, file);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("Read-only file system"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(disk.others({}), std::vector<std::string>{});
}

}  // namespace
}  // namespace flexteach::pipeline
