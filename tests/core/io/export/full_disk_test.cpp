// Every file writer of the io area on a full disk (a small tmpfs, filled): each export format
// including .mat, the CSV writer and the project file fail with a message naming the file and
// "No space left on device", leave the old file byte for byte and no temporary file. The .mat
// writer is also tried on a nearly full disk, where libmatio writes part of the file and still
// reports success, and on a read-only disk; its mode and symlinks are kept.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "export_test_util.hpp"
#include "flexteach/common/atomic_file.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/io/project.hpp"
#include "support/small_tmpfs.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io::exporting {
namespace {

namespace fs = std::filesystem;
using flexteach::test::slurp;
using flexteach::test::SmallTmpfs;

ExportParams paramsFor(Format f) {
  ExportParams p;
  p.format = f;
  p.cycle = 0.025;
  if (f == Format::kCia402 || f == Format::kGalil || f == Format::kCHeader) {
    p.unit = Unit::kCounts;
    p.counts_per_rev = 4096.0;
  }
  if (f == Format::kGalil) {
    p.cycle = 0.032;
    p.galil.tm_us = 1000.0;
  }
  if (f == Format::kPvt || f == Format::kPmac) {
    p.cycle.reset();
    p.pvt.segment_time = 0.025;
  }
  if (f == Format::kMat) p.cycle.reset();
  return p;
}

const std::vector<Format> kFormats{Format::kCsv,      Format::kJson,    Format::kCia402,
                                   Format::kGalil,    Format::kPvt,     Format::kPmac,
                                   Format::kLinuxCnc, Format::kCHeader, Format::kMat};

void expectDiskFull(const Result<void>& r, const fs::path& file, const std::string& what) {
  ASSERT_FALSE(r) << what << " succeeded on a full disk";
  EXPECT_EQ(r.error().code, ErrorCode::kIo) << what;
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("No space left on device"), std::string::npos)
      << what << ": " << r.error().message;
}

Result<void> exportTo(const fs::path& file, Format f, const ExportData& d) {
  auto r = exportToFile(d, paramsFor(f), file);
  if (!r) return fail(r.error());
  return {};
}

TEST(FullDisk, EveryExportFormatFailsAndKeepsTheOldFile) {
  SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const ExportData d = test::paperObjective(0.00025, 0.05);
  std::vector<std::string> files;
  for (Format f : kFormats) {
    const fs::path file = disk / ("u_" + std::string(formatName(f)));
    ASSERT_TRUE(exportTo(file, f, d)) << formatName(f);
    files.push_back(file.filename().string());
  }
  std::vector<std::string> before;
  for (const auto& name : files) before.push_back(slurp(disk / name));
  ASSERT_TRUE(disk.fill());
  ExportData bigger = test::paperObjective(0.00025, 0.3);
  bigger.meta.project_name = "changed";
  for (std::size_t i = 0; i < kFormats.size(); ++i) {
    expectDiskFull(exportTo(disk / files[i], kFormats[i], bigger), disk / files[i],
                   std::string(formatName(kFormats[i])));
    EXPECT_EQ(slurp(disk / files[i]), before[i]) << files[i] << " changed";
  }
  files.push_back("fill");
  EXPECT_EQ(disk.others(files), std::vector<std::string>{}) << "temporary files left behind";
}

TEST(FullDisk, CsvAndProjectWritersFailAndKeepTheOldFile) {
  SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50, 0.0, 1.0);
  const fs::path csv = disk / "belt.csv";
  ASSERT_TRUE(writeCsv(csv, {{"t", &t}}));
  const fs::path project = disk / "p.json";
  ASSERT_TRUE(saveProject(defaultProject(), project));
  const std::string old_csv = slurp(csv), old_project = slurp(project);
  ASSERT_TRUE(disk.fill());
  const Eigen::VectorXd big = Eigen::VectorXd::LinSpaced(20000, 0.0, 1.0);
  expectDiskFull(writeCsv(csv, {{"t", &big}, {"x", &big}}), csv, "writeCsv");
  Project changed = defaultProject();
  changed.name = "changed";
  expectDiskFull(saveProject(changed, project), project, "saveProject");
  EXPECT_EQ(slurp(csv), old_csv);
  EXPECT_EQ(slurp(project), old_project);
  EXPECT_EQ(disk.others({"belt.csv", "p.json", "fill"}), std::vector<std::string>{});
}

// libmatio 1.5 ignores its own fwrite results: with a little space left it writes part of the
// file and reports success. The check of the closed file must catch it.
TEST(FullDisk, MatOnANearlyFullDiskIsCaughtAfterLibmatioReportsSuccess) {
  SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const ExportData d = test::paperObjective(0.00025, 0.05);
  const fs::path file = disk / "u.mat";
  ASSERT_TRUE(exportTo(file, Format::kMat, d));
  const std::string before = slurp(file);
  for (std::size_t leave : {4096u, 16384u, 40960u}) {
    ASSERT_TRUE(disk.fill(leave)) << leave;
    const ExportData bigger = test::paperObjective(0.00025, 0.6);  // ~200 kB
    expectDiskFull(exportTo(file, Format::kMat, bigger), file, "mat, " + std::to_string(leave));
    EXPECT_EQ(slurp(file), before);
    EXPECT_EQ(disk.others({"u.mat", "fill"}), std::vector<std::string>{});
  }
}

TEST(FullDisk, MatOnAReadOnlyDiskFailsClearly) {
  SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const ExportData d = test::paperObjective(0.00025, 0.05);
  const fs::path file = disk / "u.mat";
  ASSERT_TRUE(exportTo(file, Format::kMat, d));
  const std::string before = slurp(file);
  if (!disk.remountReadOnly()) GTEST_SKIP() << "cannot remount the tmpfs read-only";
  auto r = exportTo(file, Format::kMat, d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("Read-only file system"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(slurp(file), before);
}

TEST(MatFile, KeepsTheModeAndWritesThroughASymlink) {
  const flexteach::test::TempDir dir;
  const ExportData d = test::paperObjective(0.00025, 0.05);
  fs::create_directories(dir / "real");
  const fs::path real = dir / "real" / "u.mat";
  ASSERT_TRUE(exportTo(real, Format::kMat, d));
  ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
  fs::create_symlink(real, dir / "u.mat");
  ASSERT_TRUE(exportTo(dir / "u.mat", Format::kMat, test::paperObjective(0.00025, 0.1)));
  EXPECT_TRUE(fs::is_symlink(dir / "u.mat"));
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_GT(fs::file_size(real), 128u);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "real")) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary file next to the real file";
}

}  // namespace
}  // namespace flexteach::io::exporting
