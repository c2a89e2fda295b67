#include "flexteach/io/export/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <system_error>

namespace flexteach::io::exporting {

Result<void> writeAtomically(
    const std::filesystem::path& path,
    const std::function<Result<void>(const std::filesystem::path&)>& produce) {
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  auto produced = produce(tmp);
  std::error_code ec;
  if (!produced) {
    std::filesystem::remove(tmp, ec);
    return produced;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return fail(ErrorCode::kIo, path.string() + ": cannot write (" + ec.message() + ")");
  }
  return {};
}

Result<void> writeTextAtomically(const std::filesystem::path& path, std::string_view text) {
  return writeAtomically(path, [text](const std::filesystem::path& tmp) -> Result<void> {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(tmp.c_str(), "wb"), &std::fclose);
    if (!f) return fail(ErrorCode::kIo, tmp.string() + ": cannot open the file for writing");
    if (std::fwrite(text.data(), 1, text.size(), f.get()) != text.size() ||
        std::fflush(f.get()) != 0 || ::fsync(::fileno(f.get())) != 0) {
      return fail(ErrorCode::kIo, tmp.string() + ": write error (disk full?)");
    }
    if (std::fclose(f.release()) != 0) {
      return fail(ErrorCode::kIo, tmp.string() + ": write error on close");
    }
    return {};
  });
}

}  // namespace flexteach::io::exporting
