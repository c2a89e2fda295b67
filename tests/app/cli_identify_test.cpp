// Runs `flexteach-cli identify` as a user would on logs written here from the project's
// simulator with a known, different drive model (the fit only sees the CSV): headers with units
// (ms, deg), --map with an input column, --json, --out, and the exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"
#include "support/cli_runner.hpp"

namespace {

using flexteach::test::runCli;
using flexteach::test::TempDir;
using nlohmann::json;
namespace ft = flexteach;

// The paper's belt with no compensation: the project's taught data is the trapezoid u = r,
// which excites the belt mode.
ft::io::Project startProject() {
  ft::io::Project p = ft::io::defaultProject();
  p.belt.compensation.method = ft::compensation::Method::kNone;
  p.name = "Start";
  return p;
}

ft::belt::BeltParams truth() {
  ft::belt::BeltParams b = startProject().belt.drive;
  b.J_M *= 1.3;
  b.J_L *= 0.8;
  b.K_L *= 1.3;
  b.D_L *= 0.8;
  return b;
}

// Writes a log late by `offset` samples. Units: time in ms, positions in degrees (or rad with
// odd names and the input column when `odd`).
void writeLog(const std::filesystem::path& file, bool odd, int offset = 2, int rows = -1) {
  const auto proj = startProject();
  const auto r = ft::trajectory::planTrajectory(proj.belt.motion);
  const Eigen::VectorXd& u = r->pos;
  const double T = r->T;
  auto sim = ft::simulation::simulateNumeric(*ft::belt::makeBeltModel(truth()), u, T);
  std::ofstream out(file);
  const double deg = 180.0 / std::numbers::pi;
  out << (odd ? "zeit [s],ref [rad],pos1 [rad],pos2 [rad]\n"
              : "time [ms],motor [deg],load [deg]\n");
  const Eigen::Index n = rows > 0 ? rows : u.size();
  char line[200];
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index k = i - offset;
    const double m = k < 0 ? 0.0 : sim->motor_pos[k], l = k < 0 ? 0.0 : sim->load_pos[k];
    const double ui = k < 0 ? 0.0 : u[k];
    if (odd) {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", static_cast<double>(i) * T, ui,
                    m, l);
    } else {
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", static_cast<double>(i) * T * 1e3,
                    m * deg, l * deg);
    }
    out << line;
  }
}

std::string writeProject(const TempDir& dir) {
  const std::string path = (dir / "start.json").string();
  EXPECT_TRUE(ft::io::saveProject(startProject(), path).has_value());
  return path;
}

double identified(const json& j, const std::string& name) {
  for (const auto& p : j["parameters"]) {
    if (p["name"] == name) return p["identified"].get<double>();
  }
  ADD_FAILURE() << "no parameter " << name;
  return 0.0;
}

TEST(CliIdentify, HeadersWithUnitsJsonAndOut) {
  TempDir dir;
  const std::string project = writeProject(dir);
  writeLog(dir / "log.csv", false);
  const std::string out = (dir / "identified.json").string();
  auto r =
      runCli("identify " + project + " " + (dir / "log.csv").string() + " --json --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["input"], "project");
  EXPECT_EQ(j["converged"], true);
  const auto t = truth();
  EXPECT_NEAR(identified(j, "J_M"), t.J_M, 1e-5 * t.J_M);
  EXPECT_NEAR(identified(j, "J_L"), t.J_L, 1e-5 * t.J_L);
  EXPECT_NEAR(identified(j, "K_L"), t.K_L, 1e-5 * t.K_L);
  EXPECT_NEAR(identified(j, "D_L"), t.D_L, 1e-5 * t.D_L);
  EXPECT_NEAR(j["offset"]["samples"].get<double>(), 2.0, 1e-4);
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_LT(j["channels"][0]["rms"].get<double>(), 1e-8);
  for (const char* key : {"condition_number", "sigma", "iterations", "evaluations", "correlation",
                          "drive", "warnings", "stop_reason"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["parameters"][0]["ci95"].size(), 2u);
  EXPECT_EQ(j["correlation"]["names"].size(), 5u);  // four parameters and the offset
  auto p = ft::io::loadProject(out);
  ASSERT_TRUE(p.has_value()) << p.error().message;
  EXPECT_EQ(p->name, "Start (identified)");
  EXPECT_NE(p->notes.find("log.csv"), std::string::npos) << p->notes;
  EXPECT_NEAR(p->belt.drive.K_L, t.K_L, 1e-5 * t.K_L);
  EXPECT_EQ(p->belt.drive.Kp, startProject().belt.drive.Kp);  // not free: untouched
}

TEST(CliIdentify, MapWithInputColumnAndTable) {
  TempDir dir;
  const std::string project = writeProject(dir);
  writeLog(dir / "odd.csv", true);
  auto r = runCli("identify " + project + " " + (dir / "odd.csv").string() +
                  " --map time=zeit,input=ref,motor=pos1,load=pos2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("input: the log's input column"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("K_L"), std::string::npos);
  EXPECT_NE(r.out.find("N·m/rad"), std::string::npos);
  EXPECT_NE(r.out.find("±95 %"), std::string::npos);
  // Columns by number, the load channel only, three free parameters.
  auto j = runCli("identify " + project + " " + (dir / "odd.csv").string() +
                  " --map time=zeit,input=#2,load=#4 --json --free J_M,J_L,K_L");
  ASSERT_EQ(j.status, 0) << j.err;
  const json js = json::parse(j.out);
  EXPECT_EQ(js["input"], "log");
  EXPECT_EQ(js["channels"].size(), 1u);
  EXPECT_EQ(js["parameters"].size(), 3u);
}

// A log imported into the experiment log (`log import`) and fitted from there: the project is
// the one stored with the run, the input its taught data.
TEST(CliIdentify, AMeasurementOfTheExperimentLog) {
  TempDir dir;
  const std::string project = writeProject(dir);
  writeLog(dir / "log.csv", false);
  const std::string db = "'" + (dir / "log.sqlite").string() + "'";
  auto add = runCli("log --db " + db + " add " + project);
  ASSERT_EQ(add.status, 0) << add.err;
  const auto run_id = json::parse(add.out)["id"].get<std::int64_t>();
  auto imp = runCli("log --db " + db + " import " + std::to_string(run_id) + " " +
                    (dir / "log.csv").string());
  ASSERT_EQ(imp.status, 0) << imp.err;
  const auto m = json::parse(imp.out)["measurement_id"].get<std::int64_t>();
  auto r = runCli("identify --measurement " + std::to_string(m) + " --db " + db + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["input"], "project");
  const auto t = truth();
  EXPECT_NEAR(identified(j, "K_L"), t.K_L, 1e-5 * t.K_L);
  EXPECT_NEAR(identified(j, "J_M"), t.J_M, 1e-5 * t.J_M);
  EXPECT_NEAR(j["offset"]["samples"].get<double>(), 2.0, 1e-4);
  // With a project file, that project is the start; a log file as well is an error.
  auto with_project =
      runCli("identify " + project + " --measurement " + std::to_string(m) + " --db " + db);
  EXPECT_EQ(with_project.status, 0) << with_project.err;
  auto both = runCli("identify " + project + " " + (dir / "log.csv").string() + " --measurement " +
                     std::to_string(m) + " --db " + db);
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("either a log file or a stored measurement"), std::string::npos)
      << both.err;
  auto missing = runCli("identify --measurement 999 --db " + db);
  EXPECT_EQ(missing.status, 2) << missing.err;
  auto no_db = runCli("identify --measurement 1 --db '" + (dir / "none.sqlite").string() + "'");
  EXPECT_EQ(no_db.status, 2) << no_db.err;
}

TEST(CliIdentify, ExitCodes) {
  TempDir dir;
  const std::string project = writeProject(dir);
  writeLog(dir / "log.csv", false);
  writeLog(dir / "short.csv", false, 2, 40);
  const std::string log = (dir / "log.csv").string();
  auto bad_free = runCli("identify " + project + " " + log + " --free J_M,foo");
  EXPECT_EQ(bad_free.status, 2);
  EXPECT_NE(bad_free.err.find("unknown belt parameter \"foo\""), std::string::npos) << bad_free.err;
  auto short_log = runCli("identify " + project + " " + (dir / "short.csv").string());
  EXPECT_EQ(short_log.status, 2);
  EXPECT_NE(short_log.err.find("too short"), std::string::npos) << short_log.err;
  auto bad_map = runCli("identify " + project + " " + log + " --map time=nope");
  EXPECT_EQ(bad_map.status, 2);
  EXPECT_NE(bad_map.err.find("no column \"nope\""), std::string::npos) << bad_map.err;
  auto missing = runCli("identify " + project + " " + (dir / "missing.csv").string());
  EXPECT_EQ(missing.status, 2);
  // J_M, J_L, K_L, D_L and Kv scaled together give the same motion: the fit fails (exit 1).
  auto unident = runCli("identify " + project + " " + log + " --free J_M,J_L,K_L,D_L,Kv");
  EXPECT_EQ(unident.status, 1) << unident.err;
  EXPECT_NE(unident.err.find("not identifiable"), std::string::npos) << unident.err;
}

}  // namespace
