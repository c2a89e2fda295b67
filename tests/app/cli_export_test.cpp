// flexteach-cli export, run as a user would: every format from the paper's project, the JSON
// summary, and exit 2 with a clear message (nothing written) when the export is rejected.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <regex>
#include <sstream>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using flexteach::test::CliResult;
using flexteach::test::runCli;
using flexteach::test::slurp;
using flexteach::test::TempDir;

using flexteach::test::kPaperBelt;

TEST(CliExport, HelpNamesEveryFormat) {
  CliResult r = runCli("export --help");
  EXPECT_EQ(r.status, 0);
  for (const char* f : {"csv", "json", "cia402", "galil", "pvt", "pmac", "linuxcnc", "mat"}) {
    EXPECT_NE(r.out.find(f), std::string::npos) << f;
  }
}

TEST(CliExport, EveryFormatFromThePaperProject) {
  TempDir tmp;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"csv", ""},
      {"json", "--unit deg"},
      {"cia402", "--unit counts --counts-per-rev 131072 --cia-exponent -5"},
      {"galil", "--unit counts --counts-per-rev 10000 --galil-tm 125"},
      {"pvt", "--segment-time 0.002"},
      {"pmac", "--segment-time 0.002 --unit mm --pulley-radius 0.02"},
      {"linuxcnc", "--unit counts --counts-per-rev 10000 --cycle 0.001"},
      {"c", "--unit counts --counts-per-rev 10000"},
      {"mat", ""}};
  for (const auto& [format, extra] : cases) {
    const fs::path out = tmp / ("u." + format);
    CliResult r = runCli("export " + kPaperBelt + " --format " + format + " --out " + out.string() +
                         " " + extra);
    ASSERT_EQ(r.status, 0) << format << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], format);
    EXPECT_EQ(j["file"], out.string());
    EXPECT_EQ(j["signal"], "u");
    EXPECT_GT(j["samples"].get<std::size_t>(), 10u) << format;
    EXPECT_TRUE(j.contains("scaling")) << format;
    EXPECT_TRUE(fs::exists(out)) << format;
    EXPECT_GT(fs::file_size(out), 100u) << format;
  }
}

TEST(CliExport, GalilFinalCountIsTheSumOfTheIncrementsInTheFile) {
  TempDir tmp;
  const fs::path out = tmp / "u.dmc";
  CliResult r =
      runCli("export " + kPaperBelt + " --format galil --out " + out.string() +
             " --unit counts --counts-per-rev 10000 --gear-ratio 3 --galil-tm 125 --invert");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::int64_t sum = 0;
  const std::regex cd("CD (-?[0-9]+)");
  std::istringstream in(slurp(out));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("CD ", 0) != 0 || line.find('=') != std::string::npos) continue;
    for (std::sregex_iterator it(line.begin(), line.end(), cd), end; it != end; ++it) {
      sum += std::stoll((*it)[1]);
    }
  }
  EXPECT_EQ(sum, j["final_count"].get<std::int64_t>());
  // 6.28 rad · 3 · 10000/2π ≈ 29985 counts, negative (inverted).
  EXPECT_NEAR(static_cast<double>(sum), -6.28 * 3 * 10000 / (2 * 3.141592653589793), 1.0);
  EXPECT_EQ(j["scaling"]["sign"], -1);
  EXPECT_EQ(j["details"]["dt"], 1);
}

TEST(CliExport, ArmMotorAngleIsGearRatioTimesHub) {
  TempDir tmp;
  const fs::path out = tmp / "motor.csv";
  const std::string arm = std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/paper-arm.json";
  CliResult m = runCli("export " + arm + " --format csv --signal motor --out " + out.string());
  ASSERT_EQ(m.status, 0) << m.err;
  CliResult h = runCli("export " + arm + " --format csv --signal u --out " + out.string());
  ASSERT_EQ(h.status, 0) << h.err;
  const auto jm = nlohmann::json::parse(m.out), jh = nlohmann::json::parse(h.out);
  EXPECT_EQ(jm["signal"], "motor");
  EXPECT_EQ(jm["samples"], jh["samples"]);
  EXPECT_NEAR(jm["final_value"].get<double>(), 5.0 * jh["final_value"].get<double>(), 1e-12);
}

TEST(CliExport, RejectedExportsExitTwoAndWriteNothing) {
  TempDir tmp;
  const fs::path out = tmp / "old.txt";
  std::ofstream(out) << "old\n";
  const std::string base = "export " + kPaperBelt + " --out " + out.string() + " ";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--format galil --unit counts --counts-per-rev 10000 --galil-tm 125 "
            "--galil-max-increment 10",
            "per-segment limit ±10"},
           {"--format cia402 --unit counts --counts-per-rev 10000 --cycle 0.0000625 "
            "--cia-exponent -7",
            "0x60C2:01"},
           {"--format cia402 --unit counts --counts-per-rev 10000", "nearest: 0.001 s"},
           {"--format galil --unit counts --counts-per-rev 10000", "galil.tm_us"},
           {"--format pmac --segment-time 0.0025", "whole number of ms"},
           {"--format cia402 --unit counts --counts-per-rev 10000 --cia-exponent -5 "
            "--cia-cycles 0.001,0.002",
            "not accepted by the drive family"},
           {"--format cia402 --unit counts --counts-per-rev 1e10 --cycle 0.001", "INT32"},
           {"--format galil", "unit must be counts"},
           {"--format csv --unit counts", "counts_per_rev must be in [1, 1e+12] counts, got 0"},
           {"--format csv --unit inch", "unit must be one of rad, deg, mm, counts"},
           {"--format xml", "format must be one of"},
           {"--format csv --signal motor", "signal motor is the arm's motor angle"},
           {"--format galil --unit counts --counts-per-rev 10000 --galil-tm 125 --cycle 0.003",
            "not a Galil contour segment"}}) {
    CliResult r = runCli(base + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(slurp(out), "old\n") << c.args;
  }
  CliResult missing = runCli("export /nonexistent.json --format csv --out " + out.string());
  EXPECT_EQ(missing.status, 2);
  CliResult noformat = runCli("export " + kPaperBelt + " --out " + out.string());
  EXPECT_EQ(noformat.status, 2);
}

}  // namespace
