// Acceptance test of issue 18 for the project reader: every numeric field of the belt, arm and
// multi examples × every bad value of tests/support/bad_inputs.hpp through parseProject (and
// loadProject for the file-level cases). Nothing may throw; every refusal names the field's JSON
// path; values that are never valid (NaN, infinities, 1e400, wrong types, a duplicate key) and a
// null where null does not mean "none" (README "Project files") must be refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "flexteach/io/project.hpp"
#include "support/bad_inputs.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

std::string exampleText(const std::string& name) {
  return test::slurp(std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "resources/examples" / name);
}

// The keys whose value may be null ("none"), from the file format's documentation.
bool nullable(const test::NumericField& f) {
  static const std::set<std::string> kNullable = {"j_max", "velocity", "acceleration", "torque"};
  const bool tip_distance =
      f.key == "distance" && f.path.find("tip_motion.distance") != std::string::npos;
  const bool move_limit =
      f.path.find("moves[") != std::string::npos && (f.key == "v_max" || f.key == "a_max");
  return kNullable.count(f.key) > 0 || tip_distance || move_limit;
}

void checkExample(const std::string& name) {
  const auto doc = nlohmann::json::parse(exampleText(name));
  const auto fields = test::numericFields(doc);
  ASSERT_GE(fields.size(), 10u) << name;
  int refused = 0;
  for (const auto& f : fields) {
    for (test::BadValue v : test::kAllBadValues) {
      const auto text = test::mutate(doc, f, v);
      if (!text) continue;
      const std::string what = name + ": " + f.path + " = " + std::string(test::badValueName(v));
      Result<Project> p = fail(ErrorCode::kInternal, "not run");
      try {
        p = parseProject(*text);
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": threw " << e.what();
        continue;
      }
      const bool must_refuse =
          test::alwaysRefused(v) || (v == test::BadValue::kNull && !nullable(f));
      if (must_refuse) {
        EXPECT_FALSE(p) << what << " was accepted";
      }
      if (p) continue;
      ++refused;
      // The element's path, or for a removed array element the array's.
      EXPECT_NE(p.error().message.find(f.path), std::string::npos)
          << what << ": the message does not name " << f.path << ": " << p.error().message;
    }
  }
  EXPECT_GT(refused, static_cast<int>(fields.size()));
}

TEST(ProjectBadInput, BeltFieldsAreRefusedByName) { checkExample("paper-belt.json"); }
TEST(ProjectBadInput, BeltWithExcitationFieldsAreRefusedByName) {
  checkExample("soft-belt-excitation.json");
}
TEST(ProjectBadInput, ArmFieldsAreRefusedByName) { checkExample("paper-arm.json"); }
TEST(ProjectBadInput, MultiFieldsAreRefusedByName) { checkExample("two-axis.json"); }

Result<Project> parseText(const std::string& text) { return parseProject(text); }
#define BAD_INPUT_HDR R"({"format":"flexteach-project","version":1,"kind":)"

TEST(ProjectBadInput, NullIsRefusedWithItsPath) {
  auto p = parseText(BAD_INPUT_HDR R"("belt","drive":{"K_L":null}})");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code, ErrorCode::kParse);
  EXPECT_NE(p.error().message.find("drive.K_L must not be null"), std::string::npos)
      << p.error().message;
  auto section = parseText(BAD_INPUT_HDR R"("belt","drive":null})");
  ASSERT_FALSE(section);
  EXPECT_NE(section.error().message.find("drive must not be null"), std::string::npos);
  auto axis = parseText(BAD_INPUT_HDR R"("multi","axes":[{"name":"a","drive":{"Kp":null}}]})");
  ASSERT_FALSE(axis);
  EXPECT_NE(axis.error().message.find("axes[0].drive.Kp must not be null"), std::string::npos)
      << axis.error().message;
  // Null stays "none" where the format says so.
  EXPECT_TRUE(parseText(BAD_INPUT_HDR
                        R"("belt","motion":{"j_max":null,"moves":null,"motor_limits":null}})"));
}

TEST(ProjectBadInput, DuplicateKeysAreRefusedWithTheirPath) {
  auto p = parseText(BAD_INPUT_HDR R"("belt","drive":{"K_L":51.3,"K_L":1}})");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code, ErrorCode::kParse);
  EXPECT_NE(p.error().message.find("duplicate key drive.K_L"), std::string::npos)
      << p.error().message;
  auto top = parseText(BAD_INPUT_HDR R"("belt","kind":"arm"})");
  ASSERT_FALSE(top);
  EXPECT_NE(top.error().message.find("duplicate key kind"), std::string::npos);
  auto nested =
      parseText(BAD_INPUT_HDR R"("multi","axes":[{"name":"a"},{"name":"b","name":"c"}]})");
  ASSERT_FALSE(nested);
  EXPECT_NE(nested.error().message.find("duplicate key axes[1].name"), std::string::npos)
      << nested.error().message;
  // The same key in two different objects is fine.
  EXPECT_TRUE(parseText(BAD_INPUT_HDR R"("belt","drive":{"Kp":15},"motion":{"T":0.001},)"
                                      R"("compensation":{"gamma":130}})"));
}

TEST(ProjectBadInput, OverflowNamesTheKeyLineAndColumn) {
  auto p = parseText(BAD_INPUT_HDR "\"belt\",\n\"drive\": {\"K_L\": 1e400}}");
  ASSERT_FALSE(p);
  const std::string& m = p.error().message;
  EXPECT_NE(m.find("drive.K_L"), std::string::npos) << m;
  EXPECT_NE(m.find("line 2, column"), std::string::npos) << m;
  EXPECT_NE(m.find("1e400"), std::string::npos) << m;
  auto inf = parseText(BAD_INPUT_HDR "\"belt\",\"drive\": {\"K_L\": -Infinity}}");
  ASSERT_FALSE(inf);
  EXPECT_NE(inf.error().message.find("drive.K_L"), std::string::npos) << inf.error().message;
  EXPECT_NE(inf.error().message.find("line 1, column"), std::string::npos);
  EXPECT_NE(inf.error().message.find("NaN and Infinity are not JSON numbers"), std::string::npos)
      << inf.error().message;
  auto nan = parseText(BAD_INPUT_HDR "\"belt\",\"drive\": {\"Kp\": NaN}}");
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("drive.Kp"), std::string::npos) << nan.error().message;
  EXPECT_NE(nan.error().message.find("NaN and Infinity are not JSON numbers"), std::string::npos)
      << nan.error().message;
}

TEST(ProjectBadInput, IntegersAreRangeCheckedNotWrapped) {
  auto version = parseText(R"({"format":"flexteach-project","version":4294967297})");
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error().code, ErrorCode::kVersion);
  EXPECT_NE(version.error().message.find("4294967297"), std::string::npos);
  // 4294967316 = 2^32 + 20 wrapped to m = 20 before.
  auto m = parseText(BAD_INPUT_HDR R"("arm","ilt":{"m":4294967316}})");
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().message.find("ilt.m must be an integer in [0, 60], got 4294967316"),
            std::string::npos)
      << m.error().message;
  auto k = parseText(BAD_INPUT_HDR R"("arm","ilt":{"k":9223372036854775807}})");
  ASSERT_FALSE(k);
  EXPECT_NE(k.error().message.find("ilt.k must be an integer in [1, 65536], got "
                                   "9223372036854775807"),
            std::string::npos)
      << k.error().message;
  auto big = parseText(BAD_INPUT_HDR R"("arm","ilt":{"k":18446744073709551616}})");  // a double now
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find("ilt.k"), std::string::npos);
  auto fraction = parseText(BAD_INPUT_HDR R"("arm","ilt":{"modes":2.5}})");
  ASSERT_FALSE(fraction);
  EXPECT_NE(fraction.error().message.find("ilt.modes must be an integer in [1, 100], got 2.5"),
            std::string::npos)
      << fraction.error().message;
  auto periods = parseText(BAD_INPUT_HDR R"("belt","excitation":{"periods":-4294967295}})");
  ASSERT_FALSE(periods);
  EXPECT_NE(periods.error().message.find("excitation.periods"), std::string::npos);
}

TEST(ProjectBadInput, FileLevelProblemsNameTheFile) {
  const test::TempDir tmp;
  auto dir = loadProject(tmp.path());
  ASSERT_FALSE(dir);
  EXPECT_NE(dir.error().message.find(tmp.path().string()), std::string::npos);
  EXPECT_NE(dir.error().message.find("not a regular file"), std::string::npos)
      << dir.error().message;
  const std::string belt = exampleText("paper-belt.json");
  const auto utf16 = tmp / "utf16.json";
  {
    std::ofstream out(utf16, std::ios::binary);
    out << "\xFF\xFE";
    for (char c : belt) out << c << '\0';
  }
  auto wide = loadProject(utf16);
  ASSERT_FALSE(wide);
  EXPECT_NE(wide.error().message.find(utf16.string()), std::string::npos);
  EXPECT_NE(wide.error().message.find("UTF-16"), std::string::npos) << wide.error().message;
  const auto bom = tmp / "bom.json";
  {
    std::ofstream out(bom, std::ios::binary);
    out << "\xEF\xBB\xBF" << belt;
  }
  EXPECT_TRUE(loadProject(bom)) << "a UTF-8 byte order mark is harmless";
  // Deep nesting is refused, not a stack overflow.
  std::string deep = BAD_INPUT_HDR R"("belt","notes":)";
  for (int i = 0; i < 100000; ++i) deep += '[';
  auto d = parseText(deep);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("notes"), std::string::npos) << d.error().message;
}

#undef BAD_INPUT_HDR

}  // namespace
}  // namespace flexteach::io
