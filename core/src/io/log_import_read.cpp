// Reading a measured log from disk: chunk by chunk, refusing binary content as soon as it shows
// (log_import.hpp, "Encoding" and "Size").
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "flexteach/io/log_import.hpp"
#include "log_text.hpp"

namespace flexteach::io {

namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 20;
constexpr std::size_t kReserveBytes = std::size_t{64} << 20;

std::string hexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned>(c));
  return buf;
}

// Bytes that no text log contains: C0 controls other than tab, LF, VT, FF, CR and SUB, and DEL.
bool isBinaryByte(unsigned char c) {
  return (c < 0x20 && !(c >= 0x09 && c <= 0x0d) && c != 0x1a) || c == 0x7f;
}

// Closes the descriptor on every path.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

// "line 3, column 5: NUL byte at byte offset 12 (a binary or UTF-16 file?)"
Error detail::BinaryScan::binary(const Place& at, const std::string& what,
                                 const std::string& why) const {
  return parseError(at.line, at.column,
                    what + " at byte offset " + std::to_string(at.offset) + " " + why);
}

Result<void> detail::BinaryScan::feed(std::string_view chunk) {
  for (const char ch : chunk) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == 0) {
      if (nul_run_ == 0) first_nul_ = here_;
      if (++nul_run_ > max_trailing_nul_) {
        return fail(binary(first_nul_, "NUL byte",
                           "(the first of more than " + std::to_string(max_trailing_nul_) +
                               "): a binary, sparse or UTF-16 file, not a text log"));
      }
    } else if (nul_run_ > 0) {
      return fail(binary(first_nul_, "NUL byte", "(a binary or UTF-16 file?)"));
    } else if (isBinaryByte(c)) {
      return fail(binary(here_, "control byte " + hexByte(c), "(binary content, not a text log)"));
    }
    ++here_.offset;
    if (c == '\n') {
      ++here_.line;
      here_.column = 1;
    } else {
      ++here_.column;
    }
  }
  return {};
}

Result<LogTable> readLog(const std::filesystem::path& path, const LogParseOptions& options,
                         std::string* content) {
  if (auto r = options.validate(); !r) return fail(r.error());
  const std::string name = path.string();
  auto io_error = [&](const std::string& what, int err) {
    return fail(ErrorCode::kIo,
                name + ": cannot read the file: " + what + " (" + std::strerror(err) + ")");
  };
  Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) return io_error("open", errno);
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) return io_error("stat", errno);
  if (S_ISDIR(st.st_mode)) return io_error("it is a folder", EISDIR);
  const auto size = static_cast<std::size_t>(std::max<off_t>(st.st_size, 0));
  const auto too_large = [&](std::size_t bytes) {
    return fail(ErrorCode::kParse, name + ": " + std::to_string(bytes) +
                                       " bytes or more, above the limit of " +
                                       std::to_string(options.max_file_bytes) +
                                       " bytes (the import's max_file_bytes, --max-bytes)");
  };
  if (size > options.max_file_bytes) return too_large(size);
  std::string bytes;
  detail::BinaryScan scan(options.max_trailing_nul_bytes);
  try {
    std::vector<char> chunk(kChunkBytes);
    bytes.reserve(std::min(size, kReserveBytes));  // a sparse file's size is no promise
    while (true) {
      const ssize_t n = ::read(file.fd, chunk.data(), chunk.size());
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return io_error("read", errno);
      if (n == 0) break;
      const std::string_view got(chunk.data(), static_cast<std::size_t>(n));
      // Binary content ends the read here: the error names its first byte.
      if (auto r = scan.feed(got); !r) return fail(r.error().withContext(path.filename().string()));
      if (bytes.size() + got.size() > options.max_file_bytes) {
        return too_large(bytes.size() + got.size());  // the file grew while being read
      }
      bytes.append(got);
    }
  } catch (const std::bad_alloc&) {
    return io_error("not enough memory for " + std::to_string(size) + " bytes", ENOMEM);
  }
  auto t = parseLog(bytes, options);
  if (!t) return fail(t.error().withContext(path.filename().string()));
  if (content != nullptr) *content = std::move(bytes);
  return t;
}

}  // namespace flexteach::io
