// Acceptance test of issue 18 for flexteach-cli: generated bad project files (every numeric field
// of the belt, arm and multi examples × a deterministic sample of tests/support/bad_inputs.hpp's
// values) run through `belt` / `arm` as a subprocess. The CLI must exit normally with 0, 1 or 2
// (no signal, no sanitizer abort, within the time limit), never report a non-finite number with
// exit 0 (nlohmann writes NaN and inf as null: a null where the example's report has a number),
// and every refusal must name the field's JSON path. Plus the CLI's option ranges (`ilt --k`)
// and `ilt` on an unstable F(s).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "support/bad_inputs.hpp"
#include "support/cli_runner.hpp"

namespace {

using flexteach::test::BadValue;
using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;

// "axes[1].report.f[3]" → "axes[].report.f[]": array lengths vary with the input.
std::string normalise(const std::string& path) {
  static const std::regex kIndex(R"(\[[0-9]+\])");
  return std::regex_replace(path, kIndex, "[]");
}

void collectTypes(const nlohmann::json& j, const std::string& path,
                  std::map<std::string, std::set<std::string>>& out) {
  out[normalise(path)].insert(j.is_number() ? "number" : j.type_name());
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collectTypes(*it, path + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      collectTypes(j[i], path + "[" + std::to_string(i) + "]", out);
    }
  }
}

// The first null of `report` where the baseline report only ever has numbers: a NaN or inf.
std::string nonFinite(const nlohmann::json& report,
                      const std::map<std::string, std::set<std::string>>& baseline) {
  std::map<std::string, std::set<std::string>> types;
  collectTypes(report, "", types);
  // Keys whose null is a documented value ("did not settle within the horizon", "no safe γ",
  // "no fast path: no cross-check").
  static const std::regex kNullable(
      R"((settling_time|settling_time_s|safe_gamma_rad_s|hub_fast_vs_ilt)$)");
  for (const auto& [path, kinds] : types) {
    if (!kinds.count("null") || std::regex_search(path, kNullable)) continue;
    auto it = baseline.find(path);
    if (it != baseline.end() && it->second.count("number") && !it->second.count("null")) {
      return path;
    }
  }
  return {};
}

// The values sampled for field i: two finite ones and one that is never valid (rotating, so that
// every value meets many fields and the sample is the same in every run).
std::vector<BadValue> sampleFor(std::size_t i) {
  static const std::vector<BadValue> kFinite = {
      BadValue::kHuge, BadValue::kNegHuge, BadValue::kZero, BadValue::kMinusOne, BadValue::kTiny};
  static const std::vector<BadValue> kOther = {
      BadValue::kNaN,    BadValue::kPosInf,  BadValue::kNegInf,   BadValue::kOverflow,
      BadValue::kString, BadValue::kNull,    BadValue::kArray,    BadValue::kObject,
      BadValue::kBool,   BadValue::kMissing, BadValue::kDuplicate};
#ifdef FLEXTEACH_SANITIZED
  // Each sanitized CLI start costs ~0.3 s: one value per field, alternating between the classes
  // (the in-process reader suite, tests/core/io/project_bad_input_test.cpp, stays exhaustive).
  return {i % 2 == 0 ? kOther[(i / 2) % kOther.size()] : kFinite[(i / 2) % kFinite.size()]};
#else
  return {kFinite[i % kFinite.size()], kFinite[(i + 2) % kFinite.size()],
          kOther[i % kOther.size()]};
#endif
}

void runExample(const std::string& name, const std::string& command, const std::string& options) {
  const TempDir tmp;
  const CliResult base = runCli(command + " " + example(name) + options);
  ASSERT_EQ(base.status, 0) << base.err;
  std::map<std::string, std::set<std::string>> baseline;
  collectTypes(nlohmann::json::parse(base.out), "", baseline);
  std::ifstream in(example(name));
  const auto doc = nlohmann::json::parse(in);
  const auto fields = flexteach::test::numericFields(doc);
  int runs = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto& f = fields[i];
    for (BadValue v : sampleFor(i)) {
      const auto text = flexteach::test::mutate(doc, f, v);
      if (!text) continue;
      const auto file = tmp / ("bad" + std::to_string(runs++) + ".json");
      std::ofstream(file) << *text;
      const std::string what =
          name + ": " + f.path + " = " + std::string(flexteach::test::badValueName(v));
      // `timeout`: a value that makes the pipeline run for minutes is a defect too.
      const CliResult r = flexteach::test::runProgram("timeout 60 " FLEXTEACH_CLI,
                                                      command + " " + file.string() + options);
      ASSERT_TRUE(r.status == 0 || r.status == 1 || r.status == 2)
          << what << ": exit status " << r.status << " (124: timeout, -1: signal)\n"
          << r.err;
      if (r.status == 0) {
        EXPECT_FALSE(flexteach::test::alwaysRefused(v)) << what << " was accepted";
        nlohmann::json report;
        ASSERT_NO_THROW(report = nlohmann::json::parse(r.out)) << what;
        const std::string bad = nonFinite(report, baseline);
        EXPECT_EQ(bad, "") << what << ": exit 0 with a non-finite number at " << bad;
      } else {
        EXPECT_NE(r.err.find(f.path), std::string::npos)
            << what << ": the message does not name " << f.path << ": " << r.err;
      }
    }
  }
#ifdef FLEXTEACH_SANITIZED
  EXPECT_GT(runs, 10);  // one value per field (sampleFor)
#else
  EXPECT_GT(runs, 30);
#endif
}

TEST(CliBadInput, BeltProjectFields) { runExample("paper-belt.json", "belt", ""); }
TEST(CliBadInput, ArmProjectFields) { runExample("paper-arm.json", "arm", ""); }
TEST(CliBadInput, MultiProjectFields) { runExample("two-axis.json", "belt", " --no-safe-gamma"); }

TEST(CliBadInput, IltOptionsHaveTheProjectFilesRanges) {
  // Aborted with std::length_error (k) or ran for minutes (1e9) before.
  for (const char* k : {"2147483647", "1000000000", "65537", "0"}) {
    const CliResult r = runCli(std::string("ilt --num 1 --den \"1 1\" --t 1 --k ") + k);
    EXPECT_EQ(r.status, 2) << k << ": " << r.err;
    EXPECT_NE(r.err.find("--k: ilt.k must be in [1, 65536], got " + std::string(k)),
              std::string::npos)
        << r.err;
  }
  EXPECT_EQ(runCli("ilt --num 1 --den \"1 1\" --t 1 --k 65536").status, 0);
  const CliResult m = runCli("ilt --num 1 --den \"1 1\" --t 1 --m 61");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("--m: ilt.m must be in [0, 60], got 61"), std::string::npos) << m.err;
  const CliResult wide = runCli("ilt --num 1 --den \"1 1\" --t 1 --k 99999999999");
  EXPECT_EQ(wide.status, 2) << wide.err;
}

TEST(CliBadInput, IltOfAnUnstableTransformIsExact) {
  // F = 1/(s − 11): f = e^(11t). The abscissa a/t = 12 is right of the pole at t = 1 but the
  // discretisation estimate at 3t (a/3t = 4) was not: 52,737 with an estimate of 4.8e-10 before.
  const CliResult r = runCli("ilt --num 1 --den \"1 -11\" --t 0.5,1,2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["shift"].get<double>(), 11.0);
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = j["t"][i].get<double>(), exact = std::exp(11.0 * t);
    const double f = j["f"][i].get<double>(), estimate = j["error_estimate"][i].get<double>();
    EXPECT_NEAR(f, exact, 1e-9 * exact) << t;
    EXPECT_LE(std::abs(f - exact), std::max(estimate, 1e-12 * exact)) << t;
  }
  // 3/((s − 1)(s + 2)) = e^t − e^(−2t), Talbot too.
  const CliResult tb = runCli("ilt --num 3 --den \"1 1 -2\" --t 1,4 --method talbot");
  ASSERT_EQ(tb.status, 0) << tb.err;
  const auto jt = nlohmann::json::parse(tb.out);
  for (std::size_t i = 0; i < 2; ++i) {
    const double t = jt["t"][i].get<double>();
    EXPECT_NEAR(jt["f"][i].get<double>(), std::exp(t) - std::exp(-2 * t), 1e-8 * std::exp(t));
  }
  // e^(1000·t) at t = 1 is beyond a double: an error, not inf (null) with exit 0.
  const CliResult big = runCli("ilt --num 1 --den \"1 -1000\" --t 1");
  EXPECT_EQ(big.status, 2) << big.out;
  EXPECT_NE(big.err.find("overflows"), std::string::npos) << big.err;
}

}  // namespace
