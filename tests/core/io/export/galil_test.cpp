// Galil contour mode: program structure, DT, per-segment limit and exact sums of the increments.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <regex>
#include <sstream>

#include "export_test_util.hpp"
#include "flexteach/io/export/formats.hpp"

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

TEST(GalilExport, ProgramStructure) {
  const ExportData d = test::paperObjective();
  auto r = GalilExporter().render(d, galil(10000.0, 125.0));  // DT 1 = 2 × 125 µs = T
  ASSERT_TRUE(r) << r.error().message;
  const ParsedProgram p = parse(r->text);
  ASSERT_GE(p.code.size(), 8u);
  EXPECT_EQ(p.code[0], "#CONTOUR");
  EXPECT_EQ(p.code[1], "CM A");
  EXPECT_EQ(p.code[2], "DT 1");
  const std::vector<std::string> tail(p.code.end() - 4, p.code.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"CD 0=0", "#WAIT", "JP #WAIT,_CM<>511", "EN"}));
  EXPECT_EQ(p.increments.size(), static_cast<std::size_t>(d.signal.values.size() - 1));
  EXPECT_FALSE(r->summary.warnings.size());
  EXPECT_EQ(r->summary.details["dt"], 1);
  const double scale = 10000.0 / (2.0 * std::numbers::pi);
  const std::int64_t total = std::llround(6.28 * scale);
  EXPECT_EQ(std::accumulate(p.increments.begin(), p.increments.end(), std::int64_t{0}), total);
  EXPECT_EQ(*r->summary.final_count, total);
  EXPECT_EQ(test::metaValue(r->text, "final_count", "'"),
            std::to_string(total) + " (sum of all CD increments)");
}

TEST(GalilExport, OtherAxisAndResampledSegments) {
  const ExportData d = test::paperObjective();
  ExportParams p = galil(4096.0, 1000.0);  // TM 1 ms: T = 0.25 ms is resampled to DT 1 = 2 ms
  p.galil.axis = 'C';
  auto r = GalilExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const ParsedProgram prog = parse(r->text, ",,");
  EXPECT_EQ(prog.dt, 1);
  EXPECT_EQ(prog.code[1], "CM C");
  EXPECT_EQ(prog.code[prog.code.size() - 4], "CD ,,0=0");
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
  std::uniform_real_distribution<double> cpr(100.0, 1e6), gear(0.1, 50.0), step(1e-4, 1e-2);
  for (int trial = 0; trial < 40; ++trial) {
    const ExportData d =
        test::randomSignal(rng, 50 + static_cast<Eigen::Index>(rng() % 2000), 0.001, step(rng));
    ExportParams p = galil(cpr(rng), 500.0);  // DT 1 = 1 ms = T
    p.gear_ratio = gear(rng);
    p.invert = (trial % 2) == 1;
    p.galil.max_increment = 2147483647;
    auto r = GalilExporter().render(d, p);
    ASSERT_TRUE(r) << r.error().message;
    const ParsedProgram prog = parse(r->text);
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
