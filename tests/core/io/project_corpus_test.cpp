// Replays the fuzz corpus of the project reader (tests/fuzz/corpus/project/: the examples, the
// bad inputs of issue 18 and every input the fuzzer ever crashed on) through the fuzz target's
// entry point, so every ctest run — the GCC build and the ASan/UBSan one — checks them
// (`scripts/fuzz project` explores).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "flexteach/io/project.hpp"
#include "fuzz/project_entry.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

const std::filesystem::path kProjectCorpus =
    std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "tests/fuzz/corpus/project";

TEST(ProjectCorpus, EveryFileKeepsTheInvariants) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(kProjectCorpus)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 15u) << kProjectCorpus;
  for (const auto& f : files) {
    EXPECT_EQ(test::checkProjectText(test::slurp(f)), "") << f.filename();
  }
}

TEST(ProjectCorpus, SeedsParseAsTheirNamesSay) {
  // A few seeds whose outcome is known, so that the replay is not vacuous.
  auto parse = [](const std::string& name) {
    return parseProject(test::slurp(kProjectCorpus / name));
  };
  EXPECT_TRUE(parse("paper-belt.json"));
  EXPECT_TRUE(parse("two-axis.json"));
  EXPECT_TRUE(parse("utf8_bom.json"));
  for (const char* bad : {"duplicate_key.json", "null_field.json", "overflow.json",
                          "minus_infinity.json", "wrapped_integer.json", "huge_version.json",
                          "int64_max.json", "utf16le_bom.json", "deep_nesting.json"}) {
    auto p = parse(bad);
    EXPECT_FALSE(p) << bad;
  }
}

}  // namespace
}  // namespace flexteach::io
