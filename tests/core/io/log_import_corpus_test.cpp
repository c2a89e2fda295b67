// Replays the fuzz corpus of the measured-log importer (tests/fuzz/corpus/log_import/: real-world
// shapes and every input the fuzzer ever crashed on) through the fuzz target's entry point, so
// every ctest run — the GCC build and the ASan/UBSan one — checks them (scripts/fuzz explores).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "flexteach/io/log_import.hpp"
#include "fuzz/log_import_entry.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

const std::filesystem::path kCorpus =
    std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "tests/fuzz/corpus/log_import";

std::vector<std::filesystem::path> corpusFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(kCorpus)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(LogImportCorpus, EveryFileKeepsTheInvariants) {
  const auto files = corpusFiles();
  ASSERT_GE(files.size(), 20u) << kCorpus;
  for (const auto& f : files) {
    EXPECT_EQ(test::checkLogImport(test::slurp(f)), "") << f.filename();
  }
}

TEST(LogImportCorpus, SeedsParseAsTheirNamesSay) {
  // A few seeds whose outcome is known, so that the replay is not vacuous.
  auto parse = [](const std::string& name) { return parseLog(test::slurp(kCorpus / name)); };
  auto twincat = parse("twincat_scope.csv");
  ASSERT_TRUE(twincat) << twincat.error().message;
  EXPECT_EQ(twincat->format, LogFormat::kTwinCatScope);
  EXPECT_EQ(twincat->columns[1].unit, "deg");
  auto cp1252 = parse("cp1252_degree.csv");
  ASSERT_TRUE(cp1252) << cp1252.error().message;
  EXPECT_EQ(cp1252->encoding, "cp1252");
  auto dc = parse("semicolon_decimal_comma.csv");
  ASSERT_TRUE(dc);
  EXPECT_TRUE(dc->decimal_comma);
  EXPECT_EQ(dc->columns[1].values[2], 3.25);
  EXPECT_FALSE(parse("empty.csv"));
  EXPECT_FALSE(parse("utf16le.csv"));  // NUL bytes
  auto ragged = parse("ragged_truncated.csv");
  ASSERT_FALSE(ragged);
  EXPECT_NE(ragged.error().message.find("line 4, column 4"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::io
