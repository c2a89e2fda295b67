// Read-back of the text formats: parse the written file and compare it with the signal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>

#include "controller_readers.hpp"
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
  // Default 0x60C2:02 = -3 (whole ms): 250 µs cannot be encoded; the nearest cycle is named.
  auto r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("(-3)"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("nearest: 0.001 s"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("--cia-exponent"), std::string::npos);
  p.cia402.exponent = -5;  // a drive that takes 25 × 10^-5 s
  r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const auto table = test::readCiaTable(r->text);
  EXPECT_EQ(table.mantissa, 25);
  EXPECT_EQ(table.exponent, -5);
  EXPECT_DOUBLE_EQ(table.cycle(), 0.00025);
  EXPECT_EQ(metaValue(r->text, "reference"), "absolute");
  ASSERT_EQ(table.targets.size(), static_cast<std::size_t>(d.signal.values.size()));
  const double scale = 131072.0 / (2.0 * std::numbers::pi);
  for (std::size_t k = 0; k < table.targets.size(); ++k) {
    ASSERT_EQ(table.targets[k],
              std::llround(scale * d.signal.values[static_cast<Eigen::Index>(k)]));
  }
  // Relative to the start, at a 1 ms cycle (exact resampling of the closed form), default -3.
  p.cia402.exponent = -3;
  p.cia402.relative = true;
  p.cycle = 0.001;
  r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r);
  const auto t2 = test::readCiaTable(r->text);
  EXPECT_EQ(t2.mantissa, 1);
  EXPECT_EQ(t2.exponent, -3);
  EXPECT_EQ(metaValue(r->text, "resampling"), "exact");
  EXPECT_EQ(t2.targets.front(), 0);
  EXPECT_EQ(t2.targets[100], std::llround(scale * d.signal.exact_position(0.1)));
  p.cia402.exponent = -4;  // a drive that wants 0x60C2:02 = -4: 1 ms = 10 × 10^-4
  r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r);
  EXPECT_EQ(test::readCiaTable(r->text).mantissa, 10);
  p.cia402.exponent = -6;  // 1 ms would need mantissa 1000 > 255
  EXPECT_FALSE(Cia402Exporter().render(d, p));
}

TEST(Cia402Export, VelocityAndTorqueFeedForwardInDriveUnits) {
  ExportData d = test::paperObjective();
  // A torque series: 0.002 N·m per rad/s² of the objective's acceleration (held in series[1]).
  d.signal.torque = 0.002 * d.series[1].values;
  ExportParams p = countsParams(Format::kCia402, 10000.0);
  p.cycle = 0.001;
  p.cia402.velocity_feedforward = true;
  p.cia402.velocity_scale = 0.1;  // a drive whose velocity unit is 10 counts/s
  p.cia402.torque_feedforward = true;
  p.cia402.rated_torque = 2.0;  // N·m: 0x6076 = 2000 mN·m
  auto r = Cia402Exporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const auto table = test::readCiaTable(r->text);
  EXPECT_EQ(table.columns, (std::vector<std::string>{"index", "target_position", "velocity_offset",
                                                     "torque_offset"}));
  ASSERT_EQ(table.velocity.size(), table.targets.size());
  const double scale = 10000.0 / (2.0 * std::numbers::pi);
  for (std::size_t k = 0; k < table.targets.size(); k += 37) {
    const double t = static_cast<double>(k) * 0.001;
    ASSERT_EQ(table.velocity[k], std::llround(0.1 * scale * d.signal.exact_velocity(t))) << k;
  }
  // Cruise (t = 0.1 s): 24 rad/s → 0.1 × 24 × 1591.5 = 3820 drive units; acceleration 0.
  EXPECT_EQ(table.velocity[100], 3820);
  EXPECT_EQ(table.torque[100], 0);
  // Start: 4314 rad/s² × 0.002 = 8.628 N·m = 4314 ‰ of 2 N·m.
  EXPECT_EQ(table.torque[1], 4314);
  p.cia402.rated_torque = 0.1;  // 86 times the rated torque: beyond INTEGER16
  r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("0x60B2"), std::string::npos) << r.error().message;
  d.signal.torque.resize(0);
  p.cia402.rated_torque = 2.0;
  EXPECT_FALSE(Cia402Exporter().render(d, p));  // no torque series
}

TEST(Cia402Export, RejectsWhatADriveWouldReject) {
  const ExportData d = test::paperObjective();
  ExportParams p = countsParams(Format::kCia402);
  p.cia402.exponent = -7;
  p.cycle = 62.5e-6;
  auto r = Cia402Exporter().render(d, p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("mantissa"), std::string::npos) << r.error().message;
  p.cycle.reset();
  p.cia402.exponent = -5;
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
  // HAL commands, one per entry (no prose), and the same as a .hal snippet.
  const auto hal = r->summary.details["hal_commands"].get<std::vector<std::string>>();
  const std::string depth = std::to_string(ls.size() + 1);  // the FIFO holds depth - 1 samples
  EXPECT_EQ(
      hal, (std::vector<std::string>{"loadrt threads name1=flexteach-thread period1=1000000 fp1=1",
                                     "loadrt streamer depth=" + depth + " cfg=s",
                                     "addf streamer.0 flexteach-thread", "setp streamer.0.enable 0",
                                     "net flexteach-cmd streamer.0.pin.0", "start",
                                     "loadusr -w halstreamer FILE", "setp streamer.0.enable 1"}));
  const std::string snippet = r->summary.details["hal_snippet"];
  for (const auto& c : hal) EXPECT_NE(snippet.find("\n" + c + "\n"), std::string::npos) << c;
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
  EXPECT_NE(r->text.find("OPEN PROG 1 CLEAR\nABS\nPVT10\n"), std::string::npos);
  EXPECT_EQ(lines(r->text).back(), "CLOSE");
  const test::PmacProgram prog = test::readPmacProgram(r->text, 'X', 1.0);  // whole ms
  EXPECT_EQ(prog.number, 1);
  EXPECT_TRUE(prog.absolute);
  ASSERT_EQ(prog.moves.size(), r->summary.samples - 1);
  const double k = 180.0 / std::numbers::pi;
  double t = 0.0;
  for (const auto& m : prog.moves) {
    t += m.time_ms * 1e-3;
    ASSERT_NEAR(m.position, k * d.signal.exact_position(t), 6e-11) << t;
    ASSERT_NEAR(m.velocity, k * d.signal.exact_velocity(t), 6e-11) << t;
  }
  // The span ends part of the way into the last segment: lengthened to the next whole ms.
  const double span = static_cast<double>(d.signal.values.size() - 1) * d.signal.T;
  const double rest_ms = (span - std::floor(span / 0.01 + 1e-9) * 0.01) * 1e3;
  ASSERT_GT(rest_ms, 1e-6);
  EXPECT_EQ(prog.moves.back().time_ms, std::ceil(rest_ms - 1e-9));
  EXPECT_GE(t, span);
  EXPECT_NEAR(prog.moves.back().position, 6.28 * k, 6e-11);
  EXPECT_EQ(prog.moves.back().velocity, 0.0);
}

TEST(PmacExport, NoExponentsAndSegmentTimesInTheControllersResolution) {
  // The move scaled by 1e-5 (at most 6.28e-5 rad): %.17g would write every number with an
  // exponent.
  ExportData d = test::paperObjective();
  d.signal.values *= 1e-5;
  d.signal.velocity *= 1e-5;
  const auto pos = d.signal.exact_position, vel = d.signal.exact_velocity;
  d.signal.exact_position = [pos](double t) { return 1e-5 * pos(t); };
  d.signal.exact_velocity = [vel](double t) { return 1e-5 * vel(t); };
  ExportParams p;
  p.format = Format::kPmac;
  p.pvt.segment_time = 0.001;
  auto r = PmacExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const std::regex exponent("[0-9.][eE][-+]?[0-9]");
  for (const auto& l : lines(r->text)) {
    if (l.empty() || l[0] == ';') continue;
    ASSERT_FALSE(std::regex_search(l, exponent)) << l;
  }
  const auto prog = test::readPmacProgram(r->text, 'X', 1.0);  // throws on an exponent
  ASSERT_EQ(prog.moves.size(), r->summary.samples - 1);
  EXPECT_NEAR(prog.moves[0].position, d.signal.exact_position(0.001), 6e-11);
  EXPECT_NEAR(prog.moves[99].position, d.signal.exact_position(0.1), 6e-11);  // t = 0.1 s
  EXPECT_NEAR(prog.moves[99].velocity, 24e-5, 6e-11);
  EXPECT_THROW(test::readPmacProgram("OPEN PROG 1 CLEAR\nPVT1\nX8.5e-05:0\nCLOSE\n", 'X', 1.0),
               std::runtime_error);  // the reader does reject exponents
  // 2.5 ms: not whole ms (the default, what PMAC and Turbo PMAC with I42 = 1 play) → refused.
  p.pvt.segment_time = 0.0025;
  auto bad = PmacExporter().render(d, p);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("whole number of ms"), std::string::npos);
  EXPECT_NE(bad.error().message.find("nearest 0.002 s or 0.003 s"), std::string::npos)
      << bad.error().message;
  // Turbo PMAC with I42 = 0: 0.25 µs steps.
  p.pvt.pmac_time_base = PmacTimeBase::kQuarterUs;
  r = PmacExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NE(r->text.find("\nPVT2.5\n"), std::string::npos);
  const auto fine = test::readPmacProgram(r->text, 'X', 0.00025);
  const double span = static_cast<double>(d.signal.values.size() - 1) * d.signal.T;
  // The last segment ends at the span: a whole number of T = 250 µs, so of 0.25 µs steps.
  EXPECT_NEAR(fine.moves.back().time_ms, (span - std::floor(span / 0.0025 + 1e-9) * 0.0025) * 1e3,
              1e-9);
  EXPECT_THROW(test::readPmacProgram(r->text, 'X', 1.0), std::runtime_error);
  p.pvt.segment_time = 0.0025000001;
  EXPECT_FALSE(PmacExporter().render(d, p));
}

}  // namespace
}  // namespace flexteach::io::exporting
