#include "flexteach/io/csv_writer.hpp"

#include <string>
#include <utility>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::io {

namespace {
constexpr std::size_t kChunkBytes = 1 << 16;  // written (and checked) a chunk at a time
}  // namespace

CsvRowWriter::CsvRowWriter(common::TempFile& file, std::vector<std::string> names,
                           std::vector<std::string> comment_lines)
    : file_(file), names_(std::move(names)), comment_lines_(std::move(comment_lines)) {}

void CsvRowWriter::startIfNeeded() {
  if (started_) return;
  started_ = true;
  for (const auto& line : comment_lines_) buffer_ += "#" + line + "\n";
  for (std::size_t j = 0; j < names_.size(); ++j) {
    if (j) buffer_ += ',';
    buffer_ += names_[j];
  }
  buffer_ += '\n';
}

Result<void> CsvRowWriter::append(std::span<const double* const> columns, std::size_t count) {
  if (columns.size() != names_.size()) {
    return fail(ErrorCode::kInvalidArgument, "CSV rows have " + std::to_string(columns.size()) +
                                                 " columns, expected " +
                                                 std::to_string(names_.size()));
  }
  startIfNeeded();
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) buffer_ += ',';
      appendRoundTrip(buffer_, columns[j][i]);
    }
    buffer_ += '\n';
    if (buffer_.size() >= kChunkBytes) {
      if (auto r = file_.write(buffer_); !r) return r;
      buffer_.clear();
    }
  }
  return {};
}

Result<void> CsvRowWriter::restart() {
  buffer_.clear();
  started_ = false;
  return file_.truncate();
}

Result<void> CsvRowWriter::finish() {
  startIfNeeded();
  auto r = file_.write(buffer_);
  buffer_.clear();
  return r;
}

Result<void> writeCsv(const std::filesystem::path& path, const std::vector<CsvColumn>& columns,
                      const std::vector<std::string>& comment_lines) {
  if (columns.empty()) return fail(ErrorCode::kInvalidArgument, "CSV needs at least one column");
  const Eigen::Index n = columns.front().values->size();
  std::vector<std::string> names;
  std::vector<const double*> data;
  for (const auto& c : columns) {
    if (c.values->size() != n) {
      return fail(ErrorCode::kInvalidArgument, "CSV column " + c.name + " has " +
                                                   std::to_string(c.values->size()) +
                                                   " rows, expected " + std::to_string(n));
    }
    names.push_back(c.name);
    data.push_back(c.values->data());
  }
  return common::writeFileAtomically(path, [&](common::TempFile& file) -> Result<void> {
    CsvRowWriter writer(file, names, comment_lines);
    if (auto r = writer.append(data, static_cast<std::size_t>(n)); !r) return r;
    return writer.finish();
  });
}

}  // namespace flexteach::io
