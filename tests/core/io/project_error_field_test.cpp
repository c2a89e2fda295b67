// Issue 21.2: every refusal of a project field carries the field's JSON path in Error::field,
// as the project file spells it, so the GUI marks the field without reading the message. The
// keys come from the example files' JSON (tests/support/bad_inputs.hpp walks every number of the
// document), each set to every bad value (NaN, ±Infinity, 1e400, ±1e308, 0, -1, 1e-300, wrong
// types, null, missing, duplicate), through parseProject, which parses and validates.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "flexteach/io/project.hpp"
#include "support/bad_inputs.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

std::string fieldExampleText(const std::string& name) {
  return test::slurp(std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "resources/examples" / name);
}

// "axes[1].load_inertia_table.position[3]" → "axes[].load_inertia_table.position[]".
std::string withoutIndices(const std::string& path) {
  std::string out;
  bool in_index = false;
  for (char c : path) {
    if (c == '[') {
      in_index = true;
      out += "[]";
    } else if (c == ']') {
      in_index = false;
    } else if (!in_index) {
      out += c;
    }
  }
  return out;
}

// The checks that relate two fields: a bad value of the first may be reported at the second
// (whose message the test requires to name it). The constraints of the file format: the servo
// period bounds the excitation's band and lengths, ilt.k bounds ilt.k_max, excitation.periods
// bounds discard_periods, f_low_hz < f_high_hz, a table's positions increase. Any other field
// reported for a bad value fails the test.
const std::multimap<std::string, std::string>& crossFieldChecks() {
  static const std::multimap<std::string, std::string> kPairs = {
      {"ilt.k", "ilt.k_max"},
      {"excitation.f_high_hz", "excitation.f_low_hz"},
      {"excitation.periods", "excitation.discard_periods"},
      {"excitation.period_samples", "excitation.f_low_hz"},
      {"excitation.period_samples", "excitation.f_high_hz"},
      {"excitation.period_samples", "excitation.periods"},
      {"excitation.period_samples", "excitation.fade_s"},
      {"motion.T", "excitation.f_low_hz"},
      {"motion.T", "excitation.f_high_hz"},
      {"motion.T", "excitation.periods"},
      {"motion.T", "excitation.fade_s"},
      {"axes[].load_inertia_table.position[]", "axes[].load_inertia_table.position[]"},
  };
  return kPairs;
}

bool allowedCrossField(const std::string& mutated, const std::string& reported) {
  const auto [lo, hi] = crossFieldChecks().equal_range(withoutIndices(mutated));
  for (auto it = lo; it != hi; ++it) {
    if (it->second == withoutIndices(reported)) return true;
  }
  return false;
}

struct Tally {
  int refused = 0;
  int exact = 0;
  std::set<std::string> cross;  // "mutated -> reported" pairs seen
};

Tally checkFields(const std::string& name) {
  Tally tally;
  const auto doc = nlohmann::json::parse(fieldExampleText(name));
  const auto fields = test::numericFields(doc);
  EXPECT_GE(fields.size(), 10u) << name;
  for (const auto& f : fields) {
    for (test::BadValue v : test::kAllBadValues) {
      const auto text = test::mutate(doc, f, v);
      if (!text) continue;
      const auto p = parseProject(*text);
      if (p) continue;
      ++tally.refused;
      const std::string what = name + ": " + f.path + " = " + std::string(test::badValueName(v));
      const Error& e = p.error();
      if (e.field == f.path) {
        ++tally.exact;
        continue;
      }
      EXPECT_TRUE(allowedCrossField(f.path, e.field))
          << what << ": field \"" << e.field << "\", expected \"" << f.path << "\": " << e.message;
      EXPECT_NE(e.message.find(e.field), std::string::npos) << what << ": " << e.message;
      tally.cross.insert(f.path + " -> " + e.field);
    }
  }
  // Nearly every refusal names exactly the field that was set.
  EXPECT_GT(tally.refused, static_cast<int>(fields.size())) << name;
  EXPECT_GE(tally.exact, tally.refused * 9 / 10) << name;
  return tally;
}

TEST(ProjectErrorField, BeltFieldsCarryTheirPath) {
  const Tally t = checkFields("paper-belt.json");
  EXPECT_TRUE(t.cross.empty()) << *t.cross.begin();  // no two-field check in the plain belt
}
TEST(ProjectErrorField, BeltExcitationFieldsCarryTheirPath) {
  checkFields("soft-belt-excitation.json");
}
TEST(ProjectErrorField, ArmFieldsCarryTheirPath) { checkFields("paper-arm.json"); }
TEST(ProjectErrorField, ArmWithJerkLimitCarriesTheirPath) {
  checkFields("paper-arm-payload-scurve.json");
}
TEST(ProjectErrorField, MultiFieldsCarryTheAxisPath) {
  const Tally t = checkFields("two-axis.json");
  // The axis' own sections report under the axis: the single-axis validators name "drive.K_L".
  for (const auto& pair : t.cross) {
    EXPECT_NE(pair.find("load_inertia_table.position"), std::string::npos) << pair;
  }
}

TEST(ProjectErrorField, TheKeyAndTheFileLevelProblems) {
  auto unknown =
      parseProject(R"({"format":"flexteach-project","version":1,"kind":"belt","drive":{"KL":1}})");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().field, "drive.KL");
  auto method = parseProject(
      R"({"format":"flexteach-project","version":1,"kind":"multi","axes":[{"name":"a"},)"
      R"({"name":"b","compensation":{"method":"exactly"}}]})");
  ASSERT_FALSE(method);
  EXPECT_EQ(method.error().field, "axes[1].compensation.method");
  EXPECT_EQ(method.error().message.rfind("axes[1].compensation.method must be", 0), 0u)
      << method.error().message;
  auto version = parseProject(R"({"format":"flexteach-project","version":2})");
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error().field, "version");
  // Not about one field: a file that cannot be read.
  const test::TempDir tmp;
  auto missing = loadProject(tmp / "absent.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().field, "");
}

}  // namespace
}  // namespace flexteach::io
