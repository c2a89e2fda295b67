// flexteach-cli compare-profiles, run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "flexteach/storage/experiment_log.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace {

using flexteach::test::example;
using flexteach::test::runCli;

TEST(CliProfiles, ComparesTrapezoidAndSCurveOnThePaperBelt) {
  auto r = runCli("compare-profiles " + example("paper-belt.json") + " --j-max 2e6");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 4u);
  EXPECT_EQ(j["j_max_source"], "option");
  EXPECT_EQ(j["rows"][0]["profile"], "trapezoid");
  EXPECT_EQ(j["rows"][0]["compensation"], "feed-forward");
  EXPECT_EQ(j["rows"][3]["profile"], "s-curve");
  EXPECT_EQ(j["rows"][3]["compensation"], "none");
  // T = D/v + v/a, and a/j longer for the S-curve (6.28 rad, 24 rad/s, 4314 rad/s²).
  const double trap = 6.28 / 24.0 + 24.0 / 4314.0;
  EXPECT_NEAR(j["rows"][0]["move_time_s"].get<double>(), trap, 1e-12);
  EXPECT_NEAR(j["rows"][2]["move_time_s"].get<double>(), trap + 4314.0 / 2e6, 1e-12);
  EXPECT_EQ(j["rows"][2]["objective_peak_jerk_rad_s3"].get<double>(), 2e6);
}

TEST(CliProfiles, TheProjectsJerkLimitIsTheDefault) {
  auto r = runCli("compare-profiles " + example("paper-belt-scurve.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["j_max_source"], "project");
  EXPECT_EQ(j["j_max_rad_s3"].get<double>(), 2e6);
}

TEST(CliProfiles, SavesToTheExperimentLog) {
  flexteach::test::TempDir dir;
  const std::string db = (dir.path() / "log.sqlite").string();
  auto r = runCli("compare-profiles " + example("paper-belt.json") + " --db '" + db + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("log"));
  auto log = flexteach::storage::ExperimentLog::open(db);
  ASSERT_TRUE(log);
  auto run = log->loadRun(j["log"]["id"].get<std::int64_t>(), false);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->kind, "profiles");
  EXPECT_EQ(run->metrics["rows"].size(), 4u);
}

TEST(CliProfiles, BadInputExitsTwo) {
  auto r = runCli("compare-profiles " + example("paper-belt.json") + " --j-max -5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("compare.j_max must be > 0 rad/s³, got -5"), std::string::npos) << r.err;
  r = runCli("compare-profiles " + example("paper-arm.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("belt project"), std::string::npos) << r.err;
}

}  // namespace
