// flexteach-cli on a full disk (a small tmpfs of the test's own, filled; needs root): every
// command that writes a file — export (every format, .mat included), plan/belt/arm --csv,
// log series --csv, log backup — exits 1 with no success JSON on stdout, a message on stderr that
// names the file and "No space left on device", the old file byte for byte and no temporary file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"
#include "support/small_tmpfs.hpp"

namespace {

namespace fs = std::filesystem;
using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::slurp;
using flexteach::test::SmallTmpfs;
using flexteach::test::TempDir;

void expectFailedAndKept(const CliResult& r, const fs::path& file, const std::string& before,
                         const std::string& what) {
  EXPECT_EQ(r.status, 1) << what << "\n" << r.out << r.err;
  EXPECT_EQ(r.out, "") << what << ": no success JSON on a failed write";
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << what << ": " << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << what << ": " << r.err;
  EXPECT_EQ(slurp(file), before) << what << ": the old file changed";
}

TEST(CliFullDisk, ExportMatFailsAndKeepsTheOldFile) {
  SmallTmpfs disk("2m");  // room for the run's series in the old file
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const fs::path out = disk / "u.mat";
  const std::string args = "export " + example("paper-belt.json") + " --format mat --out " +
                           out.string() + " --cycle 0.002";
  CliResult first = runCli(args);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string before = slurp(out);
  ASSERT_GT(before.size(), 128u);
  for (std::size_t leave : {0u, 8192u}) {
    ASSERT_TRUE(disk.fill(leave));
    expectFailedAndKept(
        runCli("export " + example("paper-belt.json") + " --format mat --out " + out.string()), out,
        before, "export --format mat, " + std::to_string(leave) + " free");
    EXPECT_EQ(disk.others({"u.mat", "fill"}), std::vector<std::string>{});
  }
}

TEST(CliFullDisk, EveryOtherWriterFailsAndKeepsTheOldFile) {
  SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const TempDir tmp;  // the log lives on a disk with room
  const std::string db = "--db '" + (tmp / "log.sqlite").string() + "' ";
  const CliResult added = runCli("log " + db + "add " + example("paper-belt.json"));
  ASSERT_EQ(added.status, 0) << added.err;
  const std::string run = std::to_string(nlohmann::json::parse(added.out)["id"].get<int>());
  const std::vector<std::pair<std::string, std::string>> writers{
      {"plan.csv", "plan " + example("paper-belt.json") + " --csv "},
      {"belt.csv", "belt " + example("paper-belt.json") + " --csv "},
      {"arm.csv", "arm " + example("paper-arm.json") + " --csv "},
      {"series.csv", "log " + db + "series " + run + " comp_load_pos --csv "},
      {"backup.sqlite", "log " + db + "backup "},
      {"u.csv", "export " + example("paper-belt.json") + " --format csv --out "},
      {"u.dmc", "export " + example("paper-belt.json") +
                    " --format galil --unit counts --counts-per-rev 10000 --galil-tm 125 --out "}};
  std::vector<std::string> names{"fill"};
  // The old files: small, made by hand, so that the disk has room for them.
  for (const auto& [name, command] : writers) {
    const fs::path file = disk / name;
    std::ofstream(file) << "old " << name << "\n";
    names.push_back(name);
  }
  ASSERT_TRUE(disk.fill());
  for (const auto& [name, command] : writers) {
    const fs::path file = disk / name;
    expectFailedAndKept(runCli(command + file.string()), file, "old " + name + "\n", command);
  }
  EXPECT_EQ(disk.others(names), std::vector<std::string>{}) << "temporary files left behind";
}

}  // namespace
