#pragma once
// Writes equal-length numeric columns as CSV with a header row, every value in the shortest form
// that reads back to the same double (appendRoundTrip: 0.00025, not 0.00025000000000000001). Used
// by the CLI and the neutral export.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"

namespace flexteach::common {
class TempFile;
}

namespace flexteach::io {

struct CsvColumn {
  std::string name;
  const Eigen::VectorXd* values = nullptr;
};

// Written with common::writeFileAtomically: a failure (a full disk, ...) leaves an existing file
// intact and no temporary file behind. Errors: kInvalidArgument when columns differ in length,
// kIo naming the file and the cause when it cannot be written.
Result<void> writeCsv(const std::filesystem::path& path, const std::vector<CsvColumn>& columns,
                      const std::vector<std::string>& comment_lines = {});

// The same CSV written a block of rows at a time, for a producer that never holds whole columns
// (a streamed run): inside a common::writeFileAtomically writer, the comment lines and the header
// go first, then each append()'s rows; finish() writes what is buffered. The bytes are writeCsv's
// for the same columns, however the rows are split. Memory: a buffer of ~64 KiB.
class CsvRowWriter {
 public:
  CsvRowWriter(common::TempFile& file, std::vector<std::string> names,
               std::vector<std::string> comment_lines = {});
  // Rows 0 … count − 1 of `columns`: one pointer per name, in the order of the names.
  // Errors: kInvalidArgument when the number of columns differs from the names'; kIo (the file).
  Result<void> append(std::span<const double* const> columns, std::size_t count);
  // Discards everything written so far (the producer starts over). Errors: kIo (the file).
  Result<void> restart();
  // Writes the buffered rows (and the header when no row came). Errors: kIo (the file).
  Result<void> finish();

 private:
  void startIfNeeded();
  common::TempFile& file_;
  std::vector<std::string> names_, comment_lines_;
  std::string buffer_;
  bool started_ = false;
};

}  // namespace flexteach::io
