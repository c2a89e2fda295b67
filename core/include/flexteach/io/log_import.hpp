#pragma once
// Measured logs from drives and scopes: delimited text (CSV and its many dialects) and TwinCAT
// Scope's CSV export, parsed into numeric columns for preview and import (issue 6).
//
// Detection
// - Encoding: UTF-8 (with or without BOM); any byte sequence that is not valid UTF-8 is read as
//   Windows-1252. Binary content is refused naming its byte offset (0-based, from the file's
//   start), line and column: a NUL byte, or a control byte other than tab, LF, VT, FF, CR and
//   SUB (0x1A, DOS end of file). Exception: a run of at most max_trailing_nul_bytes NULs at the
//   very end (a file preallocated and cut short by a crash) is dropped with a warning.
// - Size: readLog refuses a file larger than max_file_bytes before reading it, and reads it in
//   chunks, stopping at the first binary byte (a sparse or binary file of any size costs one
//   chunk); more than max_rows data rows are refused.
// - Delimiter (tab, ';', ',', space) and decimal separator ('.' or ',') by field-count
//   consistency: the combination giving the longest run of rows with the same number (>= 2) of
//   numeric fields wins; ties go to tab, ';', ',', space in that order. Blank lines are skipped.
// - The data block starts at that run and must continue, row by row, to the end of the file
//   (an optional final "EOF" line is accepted): a ragged, truncated or non-numeric row anywhere
//   after its start is an error naming the line and column, and so are numeric rows of another
//   width just before it. Nothing is returned on error.
// - Column names come from the nearest non-blank line above the block when it has as many
//   fields; units from "name [unit]" or "name (unit)".
// - TwinCAT Scope (io/twincat_scope.hpp): a file whose first line is "Name" + a separator (tab,
//   ';', ',' or a custom one) and that has a channel block ("Name" row of several groups or
//   attribute rows such as SampleTime[ms]). Each time group becomes a time column [ms] followed by
//   its channels; when every group has the same times there is one "time" column, otherwise each
//   is "<first channel of the group> time". Columns then differ in length (each channel keeps its
//   own time base) and carry time_column and sample_time_s.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"

namespace flexteach::io {

enum class LogFormat { kDelimited, kTwinCatScope };
std::string_view logFormatName(LogFormat format);  // "csv", "twincat-scope"

struct LogColumn {
  std::string name;            // header text without the unit; "column 3" when none
  std::string unit;            // as written ("ms", "°", "rad"), "" when not given
  std::vector<double> values;  // one per data row (TwinCAT: one per sample of its time base)
  // Logs with several time bases (TwinCAT Scope): index in LogTable::columns of the column's time
  // column (a time column points to itself). Empty: every column is one row of the table.
  std::optional<std::size_t> time_column{};
  double sample_time_s = 0.0;  // from the file's header, 0 when not given
  // Further header attributes for the preview, e.g. {"data_type","REAL64"}, {"scale_factor","1"}.
  std::vector<std::pair<std::string, std::string>> attributes{};
};

struct LogTable {
  LogFormat format = LogFormat::kDelimited;
  std::string encoding;  // "utf-8", "utf-8-bom" or "cp1252"
  char delimiter = ',';  // '\t', ';', ',' or ' ' (runs of blanks); TwinCAT: also custom ones
  bool decimal_comma = false;
  std::size_t header_line = 0;      // 1-based line of the column names, 0: none
  std::size_t first_data_line = 0;  // 1-based
  std::size_t last_data_line = 0;   // 1-based
  std::vector<std::pair<std::string, std::string>> metadata;  // "key<d>value" lines above
  std::vector<LogColumn> columns;
  std::vector<Warning> warnings;
  // Delimited logs: the 1-based line of each data row (blank lines inside the block skipped).
  // Empty for TwinCAT Scope, whose sample k is on line first_data_line + k.
  std::vector<std::size_t> data_lines;
  [[nodiscard]] std::size_t lineOfRow(std::size_t row) const {
    return row < data_lines.size() ? data_lines[row] : first_data_line + row;
  }
  // The longest column's length (all columns have it unless they have a time_column).
  [[nodiscard]] std::size_t rows() const {
    std::size_t n = 0;
    for (const auto& c : columns) n = std::max(n, c.values.size());
    return n;
  }
};

struct LogParseOptions {
  std::optional<char> delimiter;                      // force one of '\t', ';', ',', ' '
  std::optional<bool> decimal_comma;                  // force the decimal separator
  std::size_t max_line_bytes = 1u << 20;              // longer lines are an error (not a text log)
  std::size_t max_file_bytes = std::size_t{2} << 30;  // 2 GiB; readLog refuses larger files
  std::size_t max_rows = 100'000'000;                 // more data rows are refused
  std::size_t max_trailing_nul_bytes = 1u << 20;      // NULs at the end dropped up to this many
  // Errors (kInvalidArgument): a delimiter not in the list, max_line_bytes, max_file_bytes or
  // max_rows of 0.
  [[nodiscard]] Result<void> validate() const;
};

// Parses a whole log held in memory. Errors (kParse), each naming the line (1-based) and, where
// it applies, the column (1-based character position) and field: empty file, binary content
// (also its byte offset), overlong line, more than max_rows rows, no block of at least two
// numeric columns, ragged/truncated/non-numeric row.
Result<LogTable> parseLog(std::string_view bytes, const LogParseOptions& options = {});
// Reads the file in chunks (see Size above) and parses it; messages start with the file name.
// `content`, when given, receives the file's bytes (e.g. for the measurement's source hash, so
// the file is read once). Errors: kIo when it cannot be read (a directory, no permission, not
// enough memory), kParse for a file over max_file_bytes (its size and the limit) and parseLog's.
Result<LogTable> readLog(const std::filesystem::path& path, const LogParseOptions& options = {},
                         std::string* content = nullptr);

// Splits "motor pos [rad]" or "t (ms)" into name and unit; no unit: {text, ""}.
std::pair<std::string, std::string> splitNameAndUnit(std::string_view header);

}  // namespace flexteach::io
