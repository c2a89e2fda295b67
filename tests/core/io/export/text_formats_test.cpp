// Read-back of the text formats: parse the written file and compare it with the signal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>

#include "export_test_util.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/io/export/formats.hpp"

namespace flexteach::io::exporting {
namespace {

using test::csvRows;
using test::lines;
using test::metaValue;

ExportParams countsParams(Format f, double cpr = 10000.0) {
  ExportParams p;
  p.format = f;
  p.unit = Unit::kCounts;
  p.counts_per_rev = cpr;
  return p;
}

TEST(CsvExport, ReadBackGivesTheSeriesBitForBit) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  auto r = CsvExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  for (const char* key : {"format_version", "project_name", "project_hash", "signal", "unit", "T_s",
                          "samples", "flexteach_version", "created"}) {
    EXPECT_FALSE(metaValue(r->text, key).empty()) << key;
  }
  EXPECT_EQ(metaValue(r->text, "project_hash"), "0123456789abcdef");
  EXPECT_EQ(metaValue(r->text, "samples"), std::to_string(d.signal.values.size()));
  std::string header;
  const auto rows = csvRows(r->text, &header);
  EXPECT_EQ(header, "t_s,r_rad,r_vel_rad/s");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(d.signal.values.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    ASSERT_EQ(std::stod(rows[k][1]), d.signal.values[i]) << k;
    ASSERT_EQ(std::stod(rows[k][0]), static_cast<double>(k) * d.signal.T) << k;
    ASSERT_EQ(std::stod(rows[k][2]), d.signal.exact_velocity(static_cast<double>(k) * d.signal.T));
  }
  EXPECT_EQ(r->summary.samples, rows.size());
  EXPECT_EQ(r->summary.resampling, "none");
}

TEST(CsvExport, UnitsAndSignAreApplied) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.unit = Unit::kDeg;
  p.invert = true;
  auto r = CsvExporter().render(d, p);
  ASSERT_TRUE(r);
  const auto rows = csvRows(r->text);
  EXPECT_EQ(std::stod(rows.back()[1]), 6.28 * -(180.0 / std::numbers::pi));
  EXPECT_EQ(metaValue(r->text, "sign"), "-1");
  p = ExportParams{};
  p.unit = Unit::kMm;
  EXPECT_FALSE(CsvExporter().render(d, p));  // needs the pulley radius
  p.pulley_radius = 0.02;
  r = CsvExporter().render(d, p);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(std::stod(csvRows(r->text).back()[1]), 6.28 * 20.0);
  EXPECT_EQ(metaValue(r->text, "pulley_radius_m"), "0.02");
}

TEST(JsonExport, ReadBackGivesTheSeriesBitForBit) {
  const ExportData d = test::paperObjective();
  auto r = JsonExporter().render(d, countsParams(Format::kJson));
  ASSERT_TRUE(r) << r.error().message;
  const auto j = nlohmann::json::parse(r->text);
  EXPECT_EQ(j["format"], "flexteach-export");
  EXPECT_EQ(j["metadata"]["project_name"], "paper-belt");
  EXPECT_EQ(j["metadata"]["T_s"].get<double>(), 0.00025);
  const auto values = j["values"].get<std::vector<double>>();
  const auto counts = j["counts"].get<std::vector<std::int64_t>>();
  const double scale = 10000.0 / (2.0 * std::numbers::pi);
  ASSERT_EQ(values.size(), static_cast<std::size_t>(d.signal.values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    ASSERT_EQ(values[k], scale * d.signal.values[static_cast<Eigen::Index>(k)]);
    ASSERT_EQ(counts[k], std::llround(values[k]));
  }
  EXPECT_EQ(*r->summary.final_count, std::llround(6.28 * scale));
}

TEST(Cia402Export, OneInt32TargetPerCycleWithTheCycleAsMantissaAndExponent) {
  const ExportData d = test::paperObjective();
  ExportParams p = countsParams(Format::kCia402, 131072.0);
  auto r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(metaValue(r->text, "object_0x60C2_01"), "25");
  EXPECT_EQ(metaValue(r->text, "object_0x60C2_02"), "-5");
  EXPECT_EQ(metaValue(r->text, "reference"), "absolute");
  std::string header;
  const auto rows = csvRows(r->text, &header);
  EXPECT_EQ(header, "index,target_position");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(d.signal.values.size()));
  const double scale = 131072.0 / (2.0 * std::numbers::pi);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(std::stoll(rows[k][0]), static_cast<long long>(k));
    ASSERT_EQ(std::stoll(rows[k][1]),
              std::llround(scale * d.signal.values[static_cast<Eigen::Index>(k)]));
  }
  // Relative to the start, at a 1 ms cycle (exact resampling of the closed form).
  p.cia402.relative = true;
  p.cycle = 0.001;
  r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r);
  EXPECT_EQ(metaValue(r->text, "object_0x60C2_01"), "1");
  EXPECT_EQ(metaValue(r->text, "object_0x60C2_02"), "-3");
  EXPECT_EQ(metaValue(r->text, "resampling"), "exact");
  const auto rows2 = csvRows(r->text);
  EXPECT_EQ(rows2.front()[1], "0");
  EXPECT_EQ(std::stoll(rows2[100][1]), std::llround(scale * d.signal.exact_position(0.1)));
  p.cia402.exponent = -4;  // a drive that wants 0x60C2:02 = -4: 1 ms = 10 × 10^-4
  r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r);
  EXPECT_EQ(metaValue(r->text, "object_0x60C2_01"), "10");
  p.cia402.exponent = -6;  // 1 ms would need mantissa 1000 > 255
  EXPECT_FALSE(Cia402Exporter().render(d, p));
}

TEST(Cia402Export, RejectsWhatADriveWouldReject) {
  const ExportData d = test::paperObjective();
  ExportParams p = countsParams(Format::kCia402);
  p.cycle = 62.5e-6;
  auto r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("mantissa"), std::string::npos) << r.error().message;
  p.cycle.reset();
  p.cia402.allowed_cycles = {0.000125, 0.0005, 0.001};
  r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("not accepted by the drive family"), std::string::npos);
  p.cia402.allowed_cycles.push_back(0.00025);
  EXPECT_TRUE(Cia402Exporter().render(d, p));
  p.counts_per_rev = 1e9;  // 6.28 rad ≈ 1e9 counts: still fits
  EXPECT_TRUE(Cia402Exporter().render(d, p));
  p.counts_per_rev = 1e10;  // ≈ 1e10 counts: INT32 overflow
  r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("INT32"), std::string::npos);
  ExportParams rad;
  rad.format = Format::kCia402;
  r = Cia402Exporter().render(d, rad);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("unit must be counts"), std::string::npos);
}

TEST(LinuxCncExport, OneLinePerThreadPeriod) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kLinuxCnc;
  auto r = LinuxCncExporter().render(d, p);
  ASSERT_TRUE(r);
  auto ls = lines(r->text);
  ASSERT_EQ(ls.size(), static_cast<std::size_t>(d.signal.values.size()));
  for (std::size_t k = 0; k < ls.size(); ++k) {
    ASSERT_EQ(std::stod(ls[k]), d.signal.values[static_cast<Eigen::Index>(k)]);
  }
  p = countsParams(Format::kLinuxCnc);
  p.cycle = 0.001;
  r = LinuxCncExporter().render(d, p);
  ASSERT_TRUE(r);
  ls = lines(r->text);
  EXPECT_EQ(ls.back(), std::to_string(*r->summary.final_count));
  EXPECT_EQ(r->summary.details["pin_type"], "s32");
  EXPECT_EQ(r->summary.details["thread_period_ns"], 1000000);
}

TEST(PvtExport, DecimatedWithVelocityFromTheExactTrajectory) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kPvt;
  p.pvt.segment_time = 0.003;  // 12 T; span 0.5725 s is not a multiple: last segment shorter
  auto r = PvtTableExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  std::string header;
  const auto rows = csvRows(r->text, &header);
  EXPECT_EQ(header, "t_s,position_rad,velocity_rad/s,segment_time_s");
  const double span = static_cast<double>(d.signal.values.size() - 1) * d.signal.T;
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::ceil(span / 0.003)) + 1);
  EXPECT_EQ(metaValue(r->text, "velocity_source"), "exact");
  for (std::size_t j = 0; j + 1 < rows.size(); ++j) {
    const double t = std::stod(rows[j][0]);
    ASSERT_NEAR(t, static_cast<double>(j) * 0.003, 1e-15);
    ASSERT_EQ(std::stod(rows[j][1]), d.signal.values[static_cast<Eigen::Index>(j * 12)]);
    ASSERT_EQ(std::stod(rows[j][2]), d.signal.exact_velocity(t));
    if (j > 0) {
      ASSERT_NEAR(std::stod(rows[j][3]), 0.003, 1e-15);
    }
  }
  EXPECT_NEAR(std::stod(rows.back()[0]), span, 1e-12);
  EXPECT_LT(std::stod(rows.back()[3]), 0.003);
  EXPECT_EQ(std::stod(rows.back()[1]), 6.28);
  p.pvt.segment_time = 0.0001;  // shorter than T
  EXPECT_FALSE(PvtTableExporter().render(d, p));
}

TEST(PmacExport, PvtProgramWithPositionVelocityPairs) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kPmac;
  p.unit = Unit::kDeg;
  p.pvt.segment_time = 0.01;
  auto r = PmacExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const auto ls = lines(r->text);
  const std::regex point(R"(X([-0-9.eE+]+):([-0-9.eE+]+))");
  std::vector<std::pair<double, double>> points;
  std::vector<std::string> pvt;
  for (const auto& l : ls) {
    std::smatch m;
    if (std::regex_match(l, m, point)) points.emplace_back(std::stod(m[1]), std::stod(m[2]));
    if (l.rfind("PVT", 0) == 0) pvt.push_back(l);
  }
  EXPECT_NE(r->text.find("OPEN PROG 1 CLEAR\nABS\nPVT10\n"), std::string::npos);
  EXPECT_EQ(ls.back(), "CLOSE");
  ASSERT_EQ(pvt.size(), 2u);  // 10 ms, then the shorter last segment
  ASSERT_EQ(points.size(), r->summary.samples - 1);
  const double k = 180.0 / std::numbers::pi;
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    const double t = static_cast<double>(j + 1) * 0.01;
    ASSERT_NEAR(points[j].first, k * d.signal.exact_position(t), 1e-12);
    ASSERT_NEAR(points[j].second, k * d.signal.exact_velocity(t), 1e-10);
  }
  EXPECT_DOUBLE_EQ(points.back().first, 6.28 * k);
  EXPECT_EQ(points.back().second, 0.0);
}

}  // namespace
}  // namespace flexteach::io::exporting
