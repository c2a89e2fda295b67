#include "flexteach/io/csv_writer.hpp"

#include <cstdio>
#include <memory>

namespace flexteach::io {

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
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(tmp.c_str(), "wb"), &std::fclose);
  if (!f) return fail(ErrorCode::kIo, tmp.string() + ": cannot open the file for writing");
  for (const auto& line : comment_lines) std::fprintf(f.get(), "#%s\n", line.c_str());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    std::fprintf(f.get(), "%s%s", j ? "," : "", columns[j].name.c_str());
  }
  std::fputc('\n', f.get());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      std::fprintf(f.get(), j ? ",%.17g" : "%.17g", (*columns[j].values)[i]);
    }
    std::fputc('\n', f.get());
  }
  if (std::ferror(f.get()) || std::fflush(f.get()) != 0) {
    return fail(ErrorCode::kIo, tmp.string() + ": write error (disk full?)");
  }
  f.reset();
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return fail(ErrorCode::kIo, path.string() + ": cannot write (" + ec.message() + ")");
  return {};
}

}  // namespace flexteach::io
