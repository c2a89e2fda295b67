// Galil contour mode: program structure, DT, TM, per-segment limit, exact sums of the increments,
// and every program run through the contour-buffer simulator (galil_contour_sim.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <regex>
#include <sstream>

#include "export_test_util.hpp"
#include "flexteach/io/export/formats.hpp"
#include "galil_contour_sim.hpp"

namespace flexteach::io::exporting {
namespace {

struct ParsedProgram {
  std::vector<std::int64_t> increments;
  std::vector<std::string> code;  // non-comment lines
  int dt = -1;
};

ParsedProgram parse(const std::string& text, const std::string& commas = "") {
  ParsedProgram out;
  const std::regex cd("CD " + commas + "(-?[0-9]+)");
  for (const auto& l : test::lines(text)) {
    EXPECT_LE(l.size(), 80u) << l;
    if (l.empty() || l[0] == '\'') continue;
    out.code.push_back(l);
    if (l.rfind("DT ", 0) == 0) out.dt = std::stoi(l.substr(3));
    if (l.rfind("CD ", 0) != 0 || l.find('=') != std::string::npos) continue;
    std::stringstream ss(l);
    for (std::string cmd; std::getline(ss, cmd, ';');) {
      std::smatch m;
      EXPECT_TRUE(std::regex_match(cmd, m, cd)) << cmd;
      out.increments.push_back(std::stoll(m[1]));
    }
  }
  return out;
}

ExportParams galil(double cpr, double tm_us) {
  ExportParams p;
  p.format = Format::kGalil;
  p.unit = Unit::kCounts;
  p.counts_per_rev = cpr;
  p.galil.tm_us = tm_us;
  return p;
}

// Runs the program on a simulated controller (TM 1000 µs until the program sets it, 100 µs per
// command) and checks what the controller would do: no rejected command, no buffer overflow, no
// underrun, the increments played in order and the end reached.
test::GalilSimResult simulate(const std::string& program, const std::vector<std::int64_t>& incs,
                              double controller_tm = 1000.0) {
  test::GalilSim sim(controller_tm, 100e-6);
  test::GalilSimResult r = sim.run(program);
  EXPECT_EQ(r.error, "");
  EXPECT_LE(r.max_fill, 511u);
  EXPECT_EQ(r.dry, 0u);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.played, incs);
  return r;
}

TEST(GalilExport, ProgramStructure) {
  const ExportData d = test::paperObjective();
  auto r = GalilExporter().render(d, galil(10000.0, 125.0));  // DT 1 = 2 × 125 µs = T
  ASSERT_TRUE(r) << r.error().message;
  const ParsedProgram p = parse(r->text);
  ASSERT_GE(p.code.size(), 12u);
  EXPECT_EQ(p.code[0], "#CONTOUR");
  EXPECT_EQ(p.code[1], "TM 125");  // the TM it needs, as a command
  EXPECT_EQ(p.code[2], "CM A");
  EXPECT_EQ(p.code[3], "DT -1");  // pre-load
  const auto release = std::find(p.code.begin(), p.code.end(), "DT 1");
  ASSERT_NE(release, p.code.end());
  const std::vector<std::string> tail(p.code.end() - 8, p.code.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"JS #FEED", "CD 0=0", "#WAIT", "JP #WAIT,_CM<>511",
                                            "EN", "#FEED", "JP #FEED,_CM<128", "EN"}));
  EXPECT_EQ(p.increments.size(), static_cast<std::size_t>(d.signal.values.size() - 1));
  EXPECT_FALSE(r->summary.warnings.size());
  EXPECT_EQ(r->summary.details["dt"], 1);
  EXPECT_EQ(r->summary.details["preload"], 511);
  const double scale = 10000.0 / (2.0 * std::numbers::pi);
  const std::int64_t total = std::llround(6.28 * scale);
  EXPECT_EQ(std::accumulate(p.increments.begin(), p.increments.end(), std::int64_t{0}), total);
  EXPECT_EQ(*r->summary.final_count, total);
  EXPECT_EQ(test::metaValue(r->text, "final_count", "'"),
            std::to_string(total) + " (sum of all CD increments)");
  const auto sim = simulate(r->text, p.increments);  // a controller left at TM 1000
  EXPECT_EQ(sim.tm_during_motion, 125.0);
  EXPECT_NEAR(sim.motion_time, static_cast<double>(p.increments.size() + 1) * 250e-6, 1e-9);
}

TEST(GalilExport, LongMoveKeepsTheBufferFed) {
  // 120,000 segments of a 2 Hz sine at T = 250 µs: the program pre-loads 511 segments, then
  // feeds blocks after waiting on _CM; the simulated controller never overflows nor runs dry.
  ExportData d;
  d.signal.T = 0.00025;
  const Eigen::Index n = 120001;
  d.signal.values.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    d.signal.values[k] =
        3.0 * std::sin(2.0 * std::numbers::pi * 2.0 * static_cast<double>(k) * d.signal.T);
  }
  d.meta.signal_name = "u";
  d.meta.created = "2026-12-14T20:00:00Z";
  auto r = GalilExporter().render(d, galil(10000.0, 125.0));
  ASSERT_TRUE(r) << r.error().message;
  const ParsedProgram p = parse(r->text);
  ASSERT_EQ(p.increments.size(), 120000u);
  const auto sim = simulate(r->text, p.increments);
  EXPECT_EQ(sim.tm_during_motion, 125.0);
  EXPECT_NEAR(sim.motion_time, 120001 * 250e-6, 1e-6);
  ASSERT_EQ(r->summary.warnings.size(), 1u);  // does not fit 4000 lines of program memory
  EXPECT_EQ(r->summary.warnings[0].code, "galil_program_lines");
  // The same program with the contour's TM checked instead of set: a controller at TM 1000
  // stops with a message before any motion; one at TM 125 plays it.
  ExportParams keep = galil(10000.0, 125.0);
  keep.galil.set_tm = false;
  auto k = GalilExporter().render(d, keep);
  ASSERT_TRUE(k);
  test::GalilSim wrong(1000.0, 100e-6);
  const auto refused = wrong.run(k->text);
  EXPECT_EQ(refused.error, "");
  EXPECT_TRUE(refused.played.empty());
  ASSERT_EQ(refused.messages.size(), 1u);
  EXPECT_NE(refused.messages[0].find("needs TM 125"), std::string::npos);
  EXPECT_EQ(simulate(k->text, p.increments, 125.0).tm_during_motion, 125.0);
}

TEST(GalilExport, TheSimulatorCatchesAnUnfedBuffer) {
  // Without the waits (the old program: one run of CD lines) the buffer overflows at 512.
  std::string flat = "#CONTOUR\nCM A\nDT 1\n";
  for (int k = 0; k < 600; ++k) flat += "CD 1\n";
  flat += "CD 0=0\n#WAIT\nJP #WAIT,_CM<>511\nEN\n";
  test::GalilSim sim(1000.0, 1e-6);
  EXPECT_NE(sim.run(flat).error.find("overflow"), std::string::npos);
  // A program that pauses longer than the buffered segments last runs dry.
  const std::string slow = "#CONTOUR\nCM A\nDT 1\nCD 1;CD 1\nWT 100\nCD 1\nCD 0=0\nEN\n";
  test::GalilSim sim2(1000.0, 1e-6);
  EXPECT_GT(sim2.run(slow).dry, 0u);
  // And CD beyond ±32762 is rejected.
  test::GalilSim sim3(1000.0, 1e-6);
  EXPECT_NE(sim3.run("CM A\nDT 1\nCD 32763\n").error.find("32762"), std::string::npos);
}

TEST(GalilExport, TmIsRequiredAndLimitsAreTheDocumentedOnes) {
  const ExportData d = test::paperObjective();
  ExportParams p = galil(10000.0, 125.0);
  p.galil.tm_us.reset();
  auto r = GalilExporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("galil.tm_us"), std::string::npos) << r.error().message;
  p = galil(10000.0, 125.0);
  EXPECT_EQ(p.galil.max_increment, 32762);
  p.galil.max_increment = 32763;
  EXPECT_FALSE(GalilExporter().render(d, p));
  p.galil.max_increment = 32762;
  p.galil.block = 256;  // more than half the buffer
  EXPECT_FALSE(GalilExporter().render(d, p));
}

TEST(GalilExport, OtherAxisAndResampledSegments) {
  const ExportData d = test::paperObjective();
  ExportParams p = galil(4096.0, 1000.0);  // TM 1 ms: T = 0.25 ms is resampled to DT 1 = 2 ms
  p.galil.axis = 'C';
  auto r = GalilExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const ParsedProgram prog = parse(r->text, ",,");
  EXPECT_EQ(prog.dt, 1);
  EXPECT_EQ(prog.code[2], "CM C");
  EXPECT_EQ(prog.code[prog.code.size() - 7], "CD ,,0=0");
  simulate(r->text, prog.increments);
  ASSERT_EQ(r->summary.warnings.size(), 1u);
  EXPECT_EQ(r->summary.warnings[0].code, "galil_resampled");
  EXPECT_EQ(r->summary.resampling, "exact");
  const double scale = 4096.0 / (2.0 * std::numbers::pi);
  EXPECT_EQ(std::accumulate(prog.increments.begin(), prog.increments.end(), std::int64_t{0}),
            std::llround(6.28 * scale));
  p.cycle = 0.016;
  r = GalilExporter().render(d, p);
  ASSERT_TRUE(r);
  EXPECT_EQ(parse(r->text, ",,").dt, 4);
  p.cycle = 0.003;
  EXPECT_FALSE(GalilExporter().render(d, p));
}

TEST(GalilExport, IncrementsSumExactlyForRandomTrajectoriesAndScalings) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> cpr(100.0, 1e5), gear(0.1, 5.0), step(1e-4, 1e-2);
  for (int trial = 0; trial < 40; ++trial) {
    const ExportData d =
        test::randomSignal(rng, 50 + static_cast<Eigen::Index>(rng() % 2000), 0.001, step(rng));
    ExportParams p = galil(cpr(rng), 500.0);  // DT 1 = 1 ms = T
    p.gear_ratio = gear(rng);
    p.invert = (trial % 2) == 1;
    auto r = GalilExporter().render(d, p);
    ASSERT_TRUE(r) << r.error().message;
    const ParsedProgram prog = parse(r->text);
    if (trial % 8 == 0) simulate(r->text, prog.increments, 500.0);
    const double s = p.scale();
    const auto& x = d.signal.values;
    const std::int64_t exact = std::llround(s * x[x.size() - 1] - s * x[0]);
    ASSERT_EQ(std::accumulate(prog.increments.begin(), prog.increments.end(), std::int64_t{0}),
              exact)
        << "trial " << trial;
    ASSERT_EQ(*r->summary.final_count, exact);
    // No drift: every partial sum is within half a count of the exact relative position.
    std::int64_t partial = 0;
    for (std::size_t k = 0; k < prog.increments.size(); ++k) {
      partial += prog.increments[k];
      const auto i = static_cast<Eigen::Index>(k + 1);
      ASSERT_LE(std::abs(s * x[i] - s * x[0] - static_cast<double>(partial)), 0.5 + 1e-9);
    }
  }
}

TEST(GalilExport, PerSegmentLimitIsChecked) {
  const ExportData d = test::paperObjective();
  ExportParams p = galil(10000.0, 125.0);
  auto ok = GalilExporter().render(d, p);
  ASSERT_TRUE(ok);
  p.galil.max_increment = *ok->summary.peak_increment - 1;
  auto r = GalilExporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("per-segment limit"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("segment "), std::string::npos);
  p.galil.max_increment = *ok->summary.peak_increment;
  EXPECT_TRUE(GalilExporter().render(d, p));
  ExportParams rad;
  rad.format = Format::kGalil;
  EXPECT_FALSE(GalilExporter().render(d, rad));  // counts only
}

TEST(GalilExport, InvertNegatesEveryIncrement) {
  const ExportData d = test::paperObjective();
  ExportParams p = galil(8192.0, 125.0);
  auto a = GalilExporter().render(d, p);
  p.invert = true;
  auto b = GalilExporter().render(d, p);
  ASSERT_TRUE(a && b);
  const auto ia = parse(a->text).increments, ib = parse(b->text).increments;
  ASSERT_EQ(ia.size(), ib.size());
  for (std::size_t k = 0; k < ia.size(); ++k) ASSERT_EQ(ia[k], -ib[k]);
}

}  // namespace
}  // namespace flexteach::io::exporting
