// flexteach-cli with a multi-axis project (kind "multi"), run as a user would: `belt` reports
// every axis, the common move time, the stretch factors and the J_L worst case; `export` writes
// all axes; tune and robustness study one belt axis (--axis); every other command says that it
// does not support multi-axis projects.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_multi.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;

TEST(CliMulti, BeltRunsEveryAxisAndReportsTheCommonTime) {
  const CliResult r = runCli("belt " + example("two-axis.json") + " --no-safe-gamma");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  auto project = flexteach::io::loadProject(example("two-axis.json"));
  ASSERT_TRUE(project);
  flexteach::pipeline::MultiRunOptions o;
  o.safe_gamma = false;
  auto run = flexteach::pipeline::runMulti(*project, o);
  ASSERT_TRUE(run);
  EXPECT_EQ(j["move_time_s"].get<double>(), run->move_time);
  EXPECT_EQ(j["slowest_axis"], "base");
  ASSERT_EQ(j["axes"].size(), 2u);
  EXPECT_EQ(j["axes"][0]["stretch_factor"].get<double>(), 1.0);
  EXPECT_EQ(j["axes"][1]["stretch_factor"].get<double>(), run->axes[1].sync.stretch_factor);
  EXPECT_GT(j["axes"][1]["stretch_factor"].get<double>(), 1.0);
  // The per-axis report is the single-axis `belt` report of the synchronised axis.
  EXPECT_EQ(j["axes"][1]["report"]["residual_vibration"]["compensated"].get<double>(),
            run->axes[1].belt->metrics.residual_vibration_compensated);
  const auto& inertia = j["axes"][1]["inertia"];
  EXPECT_EQ(inertia["worst"]["J_L_kgm2"].get<double>(), run->axes[1].inertia->worstSample().J_L);
  EXPECT_TRUE(inertia["safe_gamma_rad_s"].is_null());
  EXPECT_EQ(j["summary"]["inertia_worst_axis"], "wrist");
}

TEST(CliMulti, TheTableNamesTheCommonTimeStretchAndWorstCase) {
  const CliResult r = runCli("belt " + example("two-axis.json") + " --table --no-safe-gamma");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("common move time T_move"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrist"), std::string::npos);
  EXPECT_NE(r.out.find("worst residual"), std::string::npos);
  EXPECT_NE(r.out.find("stretch"), std::string::npos);
}

TEST(CliMulti, ExportWritesOneTableOrOneFilePerAxis) {
  TempDir tmp;
  const fs::path csv = tmp / "robot.csv";
  CliResult r =
      runCli("export " + example("two-axis.json") + " --format csv --out " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = flexteach::test::slurp(csv);
  EXPECT_NE(text.find("t_s,base_rad,wrist_rad\n"), std::string::npos);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 1u);
  r = runCli("export " + example("two-axis.json") +
             " --format cia402 --unit counts --counts-per-rev 131072 --cia-exponent -5 --out " +
             (tmp / "ax.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "ax-base.csv"));
  EXPECT_TRUE(fs::exists(tmp / "ax-wrist.csv"));
  EXPECT_EQ(nlohmann::json::parse(r.out)["files"].size(), 2u);
}

TEST(CliMulti, TheSingleAxisBeltCommandIsUnchanged) {
  const CliResult r = runCli("belt " + example("paper-belt.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  auto run = flexteach::pipeline::runBelt(*flexteach::io::loadProject(example("paper-belt.json")));
  ASSERT_TRUE(run);
  EXPECT_EQ(j["residual_vibration"]["compensated"].get<double>(),
            run->metrics.residual_vibration_compensated);
  EXPECT_FALSE(j.contains("axes"));
}

// `log add` stores a multi-axis run as one run, its series grouped by axis (the GUI's Save Run
// stores the same record: pipeline::multiRunRecord).
TEST(CliMulti, LogAddStoresOneRunWithEveryAxis) {
  TempDir dir;
  const std::string db = (dir.path() / "log.sqlite").string();
  const CliResult add = runCli("log --db '" + db + "' add " + example("two-axis.json"));
  ASSERT_EQ(add.status, 0) << add.err;
  const auto added = nlohmann::json::parse(add.out);
  const CliResult show =
      runCli("log --db '" + db + "' show " + std::to_string(added["id"].get<long long>()));
  ASSERT_EQ(show.status, 0) << show.err;
  const auto j = nlohmann::json::parse(show.out);
  EXPECT_EQ(j["kind"], "multi");
  ASSERT_EQ(j["parameters"]["axes"].size(), 2u);
  for (const auto& axis : j["parameters"]["axes"]) {
    const std::string prefix = "axes/" + axis["name"].get<std::string>() + "/";
    bool found = false;
    for (const auto& s : j["series"])
      found = found || s["name"].get<std::string>().rfind(prefix, 0) == 0;
    EXPECT_TRUE(found) << prefix;
  }
}

// Issue 20.8: the study of one axis is the study of that axis as the multi run runs it.
TEST(CliMulti, TuneAndRobustnessStudyTheSynchronisedAxis) {
  auto project = flexteach::io::loadProject(example("two-axis.json"));
  ASSERT_TRUE(project);
  auto wrist = flexteach::pipeline::synchronisedAxisProject(*project, 1);
  ASSERT_TRUE(wrist);
  flexteach::test::TempDir dir;
  const std::string single = (dir.path() / "wrist.json").string();
  ASSERT_TRUE(flexteach::io::saveProject(*wrist, single));
  for (const std::string cmd : {"tune --points 9 --json", "robustness --points 5"}) {
    const CliResult by_axis = runCli(cmd + " " + example("two-axis.json") + " --axis wrist");
    ASSERT_EQ(by_axis.status, 0) << cmd << ": " << by_axis.err;
    const CliResult direct = runCli(cmd + " '" + single + "'");
    ASSERT_EQ(direct.status, 0) << cmd << ": " << direct.err;
    auto a = nlohmann::json::parse(by_axis.out), b = nlohmann::json::parse(direct.out);
    a.erase("compute_seconds");
    b.erase("compute_seconds");
    EXPECT_EQ(a.dump(), b.dump()) << cmd;
  }
}

TEST(CliMulti, OtherCommandsSayTheyDoNotSupportMultiAxisProjects) {
  for (const char* cmd : {"plan", "arm", "compare-shapers"}) {
    const CliResult r = runCli(std::string(cmd) + " " + example("two-axis.json"));
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_NE(r.err.find("does not support multi-axis projects"), std::string::npos)
        << cmd << ": " << r.err;
  }
  // tune and robustness study one belt axis: without --axis they say how to choose it.
  for (const char* cmd : {"tune", "robustness"}) {
    const CliResult r = runCli(std::string(cmd) + " " + example("two-axis.json"));
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_NE(r.err.find("give --axis NAME (belt axes: base, wrist)"), std::string::npos)
        << cmd << ": " << r.err;
    const CliResult bad =
        runCli(std::string(cmd) + " " + example("two-axis.json") + " --axis elbow");
    EXPECT_EQ(bad.status, 2) << cmd;
    EXPECT_NE(bad.err.find("there is no belt axis \"elbow\""), std::string::npos) << bad.err;
  }
  const CliResult j = runCli("belt " + example("two-axis.json") + " --j-max 1e6");
  EXPECT_EQ(j.status, 2);
  EXPECT_NE(j.err.find("--j-max is for single-axis projects"), std::string::npos);
}

}  // namespace
