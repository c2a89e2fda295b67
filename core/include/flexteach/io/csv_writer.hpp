#pragma once
// Writes equal-length numeric columns as CSV with a header row, every value in the shortest form
// that reads back to the same double (appendRoundTrip: 0.00025, not 0.00025000000000000001). Used
// by the CLI and the neutral export.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"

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

}  // namespace flexteach::io
