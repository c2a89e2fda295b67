// `belt` estimates the memory of a run before allocating it (issue 18): a run above the budget
// exits 2 with a message naming T, the horizon, the estimate and the budget instead of dying of
// std::bad_alloc (exit 134); the exact method streams in O(1) memory, with --csv too (issue 22:
// the CSV is written as the run streams), so the runs with series are the discrete methods'.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "flexteach/pipeline/run_belt.hpp"
#include "support/cli_runner.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::kPaperBelt;
using flexteach::test::runCli;

// The paper's belt with another servo period and move distance.
std::string projectWith(const flexteach::test::TempDir& tmp, double T, double distance) {
  std::ifstream in(kPaperBelt);
  nlohmann::json j = nlohmann::json::parse(in);
  j["motion"]["T"] = T;
  j["motion"]["distance"] = distance;
  const auto path = (tmp / "long.json").string();
  std::ofstream(path) << j.dump(2);
  return path;
}

TEST(CliMemory, ALongRunWithSeriesAboveTheBudgetExitsTwoNamingTAndTheHorizon) {
  const flexteach::test::TempDir tmp;
  // 9.8e7 samples, inside the planner's 1e8 limit: ~18 GB with series (zoh stores them).
  const std::string project = projectWith(tmp, 1.05e-7, 240.0) + " --compensation zoh";
  CliResult r =
      runCli("belt " + project + " --csv " + (tmp / "long.csv").string() + " --memory-budget 4G");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("motion.T = 1.05e-07 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("horizon of 10.3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("memory budget of 4 GiB"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  // The default budget (half the physical memory) refuses it too below 36 GB of memory.
  if (flexteach::pipeline::beltMemoryBudget({}) < 1.8e10) {
    CliResult d = runCli("belt " + project + " --csv " + (tmp / "long.csv").string());
    EXPECT_EQ(d.status, 2) << d.err;
    EXPECT_NE(d.err.find("memory budget"), std::string::npos) << d.err;
  }
}

TEST(CliMemory, TheBudgetOptionTakesUnitsAndRefusesNonsense) {
  const flexteach::test::TempDir tmp;
  CliResult small =
      runCli("belt " + kPaperBelt + " --csv " + (tmp / "b.csv").string() + " --memory-budget 100k");
  EXPECT_EQ(small.status, 2) << small.err;
  EXPECT_NE(small.err.find("memory budget of 100 KiB"), std::string::npos) << small.err;
  // The streamed run (with or without --csv) needs only its chunk buffers.
  CliResult metrics = runCli("belt " + kPaperBelt + " --memory-budget 64M");
  EXPECT_EQ(metrics.status, 0) << metrics.err;
  CliResult csv =
      runCli("belt " + kPaperBelt + " --csv " + (tmp / "b.csv").string() + " --memory-budget 64M");
  EXPECT_EQ(csv.status, 0) << csv.err;
  for (const char* bad : {"-5", "0", "lots"}) {
    CliResult b = runCli("belt " + kPaperBelt + " --memory-budget " + bad);
    EXPECT_EQ(b.status, 2) << bad;
  }
}

}  // namespace
