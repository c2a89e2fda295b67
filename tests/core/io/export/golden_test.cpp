// Golden files of every text format on the paper's move (6.28 rad, 24 rad/s, 4314 rad/s²,
// T = 0.25 ms, settle 0.05 s), exported coarsely so that the files stay small enough to review.
//
// Reviewed by hand once (2026-12-14):
// - The objective reaches 24 rad/s at t_a = 5.563 ms, cruises to 0.26667 s and arrives at
//   6.28 rad at T_f = 0.27222 s; the run (1270 samples) holds it to 0.31725 s.
// - csv/json/c/linuxcnc/cia402 sample it at 25 ms by the exact closed form (resampling=exact):
//   t = 0.1 s gives r = v·t − v²/(2a) = 2.4 − 0.066759 = 2.333241 rad; every row from 0.275 s on
//   is 6.28 (D); the last point, 0.325 s, lies past the run's end: the closed form gives D.
// - counts: 4096 counts/rev, so D = 6.28·4096/2π = 4093.9 → final count 4094 (CiA, C header).
// - galil: TM = 1000 µs, cycle 32 ms = 2^5 TM → DT 5; 10 increments (peak 501 = 24 rad/s ·
//   32 ms · 651.9 counts/rad) that add up to 4094; `TM 1000` as a command, `DT -1`, all 10
//   pre-loaded, `DT 5`, then `JS #FEED` (wait for 128 free places) before `CD 0=0`.
// - pvt/pmac: 25 ms segments, velocity of the exact profile: 24 rad/s in the cruise, 0 at rest;
//   the last segment is 0.01725 s in the table; PMAC (whole ms) lengthens it to PVT18, at rest,
//   and writes the numbers in plain decimals (X0.533240612:24, no %.17g, no exponent).
// Regenerate (then review the diff!) with FLEXTEACH_UPDATE_GOLDEN=1.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "export_test_util.hpp"
#include "flexteach/io/export/formats.hpp"

namespace flexteach::io::exporting {
namespace {

const std::filesystem::path kGolden =
    std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "tests/core/io/export/golden";

void checkGolden(const std::string& name, const ExportParams& p) {
  const ExportData d = test::paperObjective(0.00025, 0.05);
  auto r = makeExporter(p.format)->render(d, p);
  ASSERT_TRUE(r) << name << ": " << r.error().message;
  const auto file = kGolden / name;
  if (std::getenv("FLEXTEACH_UPDATE_GOLDEN")) {
    std::ofstream(file, std::ios::binary) << r->text;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  EXPECT_EQ(r->text, test::readFile(file.string())) << name << " differs from its golden file";
}

ExportParams params(Format f, bool counts) {
  ExportParams p;
  p.format = f;
  p.cycle = 0.025;
  if (counts) {
    p.unit = Unit::kCounts;
    p.counts_per_rev = 4096.0;
  }
  return p;
}

TEST(Golden, Csv) { checkGolden("paper_r.csv", params(Format::kCsv, false)); }
TEST(Golden, Json) { checkGolden("paper_r.json", params(Format::kJson, false)); }
TEST(Golden, Cia402) { checkGolden("paper_r_cia402.csv", params(Format::kCia402, true)); }
TEST(Golden, LinuxCnc) { checkGolden("paper_r_hal.txt", params(Format::kLinuxCnc, false)); }
TEST(Golden, CHeader) { checkGolden("paper_r.h", params(Format::kCHeader, true)); }

TEST(Golden, Galil) {
  ExportParams p = params(Format::kGalil, true);
  p.cycle = 0.032;
  p.galil.tm_us = 1000.0;
  checkGolden("paper_r.dmc", p);
}

TEST(Golden, Pvt) {
  ExportParams p = params(Format::kPvt, false);
  p.cycle.reset();
  p.pvt.segment_time = 0.025;
  checkGolden("paper_r_pvt.csv", p);
}

TEST(Golden, Pmac) {
  ExportParams p = params(Format::kPmac, false);
  p.cycle.reset();
  p.pvt.segment_time = 0.025;
  checkGolden("paper_r.pmc", p);
}

}  // namespace
}  // namespace flexteach::io::exporting
