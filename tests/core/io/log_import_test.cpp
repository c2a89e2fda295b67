// The measured-log importer against real-world shapes of drive and scope CSV files.
#include "flexteach/io/log_import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

LogTable parseOk(const std::string& text) {
  auto t = parseLog(text);
  EXPECT_TRUE(t) << (t ? "" : t.error().message);
  return t ? *t : LogTable{};
}

std::string parseErr(const std::string& text) {
  auto t = parseLog(text);
  EXPECT_FALSE(t);
  if (t) return "";
  EXPECT_EQ(t.error().code, ErrorCode::kParse);
  return t.error().message;
}

TEST(LogImport, CommaSeparatedWithUnitsInBrackets) {
  const auto t = parseOk("time [s],motor pos [rad],load (deg)\n0,0.5,1\n0.001,0.25,-2e-3\n");
  EXPECT_EQ(t.delimiter, ',');
  EXPECT_FALSE(t.decimal_comma);
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.columns[0].name, "time");
  EXPECT_EQ(t.columns[0].unit, "s");
  EXPECT_EQ(t.columns[1].name, "motor pos");
  EXPECT_EQ(t.columns[2].unit, "deg");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.columns[2].values[1], -2e-3);
  EXPECT_EQ(t.header_line, 1u);
  EXPECT_EQ(t.first_data_line, 2u);
}

TEST(LogImport, SemicolonWithDecimalCommaAndBomAndCrLf) {
  const auto t = parseOk("\xEF\xBB\xBFZeit [ms];Position [rad]\r\n0,0;1,5\r\n0,25;-2,75\r\n");
  EXPECT_EQ(t.encoding, "utf-8-bom");
  EXPECT_EQ(t.delimiter, ';');
  EXPECT_TRUE(t.decimal_comma);
  EXPECT_EQ(t.columns[0].name, "Zeit");
  EXPECT_EQ(t.columns[1].values, (std::vector<double>{1.5, -2.75}));
}

TEST(LogImport, TabAndSpaceSeparated) {
  const auto tab = parseOk("t\tx\ty\n0\t1\t2\n1\t3\t4\n");
  EXPECT_EQ(tab.delimiter, '\t');
  EXPECT_EQ(tab.columns[2].values[1], 4.0);
  const auto space = parseOk("# scope export\n  t    x\n  0.0  1.0\n  0.1   2.0\n");
  EXPECT_EQ(space.delimiter, ' ');
  EXPECT_EQ(space.columns[1].name, "x");
  EXPECT_EQ(space.columns[1].values[1], 2.0);
}

TEST(LogImport, MetadataBlankLinesTrailingDelimiterQuotesAndCp1252) {
  const std::string text =
      "Drive;XYZ-200\nDate;14.12.2026\n\n\"Zeit (ms)\";\"Winkel "
      "(\xB0)\";\n\n1;10;\n2;20;\n\n3;30;\n\n";
  const auto t = parseOk(text);
  EXPECT_EQ(t.encoding, "cp1252");
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[1].unit, "\xC2\xB0");  // ° in UTF-8
  EXPECT_EQ(t.rows(), 3u);
  ASSERT_EQ(t.metadata.size(), 2u);
  EXPECT_EQ(t.metadata[0].first, "Drive");
  EXPECT_EQ(t.metadata[1].second, "14.12.2026");
}

TEST(LogImport, NoHeaderGetsNumberedColumnsAndAWarning) {
  const auto t = parseOk("1,2\n3,4\n");
  EXPECT_EQ(t.columns[1].name, "column 2");
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0].code, "no_header");
}

TEST(LogImport, TwinCatScopeExport) {
  const std::string text =
      "Name\tScope01\nFile\tC:\\scope.svd\nStartRecord\t128783093223690000\tDonnerstag\n\n"
      "Name\tMAIN.motor\tName\tMAIN.load\n"
      "SampleTime[ms]\t1\tSampleTime[ms]\t1\n"
      "Data-Type\tREAL64\tData-Type\tREAL64\n"
      "0\t-1,03\t0\t0,5\n1\t-1,02\t1\t0,6\n2\t-1,01\t2\t0,7\nEOF\n";
  const auto t = parseOk(text);
  EXPECT_EQ(t.format, LogFormat::kTwinCatScope);
  EXPECT_EQ(logFormatName(t.format), "twincat-scope");
  EXPECT_TRUE(t.decimal_comma);
  ASSERT_EQ(t.columns.size(), 3u);  // shared time column merged
  EXPECT_EQ(t.columns[0].name, "time");
  EXPECT_EQ(t.columns[0].unit, "ms");
  EXPECT_EQ(t.columns[1].name, "MAIN.motor");
  EXPECT_EQ(t.columns[2].values, (std::vector<double>{0.5, 0.6, 0.7}));
  EXPECT_EQ(t.metadata.front().second, "Scope01");
  // Different time columns: each channel keeps its own.
  const auto u = parseOk("Name;a;Name;b\n0;1;0;5\n1;2;2;6\n");
  ASSERT_EQ(u.columns.size(), 4u);
  EXPECT_EQ(u.columns[2].name, "b time");
}

TEST(LogImport, RaggedAndTruncatedRowsNameLineAndColumn) {
  // A truncated last row (power loss mid-write).
  EXPECT_NE(parseErr("t,x,y\n0,1,2\n1,3,4\n2,5\n").find("line 4, column 4: 2 fields, expected 3"),
            std::string::npos);
  // A number cut in half.
  EXPECT_NE(parseErr("t,x\n0,1\n1,2\n2,3e\n").find("line 4, column 3: field 2 \"3e\""),
            std::string::npos);
  // An extra field in the middle.
  EXPECT_NE(parseErr("t;x\n0;1\n1;2\n2;3;9\n3;4\n").find("line 4, column 5: 3 fields"),
            std::string::npos);
  // A ragged row early in the data: the longer block follows it; still an error there.
  const std::string early = parseErr("t,x,y\n0,1,2\n1,2\n2,3,4\n3,4,5\n4,5,6\n");
  EXPECT_NE(early.find("line 3"), std::string::npos) << early;
  EXPECT_NE(early.find("2 fields, expected 3"), std::string::npos) << early;
  // Text in the middle of the data.
  const std::string text = parseErr("t,x\n0,1\nerror,overflow\n2,3\n3,4\n4,5\n");
  EXPECT_NE(text.find("line 3, column 1: field 1 \"error\""), std::string::npos) << text;
}

TEST(LogImport, EmptyNulHugeAndNonNumericFilesAreErrors) {
  EXPECT_NE(parseErr("").find("empty"), std::string::npos);
  EXPECT_NE(parseErr("\n\r\n  \n").find("empty"), std::string::npos);
  EXPECT_NE(parseErr("a,b\nc,d\n").find("no data"), std::string::npos);
  // A NUL inside the data (binary or UTF-16 file) names the place.
  const std::string nul =
      parseErr(std::string("t,x\n0,1\n1,\0"
                           "2\n",
                           13));
  EXPECT_NE(nul.find("line 3, column 3: NUL byte"), std::string::npos) << nul;
  // NULs at the end (preallocated file cut short): dropped with a warning.
  const auto padded = parseOk(std::string("t,x\n0,1\n1,2\n") + std::string(100, '\0'));
  EXPECT_EQ(padded.rows(), 2u);
  ASSERT_FALSE(padded.warnings.empty());
  EXPECT_EQ(padded.warnings[0].code, "trailing_nul");
  // A huge line is refused quickly instead of being split into millions of fields.
  const std::string huge = "t,x\n0,1\n" + std::string(3u << 20, '7') + "\n";
  EXPECT_NE(parseErr(huge).find("line 3: longer than"), std::string::npos);
  // Forced options are honoured and checked.
  LogParseOptions o;
  o.delimiter = '|';
  EXPECT_EQ(parseLog("1|2\n", o).error().code, ErrorCode::kInvalidArgument);
  o.delimiter = ';';
  EXPECT_FALSE(parseLog("1,2\n3,4\n", o));
}

TEST(LogImport, ReadLogPrefixesTheFileName) {
  const test::TempDir tmp;
  const auto path = tmp / "flexteach_log_import_bad.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "t,x\n0,1\n1\n";
  }
  auto t = readLog(path);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("flexteach_log_import_bad.csv: line 3"), std::string::npos)
      << t.error().message;
  std::filesystem::remove(path);
  EXPECT_EQ(readLog(path).error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace flexteach::io
