// Files are written atomically: a failed export leaves an existing file intact; parameters are
// checked with messages that name the field, the value and the allowed range.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "export_test_util.hpp"
#include "flexteach/common/atomic_file.hpp"
#include "flexteach/io/export/exporter.hpp"

namespace flexteach::io::exporting {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("flexteach_atomic_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
  }
};

TEST(AtomicWrite, FailureMidwayLeavesTheOldFileIntact) {
  TempDir tmp;
  const fs::path file = tmp.dir / "u.csv";
  std::ofstream(file) << "old content\n";
  auto r = common::writeFileAtomically(file, [](common::TempFile& t) -> Result<void> {
    std::ofstream(t.path()) << "half a fi";  // written, then the export fails
    return fail(ErrorCode::kIo, "simulated failure midway");
  });
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "simulated failure midway; the existing file is unchanged");
  EXPECT_EQ(test::readFile(file.string()), "old content\n");
  EXPECT_EQ(tmp.entries(), 1u) << "the temporary file is removed";
}

TEST(AtomicWrite, RejectedExportDoesNotTouchTheFile) {
  TempDir tmp;
  const fs::path file = tmp.dir / "u.dmc";
  std::ofstream(file) << "old program\n";
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kGalil;
  p.unit = Unit::kCounts;
  p.counts_per_rev = 10000.0;
  p.galil.tm_us = 125.0;
  p.galil.max_increment = 5;  // violated
  auto r = exportToFile(d, p, file);
  ASSERT_FALSE(r);
  EXPECT_EQ(test::readFile(file.string()), "old program\n");
  p.galil.max_increment = 32762;
  auto ok = exportToFile(d, p, file);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok->file, file.string());
  EXPECT_EQ(test::readFile(file.string()).rfind("'FlexTeach", 0), 0u);
  EXPECT_EQ(tmp.entries(), 1u);
  // A folder that does not exist: kIo, nothing created.
  auto bad = exportToFile(d, p, tmp.dir / "missing" / "u.dmc");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, ErrorCode::kIo);
}

TEST(ExportParams, MessagesNameFieldValueAndRange) {
  ExportParams p;
  p.unit = Unit::kCounts;
  auto r = p.validate();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "counts_per_rev must be in [1, 1e+12] counts, got 0");
  p.counts_per_rev = 4096;
  p.gear_ratio = -2;
  EXPECT_EQ(p.validate().error().message, "gear_ratio must be in [1e-06, 1e+06], got -2");
  p.gear_ratio = 3;
  EXPECT_TRUE(p.validate());
  EXPECT_DOUBLE_EQ(p.scale(), 4096.0 * 3.0 / (2.0 * 3.14159265358979323846));
  p.cycle = 0.0;
  EXPECT_FALSE(p.validate());
  EXPECT_EQ(parseFormat("galil").value(), Format::kGalil);
  EXPECT_EQ(parseFormat("xml").error().message,
            "format must be one of csv, json, cia402, galil, pvt, pmac, linuxcnc, c, mat, got "
            "\"xml\"");
  EXPECT_FALSE(parseUnit("inch"));
  EXPECT_EQ(parseSignalKind("motor").value(), SignalKind::kMotor);
}

TEST(ExportData, RejectsBadSignals) {
  ExportData d = test::paperObjective();
  d.signal.values[3] = std::nan("");
  ExportParams p;
  auto r = exportToFile(d, p, "/tmp/never-written.csv");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "signal sample 3 must be finite, got NaN");
  EXPECT_FALSE(fs::exists("/tmp/never-written.csv"));
  d = test::paperObjective();
  d.signal.velocity.resize(3);
  EXPECT_FALSE(d.validate());
  d = test::paperObjective();
  d.signal.T = 0.0;
  EXPECT_FALSE(d.validate());
}

}  // namespace
}  // namespace flexteach::io::exporting
