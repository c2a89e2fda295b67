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

const std::string kPaper =
    std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/paper-belt.json";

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
  CliResult r = runCli("plan " + kPaper + " --csv " + csv.string());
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
  EXPECT_NE(last.find(",6.2800000000000002,0,0"), std::string::npos) << last;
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
  CliResult r = runCli("belt " + kPaper + " --csv " + csv.string());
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
  CliResult r = runCli("belt " + kPaper + " --compensation zoh");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["compensation"]["method"], "zoh");
  EXPECT_GT(j["compensation"]["max_abs_difference_to_exact"].get<double>(), 0.0);
  CliResult bad = runCli("belt " + kPaper + " --compensation magic");
  EXPECT_EQ(bad.status, 2);
}

}  // namespace
