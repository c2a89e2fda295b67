// Runs `flexteach-cli log …` as a user would, each test on a database of its own (--db in a
// TempDir): belt and arm runs stored and read back bit for bit, a measured CSV (decimal comma,
// ms and degrees) imported and compared with the run, the maintenance commands, and bad input
// (exit 2, a message naming what is wrong, nothing stored).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flexteach/io/project.hpp"
#include "support/cli_runner.hpp"
#include "support/csv_columns.hpp"
#include "support/twincat_scope_writer.hpp"

namespace {

using flexteach::test::CliResult;
using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;
using nlohmann::json;

using flexteach::test::readCsvColumns;

struct Log {
  TempDir tmp;
  std::string db = (tmp / "data" / "experiments.sqlite").string();
  CliResult run(const std::string& args) const { return runCli("log --db '" + db + "' " + args); }
  json ok(const std::string& args) const {
    CliResult r = run(args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return r.status == 0 ? json::parse(r.out) : json();
  }
  std::int64_t add(const std::string& project) const {
    const json j = ok("add " + example(project));
    return j.is_object() ? j["id"].get<std::int64_t>() : 0;
  }
};

std::vector<std::string> seriesNames(const json& show) {
  std::vector<std::string> names;
  for (const auto& s : show["series"]) names.push_back(s["name"].get<std::string>());
  return names;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// One project, one hash: `export` writes and `log add` stores io::projectHash of the project
// file as parsed — the hash the GUI's run, Save Run, export and report carry
// (tests/ui/project_hash_test.cpp).
TEST(CliLog, ExportAndLogAddCarryTheProjectHashOfTheFile) {
  Log log;
  for (const char* name : {"paper-belt.json", "soft-belt-excitation.json", "paper-arm.json"}) {
    SCOPED_TRACE(name);
    std::ifstream in(example(name));
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    auto project = flexteach::io::parseProject(text);
    ASSERT_TRUE(project) << project.error().message;
    const std::string want = flexteach::io::projectHash(*project);
    const auto out = log.tmp / (std::string(name) + ".out.json");
    CliResult r = runCli("export " + example(name) + " --format json --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream file(out);
    const json exported = json::parse(file, nullptr, false);
    ASSERT_FALSE(exported.is_discarded());
    EXPECT_EQ(exported["metadata"]["project_hash"], want);
    const std::int64_t id = log.add(name);
    const json shown = log.ok("show " + std::to_string(id));
    EXPECT_EQ(shown["project_hash"], want) << shown.dump().substr(0, 400);
  }
}

TEST(CliLog, BeltAndArmRunsAreStoredAndReadBackBitForBit) {
  const Log log;
  const std::int64_t belt = log.add("paper-belt.json");
  const std::int64_t arm = log.add("paper-arm.json");
  ASSERT_GT(belt, 0);
  ASSERT_GT(arm, belt);

  const json list = log.ok("list --json");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["id"], arm);  // newest first
  EXPECT_EQ(list[0]["kind"], "arm");
  EXPECT_EQ(list[1]["kind"], "belt");
  EXPECT_EQ(log.ok("list --kind arm").size(), 1u);

  const json b = log.ok("show " + std::to_string(belt));
  EXPECT_EQ(b["kind"], "belt");
  EXPECT_TRUE(contains(seriesNames(b), "comp_load_pos"));
  EXPECT_EQ(b["series"].size(), 22u);
  EXPECT_EQ(b["metrics"]["spikes"].size(), 2u);
  EXPECT_EQ(b["measurements"].size(), 0u);
  const json a = log.ok("show " + std::to_string(arm));
  EXPECT_EQ(a["kind"], "arm");
  const auto arm_names = seriesNames(a);
  for (const char* n : {"tip_target", "tip_forward", "tip_rigid", "hub", "hub_vel", "hub_acc",
                        "motor", "hub_error_estimate"}) {
    EXPECT_TRUE(contains(arm_names, n)) << n;
  }
  EXPECT_TRUE(a["metrics"].contains("natural_frequencies_hz"));
  EXPECT_DOUBLE_EQ(a["parameters"]["gear_ratio"].get<double>(), 5.0);

  // The stored series equal what `flexteach-cli belt` / `arm` write, value for value.
  const auto belt_csv = log.tmp / "belt.csv", arm_csv = log.tmp / "arm.csv";
  ASSERT_EQ(runCli("belt " + example("paper-belt.json") + " --csv " + belt_csv.string()).status, 0);
  ASSERT_EQ(runCli("arm " + example("paper-arm.json") + " --csv " + arm_csv.string()).status, 0);
  const auto s1 = log.tmp / "s1.csv", s2 = log.tmp / "s2.csv";
  const json j1 = log.ok("series " + std::to_string(belt) + " comp_load_pos --csv " + s1.string());
  log.ok("series " + std::to_string(arm) + " hub --csv " + s2.string());
  const auto direct_belt = readCsvColumns(belt_csv), stored_belt = readCsvColumns(s1);
  ASSERT_EQ(stored_belt.at("comp_load_pos").size(), direct_belt.at("load_pos").size());
  EXPECT_EQ(j1["samples"].get<std::size_t>(), direct_belt.at("load_pos").size());
  EXPECT_EQ(stored_belt.at("comp_load_pos"), direct_belt.at("load_pos"));
  EXPECT_EQ(stored_belt.at("t"), direct_belt.at("t"));
  EXPECT_EQ(readCsvColumns(s2).at("hub"), readCsvColumns(arm_csv).at("hub"));
}

// The run's comp_load_pos shifted by two samples plus a bias, as a drive would log it.
void writeMeasured(const std::filesystem::path& file, const std::vector<double>& sim, double T,
                   double bias) {
  std::ofstream out(file, std::ios::binary);
  out << "Drive;XYZ-200\n\ntime [ms];load [deg]\n";
  for (std::size_t k = 0; k < sim.size(); ++k) {
    const double value = sim[k < 2 ? 0 : k - 2] + bias;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g;%.17g", static_cast<double>(k) * T * 1e3,
                  value * 180.0 / std::numbers::pi);
    std::string row(buf);
    for (char& c : row) c = c == '.' ? ',' : c;
    out << row << "\n";
  }
}

TEST(CliLog, ImportedMeasurementIsComparedWithTheRun) {
  const Log log;
  const std::int64_t id = log.add("paper-belt.json");
  const std::string sid = std::to_string(id);
  const auto s = log.tmp / "sim.csv";
  log.ok("series " + sid + " comp_load_pos --csv " + s.string());
  const std::vector<double> sim = readCsvColumns(s).at("comp_load_pos");
  const double T = 0.00025, bias = 1e-6;
  const auto measured = log.tmp / "measured.csv";
  writeMeasured(measured, sim, T, bias);

  const json preview = log.ok("import " + sid + " " + measured.string() + " --preview");
  EXPECT_EQ(preview["delimiter"], ";");
  EXPECT_TRUE(preview["decimal_comma"].get<bool>());
  const json imp =
      log.ok("import " + sid + " " + measured.string() + " --map 'time=time,load=load'");
  ASSERT_TRUE(imp.is_object());
  const auto mid = imp["measurement_id"].get<std::int64_t>();
  EXPECT_EQ(imp["rows"].get<std::size_t>(), sim.size());
  EXPECT_DOUBLE_EQ(imp["channel_map"]["channels"]["load_pos"]["scale"].get<double>(),
                   std::numbers::pi / 180.0);
  EXPECT_EQ(log.ok("show " + sid)["measurements"].size(), 1u);

  // Default: the latest measurement. Two samples late, biased by 1e-6 rad.
  const json c = log.ok("compare " + sid + " --json");
  ASSERT_TRUE(c.is_object());
  EXPECT_EQ(c["measurement_id"], mid);
  ASSERT_EQ(c["channels"].size(), 1u);
  const json& ch = c["channels"][0];
  EXPECT_EQ(ch["channel"], "load_pos");
  EXPECT_EQ(ch["simulated"], "comp_load_pos");
  EXPECT_NEAR(ch["offset_s"].get<double>(), 2 * T, 1e-6 * T);
  EXPECT_NEAR(ch["offset_samples"].get<double>(), 2.0, 1e-6);
  EXPECT_FALSE(ch["offset_at_limit"].get<bool>());
  EXPECT_NEAR(ch["aligned"]["mean"].get<double>(), bias, 1e-9);
  EXPECT_NEAR(ch["aligned"]["rms"].get<double>(), bias, 1e-9);
  EXPECT_NEAR(ch["aligned"]["max"].get<double>(), bias, 1e-9);
  EXPECT_EQ(ch["aligned"]["samples"].get<std::size_t>(), sim.size() - 2);
  // Not aligned the error is about v_max·2T = 24 rad/s · 0.5 ms.
  EXPECT_GT(ch["unaligned"]["max"].get<double>(), 0.5 * 24.0 * 2 * T);
  EXPECT_NEAR(ch["peak_velocity"]["measured"]["value"].get<double>(),
              ch["peak_velocity"]["simulated"]["value"].get<double>(), 1e-9);
  ASSERT_TRUE(ch["spike"].is_object());
  EXPECT_EQ(ch["spikes"].size(), 2u);  // the paper's two switch clusters
  // The bound of the search is honoured and reported.
  const json lim =
      log.ok("compare " + sid + " --measurement " + std::to_string(mid) + " --max-offset 0.0001");
  EXPECT_TRUE(lim["channels"][0]["offset_at_limit"].get<bool>());
  EXPECT_LE(std::abs(lim["channels"][0]["offset_s"].get<double>()), 0.0001);
}

// A TwinCAT Scope export with the motor at 0.2 ms and the load at 1 ms (shared time columns,
// decimal comma): refused naming both time columns, imported with --resample.
TEST(CliLog, TwinCatScopeOfTwoTimeBasesIsImportedWithResample) {
  const Log log;
  const std::string sid = std::to_string(log.add("paper-belt.json"));
  flexteach::test::ScopeGenChannel motor{
      "Achse 1.Position", "° (Degree)", 0.2, 500,
      [](std::size_t k) { return 0.01 * static_cast<double>(k); }};
  flexteach::test::ScopeGenChannel load{"Last Position", "rad (Radiant)", 1.0, 100,
                                        [](std::size_t k) { return 0.5 * static_cast<double>(k); }};
  flexteach::test::ScopeGenOptions o;
  o.shared_time = true;
  o.decimal_comma = true;
  o.eof = true;
  const auto file = log.tmp / "scope.csv";
  std::ofstream(file, std::ios::binary) << flexteach::test::writeScopeCsv({motor, load}, o);

  const json preview = log.ok("import " + sid + " " + file.string() + " --preview");
  ASSERT_TRUE(preview.is_object());
  EXPECT_EQ(preview["format"], "twincat-scope");
  ASSERT_EQ(preview["columns"].size(), 4u);
  EXPECT_EQ(preview["columns"][1]["name"], "Achse 1.Position");
  EXPECT_DOUBLE_EQ(preview["columns"][1]["sample_time_s"].get<double>(), 0.0002);
  EXPECT_EQ(preview["columns"][3]["time_column"], "Last Position time");
  EXPECT_EQ(preview["columns"][3]["samples"], 100);
  EXPECT_EQ(preview["map"]["time"], "#1");  // the motor's time column
  EXPECT_NE(preview["map_error"].get<std::string>().find("\"Last Position time\" (1 ms)"),
            std::string::npos)
      << preview["map_error"];

  const std::string map =
      " --map 'time=Last Position time,motor=Achse 1.Position,load=Last "
      "Position'";
  CliResult refused = log.run("import " + sid + " " + file.string() + map);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("\"Achse 1.Position time\" (0.2 ms)"), std::string::npos)
      << refused.err;
  const json imp = log.ok("import " + sid + " " + file.string() + map + " --resample");
  ASSERT_TRUE(imp.is_object());
  EXPECT_EQ(imp["rows"].get<std::size_t>(), 100u);  // the measurement's, on the 1 ms base
  EXPECT_EQ(imp["channel_map"]["rows"], 100);
  EXPECT_EQ(imp["channel_map"]["channels"]["motor_pos"]["resampled_from"], "Achse 1.Position time");
}

TEST(CliLog, CheckBackupAndTrash) {
  const Log log;
  const std::int64_t a = log.add("paper-belt.json");
  const std::int64_t b = log.add("paper-arm.json");
  const json check = log.ok("check");
  EXPECT_TRUE(check["ok"].get<bool>());
  EXPECT_EQ(check["series_checked"].get<int>(), 22 + 8);

  // The backup opens as a log with the same runs and series.
  const auto copy = log.tmp / "backup" / "copy.sqlite";
  std::filesystem::create_directories(copy.parent_path());
  log.ok("backup " + copy.string());
  const json from_copy = json::parse(runCli("log --db " + copy.string() + " list").out);
  EXPECT_EQ(from_copy, log.ok("list"));
  CliResult check_copy = runCli("log --db " + copy.string() + " check");
  EXPECT_EQ(check_copy.status, 0) << check_copy.err;
  EXPECT_EQ(json::parse(runCli("log --db " + copy.string() + " show " + std::to_string(a)).out),
            log.ok("show " + std::to_string(a)));

  log.ok("trash " + std::to_string(a));
  json list = log.ok("list");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], b);
  EXPECT_EQ(log.ok("list --trash").size(), 1u);
  log.ok("restore " + std::to_string(a));
  EXPECT_EQ(log.ok("list").size(), 2u);
  log.ok("trash " + std::to_string(a));
  EXPECT_EQ(log.ok("empty-trash")["deleted"].get<int>(), 1);
  EXPECT_EQ(log.ok("list --trash").size(), 0u);
  list = log.ok("list");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], b);
  EXPECT_NE(log.run("show " + std::to_string(a)).status, 0);
  EXPECT_TRUE(log.ok("check")["ok"].get<bool>());
}

TEST(CliLog, BadInputExitsTwoAndStoresNothing) {
  const Log log;
  const std::int64_t id = log.add("paper-belt.json");
  const std::string sid = std::to_string(id);
  auto bad = [&](const std::string& args, const std::string& message) {
    CliResult r = log.run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << args;
  };

  // A database where none can be created: its folder would be inside a regular file, or (when
  // not root, who may write anywhere) inside a folder without write permission.
  {
    const auto file = log.tmp / "not-a-folder";
    std::ofstream(file) << "x";
    CliResult r = runCli("log --db '" + (file / "log.sqlite").string() + "' add " +
                         example("paper-belt.json"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("not-a-folder"), std::string::npos) << r.err;
    if (::geteuid() != 0) {
      const auto locked = log.tmp / "locked";
      std::filesystem::create_directories(locked);
      std::filesystem::permissions(
          locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
      CliResult p = runCli("log --db '" + (locked / "sub" / "log.sqlite").string() + "' list");
      EXPECT_EQ(p.status, 2) << p.err;
      EXPECT_NE(p.err.find("locked"), std::string::npos) << p.err;
      std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
    }
  }
  // Unknown run ids.
  bad("show 999", "999");
  bad("series 999 comp_load_pos --csv " + (log.tmp / "x.csv").string(), "999");
  bad("compare 999", "999");
  bad("trash 999", "999");
  const auto good = log.tmp / "good.csv";
  std::ofstream(good) << "t [s],load [rad]\n0,0\n0.001,1\n0.002,2\n";
  bad("import 999 " + good.string(), "999");
  // A malformed CSV: the message names the file, line and column.
  const auto ragged = log.tmp / "ragged.csv";
  std::ofstream(ragged) << "time [ms];load [deg]\n0;1\n0,25;2;3\n0,5;4\n";
  bad("import " + sid + " " + ragged.string(), "ragged.csv: line 3, column 8: 3 fields");
  // An unknown series, an unknown column, no measurement to compare.
  bad("series " + sid + " no_such_series --csv " + (log.tmp / "y.csv").string(), "no_such_series");
  EXPECT_FALSE(std::filesystem::exists(log.tmp / "y.csv"));
  bad("import " + sid + " " + good.string() + " --map time=t,load=nope", "no column \"nope\"");
  bad("compare " + sid, "has no measurements");
  bad("compare " + sid + " --max-offset -1", "compare.max_offset_s");
  bad("add " + (log.tmp / "missing.json").string(), "missing.json");

  // Nothing was stored by any of these.
  const json list = log.ok("list");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["measurements"], 0);
  EXPECT_EQ(log.ok("list --trash").size(), 0u);
  // A measurement of another run is refused by compare.
  const std::int64_t other = log.add("paper-belt.json");
  const json m = log.ok("import " + std::to_string(other) + " " + good.string());
  bad("compare " + sid + " --measurement " + std::to_string(m["measurement_id"].get<int>()),
      "belongs to run " + std::to_string(other));
}

}  // namespace
