// Runs flexteach-cli as a user would and checks exit codes, the JSON report and the CSV.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_runner.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;

using flexteach::test::kPaperBelt;

TEST(Cli, HelpExplainsCommands) {
  CliResult r = runCli("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
  CliResult rp = runCli("plan --help");
  EXPECT_EQ(rp.status, 0);
  EXPECT_NE(rp.out.find("--csv"), std::string::npos);
}

TEST(Cli, PlanReportsThePaperMove) {
  const flexteach::test::TempDir tmp;
  const auto csv = tmp / "plan.csv";
  CliResult r = runCli("plan " + kPaperBelt + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "trapezoid");
  EXPECT_NEAR(j["move_time"].get<double>(), 6.28 / 24.0 + 24.0 / 4314.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["T"].get<double>(), 0.00025);
  EXPECT_DOUBLE_EQ(j["peak_velocity"].get<double>(), 24.0);
  EXPECT_DOUBLE_EQ(j["peak_acceleration"].get<double>(), 4314.0);
  EXPECT_EQ(j["switch_times"].size(), 4u);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,r,r_vel,r_acc");
  std::size_t rows = 0;
  std::string line, last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, j["samples"].get<std::size_t>());
  EXPECT_NE(last.find(",6.28,0,0"), std::string::npos) << last;
  std::filesystem::remove(csv);
}

TEST(Cli, BadProjectExitsTwoWithMessage) {
  const flexteach::test::TempDir tmp;
  const auto bad = tmp / "bad.json";
  std::ofstream(bad) << R"({"format":"flexteach-project","version":1,"kind":"belt",
                           "drive":{"J_L":-1e-5}})";
  CliResult r = runCli("plan " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("drive.J_L must be > 0 kg·m², got -1e-05"), std::string::npos) << r.err;
  CliResult missing = runCli("plan /nonexistent/project.json");
  EXPECT_EQ(missing.status, 2);
  CliResult noargs = runCli("plan");
  EXPECT_EQ(noargs.status, 2);
  std::filesystem::remove(bad);
}

}  // namespace

namespace {

TEST(Cli, BeltReportsThePaperCase) {
  const flexteach::test::TempDir tmp;
  const auto csv = tmp / "belt.csv";
  CliResult r = runCli("belt " + kPaperBelt + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["poles"].size(), 4u);
  EXPECT_GT(j["resonance_hz"].get<double>(), 300.0);
  EXPECT_LT(j["numerical_vs_analytical"]["position"].get<double>(), 1e-9);
  EXPECT_GT(j["residual_vibration"]["uncompensated"].get<double>(),
            100 * j["residual_vibration"]["compensated"].get<double>());
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,r,r_vel,r_acc,u,motor_pos,motor_vel,motor_acc,load_pos,load_vel,load_acc,"
            "load_ideal");
  std::size_t rows = 0;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, j["samples"].get<std::size_t>());
  std::filesystem::remove(csv);
}

TEST(Cli, BeltCompensationOverride) {
  CliResult r = runCli("belt " + kPaperBelt + " --compensation zoh");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["compensation"]["method"], "zoh");
  EXPECT_GT(j["compensation"]["max_abs_difference_to_exact"].get<double>(), 0.0);
  CliResult bad = runCli("belt " + kPaperBelt + " --compensation magic");
  EXPECT_EQ(bad.status, 2);
}

}  // namespace

namespace {

// `plan --j-max` plans the jerk-limited S-curve: it reaches the target, reports the jerk, and the
// CSV gains r_jerk.
TEST(Cli, PlanJerkLimitedReachesTargetAndReportsJerk) {
  const flexteach::test::TempDir tmp;
  const auto csv = tmp / "scurve.csv";
  CliResult r = runCli("plan " + kPaperBelt + " --j-max 2e6 --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "s-curve");
  EXPECT_DOUBLE_EQ(j["j_max"].get<double>(), 2e6);
  EXPECT_DOUBLE_EQ(j["peak_jerk"].get<double>(), 2e6);
  EXPECT_DOUBLE_EQ(j["peak_acceleration"].get<double>(), 4314.0);
  EXPECT_NEAR(j["move_time"].get<double>(), 6.28 / 24.0 + 24.0 / 4314.0 + 4314.0 / 2e6, 1e-12);
  EXPECT_EQ(j["switch_times"].size(), 8u);
  EXPECT_DOUBLE_EQ(j["moves"][0]["jerk"].get<double>(), 2e6);
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(header, "t,r,r_vel,r_acc,r_jerk");
  while (std::getline(in, line)) last = line;
  EXPECT_NE(last.find(",6.28,0,0,0"), std::string::npos) << last;
  // Without the option the paper project stays a trapezoid with zero jerk.
  CliResult t = runCli("plan " + kPaperBelt);
  ASSERT_EQ(t.status, 0) << t.err;
  const auto jt = nlohmann::json::parse(t.out);
  EXPECT_EQ(jt["kind"], "trapezoid");
  EXPECT_EQ(jt["peak_jerk"].get<double>(), 0.0);
  EXPECT_TRUE(jt["j_max"].is_null());
  // A bad value names the field.
  CliResult bad = runCli("plan " + kPaperBelt + " --j-max -5");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("motion.j_max"), std::string::npos) << bad.err;
}

TEST(Cli, BeltJerkLimitedReportsObjective) {
  CliResult r = runCli("belt " + kPaperBelt + " --j-max 2e6");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["objective"]["kind"], "s-curve");
  EXPECT_DOUBLE_EQ(j["objective"]["peak_jerk"].get<double>(), 2e6);
  EXPECT_DOUBLE_EQ(j["objective"]["j_max"].get<double>(), 2e6);
  EXPECT_LT(std::abs(j["load"]["final_error"].get<double>()), 1e-6);
}

}  // namespace
