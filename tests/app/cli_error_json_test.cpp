// `--error-json` (issue 21.2): an error as one JSON object on stderr with its code, its message
// and, when it is about one project field, the field's JSON path; a failed run whose error names
// no field gets the project's most unusual value as a hint, worded as one.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;

// The example `name` with the number at JSON pointer `where` set to `value`, written to `dir`.
std::string writeVariant(const TempDir& dir, const std::string& name, const std::string& where,
                         double value) {
  std::ifstream in(example(name));
  nlohmann::json doc = nlohmann::json::parse(in);
  doc.at(nlohmann::json::json_pointer(where)) = value;
  const auto file = dir / ("variant-" + name);
  std::ofstream(file) << doc.dump(2);
  return file.string();
}

nlohmann::json errorOf(const CliResult& r) {
  nlohmann::json j;
  EXPECT_NO_THROW(j = nlohmann::json::parse(r.err)) << r.err;
  return j.contains("error") ? j["error"] : nlohmann::json();
}

TEST(CliErrorJson, AFieldErrorCarriesItsPath) {
  const TempDir tmp;
  const std::string file = writeVariant(tmp, "paper-belt.json", "/drive/K_L", -1.0);
  const CliResult r = runCli("--error-json belt " + file);
  EXPECT_EQ(r.status, 2);
  const auto e = errorOf(r);
  EXPECT_EQ(e.value("code", ""), "invalid_argument");
  EXPECT_EQ(e.value("field", ""), "drive.K_L");
  EXPECT_NE(e.value("message", "").find(": drive.K_L must be > 0"), std::string::npos) << r.err;
  EXPECT_FALSE(e.contains("hint")) << r.err;
  // Without the flag: the same message as one line of text.
  const CliResult text = runCli("belt " + file);
  EXPECT_EQ(text.status, 2);
  EXPECT_EQ(text.err.rfind("flexteach-cli: " + file + ": drive.K_L must be > 0", 0), 0u)
      << text.err;
}

TEST(CliErrorJson, AnAxisFieldCarriesTheAxisPath) {
  const TempDir tmp;
  const std::string file = writeVariant(tmp, "two-axis.json", "/axes/1/motion/v_max", -2.0);
  const CliResult r = runCli("--error-json belt " + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(errorOf(r).value("field", ""), "axes[1].motion.v_max") << r.err;
  const std::string table =
      writeVariant(tmp, "two-axis.json", "/axes/1/load_inertia_table/J_L/2", 0.0);
  const CliResult t = runCli("--error-json belt " + table);
  EXPECT_EQ(t.status, 2);
  EXPECT_EQ(errorOf(t).value("field", ""), "axes[1].load_inertia_table.J_L[2]") << t.err;
}

TEST(CliErrorJson, AParseErrorCarriesItsPath) {
  const TempDir tmp;
  const auto file = tmp / "typo.json";
  std::ofstream(file) << R"({"format":"flexteach-project","version":1,"kind":"arm",)"
                      << R"("tip_motion":{"T":"0.005"}})";
  const CliResult r = runCli("--error-json arm " + file.string());
  EXPECT_EQ(r.status, 2);
  const auto e = errorOf(r);
  EXPECT_EQ(e.value("code", ""), "parse");
  EXPECT_EQ(e.value("field", ""), "tip_motion.T") << r.err;
}

TEST(CliErrorJson, AnErrorAboutNoFieldHasNone) {
  const CliResult r = runCli("--error-json belt /nonexistent/project.json");
  EXPECT_EQ(r.status, 2);
  const auto e = errorOf(r);
  EXPECT_EQ(e.value("code", ""), "io");
  EXPECT_FALSE(e.contains("field")) << r.err;
}

}  // namespace
