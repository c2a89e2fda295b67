// Runs `flexteach-cli excite` and `frf` as a user would: the example's excitation report, bad
// input, the export in csv and cia402, and the measuring loop — excite --save, a scope-like CSV
// of the simulated motor and load written here (noise-free with %.17g, or with noise), `log
// import`, `frf --measurement ID` — against lti::discreteResponse of the ZOH model.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "support/cli_runner.hpp"
#include "support/csv_columns.hpp"

namespace {

using flexteach::test::example;
using flexteach::test::runCli;
using flexteach::test::TempDir;
using nlohmann::json;
namespace ft = flexteach;
namespace fs = std::filesystem;

const std::string kExample = example("soft-belt-excitation.json");

using flexteach::test::readCsvColumns;

json ok(const std::string& args) {
  auto r = runCli(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

TEST(CliExcite, ExampleReportWithinTheMotorLimits) {
  const json j = ok("excite " + kExample);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["kind"], "multisine");
  EXPECT_EQ(j["band"]["f_low_hz"], 5.0);
  EXPECT_EQ(j["band"]["f_high_hz"], 120.0);
  EXPECT_EQ(j["samples"], 4 * 8192);
  EXPECT_EQ(j["periods"], 4);
  EXPECT_GT(j["lines"].get<int>(), 200);
  EXPECT_GT(j["amplitude"].get<double>(), 0.0);
  EXPECT_GT(j["crest_factor"].get<double>(), 1.0);
  ASSERT_TRUE(j["binding_limit"].is_string());
  for (const auto& [name, p] : j["peaks"].items()) {
    if (p["limit"].is_null()) continue;
    EXPECT_LE(p["ratio"].get<double>(), 0.9 + 1e-9) << name;
  }
  EXPECT_TRUE(j["warnings"].empty());
}

TEST(CliExcite, BadInputExitsTwoNamingTheField) {
  auto nyq = runCli("excite " + kExample + " --band 10,2500");
  EXPECT_EQ(nyq.status, 2);
  EXPECT_NE(nyq.err.find("excitation.f_high_hz"), std::string::npos) << nyq.err;
  auto kind = runCli("excite " + kExample + " --kind sine");
  EXPECT_EQ(kind.status, 2);
  EXPECT_NE(kind.err.find("--kind"), std::string::npos) << kind.err;
  auto band = runCli("excite " + kExample + " --band 10");
  EXPECT_EQ(band.status, 2);
  auto dur = runCli("excite " + kExample + " --kind chirp --band 2,100 --duration 0.2");
  EXPECT_EQ(dur.status, 2);
  EXPECT_NE(dur.err.find("excitation.duration_s"), std::string::npos) << dur.err;
  auto out = runCli("excite " + kExample + " --export csv");
  EXPECT_EQ(out.status, 2);
  auto arm = runCli("excite " + example("paper-arm.json"));
  EXPECT_EQ(arm.status, 2);
}

TEST(CliExcite, ExportsTheSignalInCsvAndCia402) {
  const TempDir tmp;
  const fs::path sim = tmp / "sim.csv", csv = tmp / "u.csv", cia = tmp / "u.cia402";
  const json a =
      ok("excite " + kExample + " --csv " + sim.string() + " --export csv --out " + csv.string());
  ASSERT_TRUE(a.is_object());
  EXPECT_EQ(a["export"]["format"], "csv");
  EXPECT_EQ(a["export"]["samples"], 4 * 8192);
  const auto u = readCsvColumns(sim).at("u");
  const auto exported = readCsvColumns(csv);
  ASSERT_FALSE(exported.empty());
  bool found = false;
  for (const auto& [name, values] : exported) found = found || values == u;
  EXPECT_TRUE(found) << "the exported csv has no column equal to u";
  const json b = ok("excite " + kExample + " --export cia402 --unit counts --counts-per-rev " +
                    "131072 --cia-exponent -5 --out " + cia.string());
  ASSERT_TRUE(b.is_object());
  EXPECT_EQ(b["export"]["format"], "cia402");
  EXPECT_EQ(b["export"]["samples"], 4 * 8192);
  EXPECT_GT(fs::file_size(cia), 1000u);
}

// The scope's log: t, motor, load (rad) from the simulated preview, late by `late` samples.
void writeScope(const fs::path& file, const std::map<std::string, std::vector<double>>& sim,
                int late, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::ofstream out(file);
  out << "time [s],motor [rad],load [rad]\n";
  const auto& t = sim.at("t");
  const auto& m = sim.at("sim_motor_pos");
  const auto& l = sim.at("sim_load_pos");
  char line[160];
  for (std::size_t k = static_cast<std::size_t>(late); k < t.size(); ++k) {
    const double dm = noise > 0 ? n(rng) : 0.0, dl = noise > 0 ? n(rng) : 0.0;
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", t[k], m[k] + dm, l[k] + dl);
    out << line;
  }
}

struct Model {
  ft::lti::DiscreteSystem zoh;
  std::array<std::complex<double>, 3> at(double f) const {
    const auto g = ft::lti::discreteResponse(zoh, 2 * std::numbers::pi * f).value();
    return {g[0], g[2], g[2] / g[0]};
  }
};

Model model() {
  const auto p = ft::io::loadProject(kExample).value();
  const auto m = ft::belt::makeBeltModel(p.belt.drive).value();
  return {ft::lti::discretize(m.physical, p.belt.motion.T, ft::lti::Hold::kZoh).value()};
}

std::complex<double> lineH(const json& line) {
  return std::polar(line["magnitude"].get<double>(),
                    line["phase_deg"].get<double>() * std::numbers::pi / 180.0);
}

TEST(CliExcite, SaveImportFrfGivesTheZohModel) {
  const TempDir tmp;
  const std::string db = (tmp / "log.sqlite").string();
  const fs::path sim = tmp / "sim.csv";
  // 16 periods: 15 averages after the discarded one, so that the noise band estimated from the
  // data (its coherence) is itself accurate enough to test against (with 3 averages its
  // per-line estimate has 4 degrees of freedom, and |δH|/ε̂ has heavy tails).
  const json e =
      ok("excite " + kExample + " --periods 16 --save --db '" + db + "' --csv " + sim.string());
  ASSERT_TRUE(e.is_object());
  const std::string run = e["log"]["id"].dump();
  const auto series = readCsvColumns(sim);
  const Model g = model();
  for (const bool noisy : {false, true}) {
    SCOPED_TRACE(noisy ? "noisy" : "noise-free");
    const fs::path scope = tmp / (noisy ? "noisy.csv" : "clean.csv");
    writeScope(scope, series, noisy ? 3 : 0, noisy ? 2e-6 : 0.0, 11);
    const json imp = ok("log --db '" + db + "' import " + run + " " + scope.string() +
                        " --map 'time=time,motor=motor,load=load'");
    ASSERT_TRUE(imp.is_object());
    const std::string mid = imp["measurement_id"].dump();
    const fs::path table = tmp / (noisy ? "frf-noisy.csv" : "frf.csv");
    const json f = ok("frf --db '" + db + "' --measurement " + mid + " --csv " + table.string());
    ASSERT_TRUE(f.is_object());
    EXPECT_EQ(f["method"], "periodic");
    EXPECT_EQ(f["settings"]["averages"], 15);
    EXPECT_NE(f["accuracy"].get<std::string>().find("Bendat"), std::string::npos);
    ASSERT_EQ(f["channels"].size(), 3u);
    int lines = 0, outside3 = 0;
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const json& ch = f["channels"][c];
      EXPECT_EQ(ch["name"], (std::array<const char*, 3>{"motor", "load", "ratio"}[c]));
      for (const json& line : ch["lines"]) {
        const auto want = g.at(line["f_Hz"].get<double>())[c];
        const double err = std::abs(lineH(line) - want) / std::abs(want);
        worst = std::max(worst, err);
        ++lines;
        if (noisy) {
          const double band = line["noise_band"].get<double>();
          outside3 += err > 3 * band ? 1 : 0;
          EXPECT_LT(err, 6 * band) << line.dump();
          EXPECT_TRUE(line["std"].is_number());
        }
      }
    }
    EXPECT_GT(lines, 600);
    if (!noisy) {
      EXPECT_LT(worst, 1e-6);
    } else {
      // Rayleigh with the true ε: 1.1 % beyond 3ε; with ε estimated from 15 averages, a few %
      // (2–4 % over four seeds of a scope-like 2 µrad noise, at most 4.9 ε).
      EXPECT_LT(outside3, lines * 6 / 100);
    }
    const auto csv = readCsvColumns(table);
    EXPECT_EQ(csv.at("f_Hz").size(), f["channels"][0]["lines"].size());
    EXPECT_EQ(csv.count("ratio_coherence"), 1u);
  }
  // Welch on request; wrong options are bad input.
  const json w = ok("frf --db '" + db + "' --measurement 1 --method welch --window hamming");
  EXPECT_EQ(w["settings"]["window"], "hamming");
  EXPECT_EQ(runCli("frf --db '" + db + "' --measurement 1 --overlap 1").status, 2);
  EXPECT_EQ(runCli("frf --db '" + db + "' --measurement 1 --window kaiser").status, 2);
  EXPECT_EQ(runCli("frf --db '" + db + "' --measurement 99").status, 2);
  EXPECT_EQ(runCli("frf --db '" + (tmp / "none.sqlite").string() + "' --measurement 1").status, 2);
}

double fitted_K_L(const json& f) {
  for (const json& p : f["fit"]["parameters"]) {
    if (p["name"] == "K_L") return p["value"].get<double>();
  }
  return 0.0;
}

// The loop to the fitted model: the "real" axis is 20 % stiffer and 10 % lighter on the load
// side than the project; its simulated response (with noise) is imported onto the saved
// excitation run, and `fit-frf` starts from the project's drive and finds the real one.
TEST(CliFitFrf, FitsTheDriveThatMadeTheMeasurement) {
  const TempDir tmp;
  const std::string db = (tmp / "log.sqlite").string();
  const fs::path sim = tmp / "sim.csv";
  const json e =
      ok("excite " + kExample + " --periods 4 --save --db '" + db + "' --csv " + sim.string());
  ASSERT_TRUE(e.is_object());
  auto series = readCsvColumns(sim);
  const auto project = ft::io::loadProject(kExample).value();
  ft::belt::BeltParams truth = project.belt.drive;
  truth.K_L *= 1.2;
  truth.J_L *= 0.9;
  const auto real = ft::belt::makeBeltModel(truth).value();
  const auto& u = series.at("u");
  const Eigen::VectorXd uv = Eigen::Map<const Eigen::VectorXd>(u.data(), u.size());
  const auto resp = ft::simulation::simulateNumeric(real, uv, project.belt.motion.T).value();
  series["sim_motor_pos"].assign(resp.motor_pos.data(), resp.motor_pos.data() + u.size());
  series["sim_load_pos"].assign(resp.load_pos.data(), resp.load_pos.data() + u.size());
  const fs::path scope = tmp / "scope.csv";
  writeScope(scope, series, 0, 2e-6, 5);
  const json imp = ok("log --db '" + db + "' import " + e["log"]["id"].dump() + " " +
                      scope.string() + " --map 'time=time,motor=motor,load=load'");
  ASSERT_TRUE(imp.is_object());
  const std::string mid = imp["measurement_id"].dump();
#ifdef FLEXTEACH_SANITIZED
  const std::string compare;  // identifyBelt on 32k samples takes minutes under the sanitizers
#else
  const std::string compare = " --compare";
#endif
  const fs::path fitted_file = tmp / "fitted.json";
  const json f = ok("fit-frf --db '" + db + "' --measurement " + mid + " --json --out " +
                    fitted_file.string() + compare);
  ASSERT_TRUE(f.is_object());
  std::map<std::string, double> fitted;
  for (const json& p : f["fit"]["parameters"]) fitted[p["name"]] = p["value"].get<double>();
  EXPECT_NEAR(fitted.at("K_L") / truth.K_L, 1.0, 0.01);
  EXPECT_NEAR(fitted.at("J_L") / truth.J_L, 1.0, 0.01);
  EXPECT_NEAR(fitted.at("J_M") / truth.J_M, 1.0, 0.01);
  const double fa = std::sqrt(truth.K_L / truth.J_L) / (2 * std::numbers::pi);
  EXPECT_NEAR(f["fit"]["antiresonance"]["hz"]["value"].get<double>() / fa, 1.0, 0.005);
  EXPECT_NEAR(f["fit"]["resonance"]["hz"]["value"].get<double>() / real.resonance_hz, 1.0, 0.005);
  EXPECT_EQ(f["initial"]["K_L"].get<double>(), project.belt.drive.K_L);
  // The written project carries the fitted drive, and the feed-forward runs on it.
  const auto written = ft::io::loadProject(fitted_file);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(written->belt.drive.K_L, fitted_K_L(f));
  EXPECT_EQ(runCli("belt " + fitted_file.string()).status, 0);
  if (!compare.empty()) {
    ASSERT_TRUE(f.contains("comparison"));
    EXPECT_LT(f["comparison"]["max_relative_difference"].get<double>(), 0.01);
  }
  // The text table, and bad input naming the option.
  const auto text = runCli("fit-frf --db '" + db + "' --measurement " + mid);
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("anti-resonance"), std::string::npos);
  const auto bad_free = runCli("fit-frf --db '" + db + "' --measurement " + mid + " --free XY");
  EXPECT_EQ(bad_free.status, 2);
  EXPECT_NE(bad_free.err.find("--free"), std::string::npos) << bad_free.err;
  EXPECT_EQ(runCli("fit-frf --db '" + db + "' --measurement " + mid + " --channels foo").status, 2);
  EXPECT_EQ(runCli("fit-frf --db '" + db + "' --measurement " + mid + " --model x").status, 2);
  EXPECT_EQ(runCli("fit-frf --db '" + db + "' --measurement 99").status, 2);
}

}  // namespace
