#include "flexteach/io/csv_writer.hpp"

#include <string>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::io {

namespace {

constexpr std::size_t kChunkBytes = 1 << 16;  // written (and checked) a chunk at a time

Result<void> writeRows(common::TempFile& file, const std::vector<CsvColumn>& columns,
                       const std::vector<std::string>& comment_lines) {
  std::string chunk;
  for (const auto& line : comment_lines) chunk += "#" + line + "\n";
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (j) chunk += ',';
    chunk += columns[j].name;
  }
  chunk += '\n';
  const Eigen::Index n = columns.front().values->size();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) chunk += ',';
      appendRoundTrip(chunk, (*columns[j].values)[i]);
    }
    chunk += '\n';
    if (chunk.size() >= kChunkBytes) {
      if (auto r = file.write(chunk); !r) return r;
      chunk.clear();
    }
  }
  return file.write(chunk);
}

}  // namespace

Result<void> writeCsv(const std::filesystem::path& path, const std::vector<CsvColumn>& columns,
                      const std::vector<std::string>& comment_lines) {
  if (columns.empty()) return fail(ErrorCode::kInvalidArgument, "CSV needs at least one column");
  const Eigen::Index n = columns.front().values->size();
  for (const auto& c : columns) {
    if (c.values->size() != n) {
      return fail(ErrorCode::kInvalidArgument, "CSV column " + c.name + " has " +
                                                   std::to_string(c.values->size()) +
                                                   " rows, expected " + std::to_string(n));
    }
  }
  return common::writeFileAtomically(
      path, [&](common::TempFile& file) { return writeRows(file, columns, comment_lines); });
}

}  // namespace flexteach::io
