// flexteach-cli tune and robustness, run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "flexteach/storage/experiment_log.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace {

using flexteach::test::example;
using flexteach::test::runCli;

TEST(CliTune, RecommendsAGammaUnderATorqueLimitAndStoresTheStudy) {
  flexteach::test::TempDir dir;
  const std::string db = (dir.path() / "log.sqlite").string();
  auto r = runCli("tune " + example("paper-belt.json") +
                  " --max-torque 0.02 --points 21 --json --max-limits --db '" + db + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& best = j["recommended"];
  ASSERT_TRUE(best.is_object());
  EXPECT_TRUE(best["feasible"].get<bool>());
  EXPECT_LE(best["peak_torque_Nm"].get<double>(), 0.02);
  EXPECT_LT(best["gamma_rad_s"].get<double>(), 130.0);
  EXPECT_FALSE(j["project"]["feasible"].get<bool>());
  EXPECT_EQ(j["scan"].size(), 21u);
  EXPECT_TRUE(j["max_limits"]["max_a_max_rad_s2"].is_number());
  // The study is in the log, with its scan as series.
  auto log = flexteach::storage::ExperimentLog::open(db);
  ASSERT_TRUE(log);
  auto run = log->loadRun(j["log"]["id"].get<std::int64_t>(), true);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->kind, "tune");
  EXPECT_EQ(run->metrics["recommended"]["gamma_rad_s"], best["gamma_rad_s"]);
  ASSERT_FALSE(run->series.empty());
  EXPECT_EQ(run->series[0].name, "gamma");
  EXPECT_EQ(run->series[0].values.size(), 21u);
}

// Issue 9's acceptance: on both belt examples, with their own motor limits, the recommendation
// fits them (the figures are from the simulated run of that γ).
TEST(CliTune, BothBeltExamplesGetAGammaWithinTheirMotorLimits) {
  for (const char* name : {"paper-belt.json", "soft-belt.json"}) {
    SCOPED_TRACE(name);
    auto r = runCli("tune " + example(name) + " --points 21 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& best = j["recommended"];
    ASSERT_TRUE(best.is_object()) << j["reason"];
    EXPECT_TRUE(best["feasible"].get<bool>());
    const double v_lim = j["limits"]["velocity_rad_s"].get<double>();
    const double t_lim = j["limits"]["torque_Nm"].get<double>();
    EXPECT_LE(best["taught_peak_velocity_rad_s"].get<double>(), v_lim);
    EXPECT_LE(best["motor_peak_velocity_rad_s"].get<double>(), v_lim);
    EXPECT_LE(best["peak_torque_Nm"].get<double>(), t_lim);
    EXPECT_GT(best["gamma_rad_s"].get<double>(), 130.0);  // faster than the paper's choice
    EXPECT_FALSE(j["at_scan_edge"].get<bool>());
  }
}

TEST(CliTune, TheSummaryNamesTheBindingLimit) {
  auto r = runCli("tune " + example("soft-belt.json") + " --max-torque 0.02 --points 11");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("recommended"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("torque"), std::string::npos) << r.out;
}

TEST(CliTune, NothingFitsExitsOneAndBadInputTwo) {
  auto r = runCli("tune " + example("paper-belt.json") +
                  " --max-velocity 20 --gamma-min 100 --gamma-max 1000 --points 5 --json");
  EXPECT_EQ(r.status, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["recommended"].is_null());
  EXPECT_NE(j["reason"].get<std::string>().find("velocity"), std::string::npos);
  r = runCli("tune " + example("paper-belt.json") + " --tolerance -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tune.tolerance"), std::string::npos) << r.err;
  EXPECT_EQ(runCli("tune " + example("paper-arm.json")).status, 2);
}

TEST(CliRobustness, GridBandAndMonteCarlo) {
  auto r = runCli("robustness " + example("soft-belt.json") +
                  " --param K_L --range -20:20 --points 9 --monte-carlo 16 --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["grid"].size(), 9u);
  EXPECT_DOUBLE_EQ(j["grid"][0]["errors"][0].get<double>(), -0.2);
  EXPECT_TRUE(j["band"]["low"].is_number());
  EXPECT_EQ(j["monte_carlo"]["samples"], 16);
  EXPECT_EQ(j["monte_carlo"]["seed"], 3);
  // Same seed, same numbers.
  auto again = runCli("robustness " + example("soft-belt.json") +
                      " --param K_L --range -20:20 --points 9 --monte-carlo 16 --seed 3");
  EXPECT_EQ(again.out, r.out);
}

TEST(CliRobustness, BadOptionsNameTheProblem) {
  auto r = runCli("robustness " + example("paper-belt.json") + " --param K");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("K_L, J_L, D_L, J_M, Kp, Kv"), std::string::npos) << r.err;
  r = runCli("robustness " + example("paper-belt.json") + " --range 20");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("LOW:HIGH"), std::string::npos) << r.err;
  r = runCli("robustness " + example("paper-belt.json") + " --param K_L --param J_L --param D_L");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("robustness.grid"), std::string::npos) << r.err;
}

}  // namespace
