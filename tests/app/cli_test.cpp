// Runs flexteach-cli as a user would and checks exit codes, the JSON report and the CSV.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

struct CliRun {
  int status = -1;
  std::string out;
};

CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(FLEXTEACH_CLI) + " " + args + " 2>/tmp/flexteach_cli_err";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string stderrText() {
  std::ifstream in("/tmp/flexteach_cli_err");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string kPaper =
    std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/paper-belt.json";

TEST(Cli, HelpExplainsCommands) {
  CliRun r = runCli("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
  CliRun rp = runCli("plan --help");
  EXPECT_EQ(rp.status, 0);
  EXPECT_NE(rp.out.find("--csv"), std::string::npos);
}

TEST(Cli, PlanReportsThePaperMove) {
  const auto csv = std::filesystem::temp_directory_path() / "flexteach_plan.csv";
  CliRun r = runCli("plan " + kPaper + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << stderrText();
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
  const auto bad = std::filesystem::temp_directory_path() / "flexteach_bad.json";
  std::ofstream(bad) << R"({"format":"flexteach-project","version":1,"kind":"belt",
                           "drive":{"J_L":-1e-5}})";
  CliRun r = runCli("plan " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(stderrText().find("drive.J_L must be > 0 kg·m², got -1e-05"), std::string::npos)
      << stderrText();
  CliRun missing = runCli("plan /nonexistent/project.json");
  EXPECT_EQ(missing.status, 2);
  CliRun noargs = runCli("plan");
  EXPECT_EQ(noargs.status, 2);
  std::filesystem::remove(bad);
}

}  // namespace

namespace {

TEST(Cli, BeltReportsThePaperCase) {
  const auto csv = std::filesystem::temp_directory_path() / "flexteach_belt.csv";
  CliRun r = runCli("belt " + kPaper + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << stderrText();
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
  CliRun r = runCli("belt " + kPaper + " --compensation zoh");
  ASSERT_EQ(r.status, 0) << stderrText();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["compensation"]["method"], "zoh");
  EXPECT_GT(j["compensation"]["max_abs_difference_to_exact"].get<double>(), 0.0);
  CliRun bad = runCli("belt " + kPaper + " --compensation magic");
  EXPECT_EQ(bad.status, 2);
}

}  // namespace
