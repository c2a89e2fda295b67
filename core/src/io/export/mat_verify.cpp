#include "mat_verify.hpp"

#include <matio.h>
#include <sys/statvfs.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <fstream>
#include <memory>

#include "flexteach/common/atomic_file.hpp"

namespace flexteach::io::exporting::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kHeaderBytes = 128;
constexpr std::uint32_t kMiMatrix = 14;
constexpr std::uint32_t kMiCompressed = 15;

struct MatReadCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};

// Why a file came out short: a full disk is by far the likeliest, and statvfs can confirm it.
Error incomplete(const fs::path& target, const std::string& what) {
  struct statvfs vfs {};
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (::statvfs(folder.c_str(), &vfs) == 0 && vfs.f_bavail == 0) {
    return common::fileError(target, "write the whole .mat file, " + what, ENOSPC);
  }
  return Error{ErrorCode::kIo, target.string() + ": the .mat file came out incomplete (" + what +
                                   "), though libmatio reported no error: try again, or choose "
                                   "another folder"};
}

std::uint32_t word(const std::array<unsigned char, 8>& b, std::size_t at, bool little) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t k = little ? at + 3 - i : at + i;
    v = (v << 8) | b[k];
  }
  return v;
}

// The top-level elements must follow the header back to back and end exactly at the end of the
// file: a write that was lost leaves the last one (or the header) short.
Result<void> checkLayout(const fs::path& file, const fs::path& target, std::size_t expected) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) return fail(common::fileError(target, "check the written .mat file", ec.value()));
  if (size < kHeaderBytes) {
    return fail(incomplete(target, std::to_string(size) + " bytes, not even the header"));
  }
  std::ifstream in(file, std::ios::binary);
  std::array<char, kHeaderBytes> header{};
  if (!in.read(header.data(), header.size())) {
    return fail(common::fileError(target, "read back the written .mat file", EIO));
  }
  const bool little = header[126] == 'I' && header[127] == 'M';
  if (!little && !(header[126] == 'M' && header[127] == 'I')) {
    return fail(incomplete(target, "no MAT 5 header"));
  }
  std::uintmax_t at = kHeaderBytes;
  std::size_t count = 0;
  while (at < size) {
    std::array<unsigned char, 8> tag{};
    if (size - at < tag.size() ||
        !in.read(reinterpret_cast<char*>(tag.data()), static_cast<std::streamsize>(tag.size()))) {
      return fail(incomplete(target, "a variable is cut short"));
    }
    const std::uint32_t type = word(tag, 0, little);
    const std::uint32_t bytes = word(tag, 4, little);
    if ((type != kMiMatrix && type != kMiCompressed) || bytes > size - at - tag.size()) {
      return fail(incomplete(target, "variable " + std::to_string(count + 1) + " is cut short"));
    }
    at += tag.size() + bytes;
    in.seekg(static_cast<std::streamoff>(at));
    ++count;
  }
  if (count != expected) {
    return fail(incomplete(
        target, std::to_string(count) + " of " + std::to_string(expected) + " variables"));
  }
  return {};
}

}  // namespace

Result<void> verifyMatFile(const fs::path& file, const fs::path& target,
                           const std::vector<std::string>& names) {
  if (auto r = checkLayout(file, target, names.size()); !r) return r;
  std::unique_ptr<mat_t, MatReadCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) return fail(incomplete(target, "libmatio cannot open it again"));
  for (const auto& name : names) {
    std::unique_ptr<matvar_t, void (*)(matvar_t*)> var(Mat_VarReadNextInfo(mat.get()),
                                                       &Mat_VarFree);
    if (!var || var->name == nullptr || name != var->name) {
      return fail(incomplete(target, "variable " + name + " does not read back"));
    }
  }
  return {};
}

}  // namespace flexteach::io::exporting::detail
