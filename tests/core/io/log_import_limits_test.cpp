// The importer's guards (issue 18): binary content refused by byte offset, sparse and oversized
// files refused without being read whole, a row cap, and the measured-series rule of
// `log compare` (finite cells, strictly increasing times) checked at import and in the preview.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "flexteach/analysis/measurement_compare.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/measurement_import.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string errorOf(const Result<LogTable>& t) { return t ? std::string() : t.error().message; }

// A file of `size` bytes that holds `text` at its start and a hole (reads as NULs) after it;
// ftruncate makes it without writing the hole.
std::filesystem::path sparseFile(const test::TempDir& tmp, const std::string& name,
                                 const std::string& text, off_t size) {
  const auto path = tmp / name;
  std::ofstream(path, std::ios::binary) << text;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::ftruncate(fd, size), 0);
  ::close(fd);
  return path;
}

TEST(LogImportLimits, BinaryBytesAreRefusedNamingTheByteOffset) {
  // A NUL inside the text: line, column and the offset from the file's start.
  const std::string nul =
      errorOf(parseLog(std::string("t,x\n0,1\n1,\0"
                                   "2\n",
                                   13)));
  EXPECT_TRUE(has(nul, "line 3, column 3: NUL byte at byte offset 10")) << nul;
  // Another control byte (not tab, CR, LF, VT, FF or SUB).
  const std::string ctl =
      errorOf(parseLog("t,x\n0,1\n1,\x01"
                       "2\n"));
  EXPECT_TRUE(has(ctl, "control byte 0x01 at byte offset 10")) << ctl;
  EXPECT_TRUE(parseLog("t\tx\f\n0\t1\n1\t2\n\x1a"));  // tab, FF and a DOS end-of-file mark
  // NULs at the end: dropped up to max_trailing_nul_bytes, refused beyond.
  LogParseOptions o;
  o.max_trailing_nul_bytes = 16;
  const std::string text = "t,x\n0,1\n1,2\n";
  auto padded = parseLog(text + std::string(16, '\0'), o);
  ASSERT_TRUE(padded) << errorOf(padded);
  EXPECT_EQ(padded->rows(), 2u);
  ASSERT_FALSE(padded->warnings.empty());
  EXPECT_TRUE(has(padded->warnings.back().message, "16 NUL bytes"))
      << padded->warnings.back().message;
  const std::string more = errorOf(parseLog(text + std::string(17, '\0'), o));
  EXPECT_TRUE(has(more, "line 4, column 1: NUL byte at byte offset 12 (the first of more than 16)"))
      << more;
}

TEST(LogImportLimits, SparseAndOversizedFilesAreRefusedWithoutReadingThemWhole) {
  const test::TempDir tmp;
  // 1 GiB of hole, nothing else: refused at offset 0 after max_trailing_nul_bytes (1 MiB) — the
  // message's "more than 1048576" is where the read stopped.
  const auto hole = sparseFile(tmp, "hole.csv", "", off_t{1} << 30);
  const std::string e1 = errorOf(readLog(hole));
  EXPECT_TRUE(has(e1,
                  "hole.csv: line 1, column 1: NUL byte at byte offset 0 (the first of more "
                  "than 1048576)"))
      << e1;
  // A header and data, then 1 GiB of NULs: refused, not stored as a 2-row log.
  const std::string head = "t [s],x [rad]\n0,1\n0.001,2\n";
  const auto padded = sparseFile(tmp, "padded.csv", head, off_t{1} << 30);
  const std::string e2 = errorOf(readLog(padded));
  EXPECT_TRUE(has(e2, "NUL byte at byte offset " + std::to_string(head.size()))) << e2;
  // Larger than max_file_bytes (default 2 GiB): refused by its size before any read.
  const auto big = sparseFile(tmp, "big.csv", head, (off_t{2} << 30) + 1);
  auto r = readLog(big);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_TRUE(has(r.error().message, "2147483649 bytes or more, above the limit of 2147483648"))
      << r.error().message;
  EXPECT_TRUE(has(r.error().message, "--max-bytes")) << r.error().message;
  LogParseOptions small;
  small.max_file_bytes = 10;
  EXPECT_TRUE(has(errorOf(readLog(tmp / "padded.csv", small)), "above the limit of 10"));
  // A folder is no log.
  EXPECT_EQ(readLog(tmp.path()).error().code, ErrorCode::kIo);
  // The bytes come back for the source hash, so the caller need not read the file again.
  const auto good = tmp / "good.csv";
  std::ofstream(good, std::ios::binary) << head;
  std::string bytes;
  ASSERT_TRUE(readLog(good, {}, &bytes));
  EXPECT_EQ(bytes, head);
}

TEST(LogImportLimits, MoreRowsThanMaxRowsAreRefused) {
  LogParseOptions o;
  o.max_rows = 3;
  EXPECT_TRUE(parseLog("t,x\n0,1\n1,2\n2,3\n", o));
  const std::string e = errorOf(parseLog("t,x\n0,1\n1,2\n2,3\n3,4\n", o));
  EXPECT_TRUE(has(e, "line 5: more than 3 data rows")) << e;
  o.max_rows = 0;
  EXPECT_EQ(parseLog("t,x\n0,1\n", o).error().code, ErrorCode::kInvalidArgument);
}

// One rule for import and compare: a log that compare would refuse is refused at import, by
// line (blank lines counted) and column name; the preview lists every finding.
TEST(LogImportLimits, ImportAppliesCompareRulesByLineAndColumn) {
  const std::string text =
      "time [ms];motor [rad];load [rad]\n"
      "0;0;0\n"
      "\n"
      "1;nan;0,5\n"
      "2;1;inf\n"
      "2;2;1\n"
      "1;3;2\n";
  LogParseOptions dc;
  dc.decimal_comma = true;
  auto t = parseLog(text, dc);
  ASSERT_TRUE(t) << errorOf(t);
  EXPECT_EQ(t->lineOfRow(1), 4u);  // the blank line counts
  const storage::ChannelMap map = storage::guessChannelMap(*t);
  auto check = storage::checkMappedColumns(*t, map, 20);
  ASSERT_TRUE(check) << check.error().message;
  ASSERT_EQ(check->total, 4u);
  ASSERT_EQ(check->findings.size(), 4u);
  EXPECT_EQ(check->findings[0].line, 4u);
  EXPECT_EQ(check->findings[0].column, "motor");
  EXPECT_TRUE(std::isnan(check->findings[0].value));
  EXPECT_EQ(check->findings[0].message, "line 4, column \"motor\": NaN is not finite");
  EXPECT_EQ(check->findings[1].message, "line 5, column \"load\": inf is not finite");
  EXPECT_EQ(check->findings[2].message,
            "line 6, column \"time\": 2 ms is not after the previous time 2 ms (a duplicate time)");
  EXPECT_EQ(check->findings[3].message,
            "line 7, column \"time\": 1 ms is not after the previous time 2 ms (the time goes "
            "backwards)");
  EXPECT_EQ(storage::checkMappedColumns(*t, map, 1)->findings.size(), 1u);
  auto m = storage::makeMeasurement(1, *t, map, "x.csv", text);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(has(m.error().message, "line 4, column \"motor\": NaN is not finite"))
      << m.error().message;
  EXPECT_TRUE(has(m.error().message, "4 such cells")) << m.error().message;

  // Independently: compare refuses the same columns for the same reason.
  const std::vector<double> sim(64, 0.0);
  const analysis::UniformSignal simulated{0.0, 1e-3, sim};
  std::vector<double> ts;
  for (double x : t->columns[0].values) ts.push_back(1e-3 * x);
  auto c = analysis::compareChannel(simulated, {ts, t->columns[1].values});
  ASSERT_FALSE(c);
  EXPECT_TRUE(has(c.error().message, "measured.values[1] must be finite, got NaN"))
      << c.error().message;

  // A finite cell that its scale makes infinite.
  auto big = parseLog("t [s],motor\n0,1e308\n1,1\n");
  ASSERT_TRUE(big);
  storage::ChannelMap scaled = storage::guessChannelMap(*big);
  scaled.motor->scale = 10.0;
  auto s = storage::checkMappedColumns(*big, scaled);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->total, 1u);
  EXPECT_EQ(s->findings[0].message,
            "line 2, column \"motor\": 1e+308 times the scale 10 is not finite");
  // A clean log passes and is stored as before.
  auto clean = parseLog("t [ms],motor [rad]\n0,0\n1,1\n2,4\n");
  ASSERT_TRUE(clean);
  EXPECT_TRUE(storage::checkMappedColumns(*clean, storage::guessChannelMap(*clean))->ok());
  EXPECT_TRUE(storage::makeMeasurement(1, *clean, storage::guessChannelMap(*clean), "c.csv", ""));
}

}  // namespace
}  // namespace flexteach::io
