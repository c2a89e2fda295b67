#pragma once
// The one way FlexTeach writes a file (projects, CSV, every export format, .mat, log backups,
// reports). A full disk, a read-only folder or a crash must never cost the user an existing file:
//
//  - the content goes to a temporary file "<target>.tmp-<pid>-<n>" in the target's own folder
//    (so the final rename is atomic: a reader sees the old file or the new one, never a mix);
//  - every write is checked (short writes are retried), the file is fsync'ed and closed with
//    its result checked, then renamed over the target, then the folder is fsync'ed;
//  - on any failure (including an exception thrown by the writer) the temporary file is
//    removed and an existing target is left untouched, byte for byte;
//  - an existing target keeps its permission mode (and its owner and group where the process
//    may set them); a new file gets 0666 less the umask, like any newly created file;
//  - symbolic links are followed: a target that is a symlink (or a chain of them, dangling or
//    not) is replaced at the place the link points to, atomically in that file's folder, and the
//    link itself stays as it is. A target that exists but is not a regular file (a folder, a
//    device, a FIFO) is refused.
//
// Errors are kIo with a message that names the file, the cause as the system states it
// ("No space left on device", "Read-only file system", ...) and what to do about it.

#include <filesystem>
#include <functional>
#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach::common {

// The temporary file that a writer fills, open for writing. Writers of their own format use
// write(); libraries that open files by name (libmatio, SQLite) open path() instead, which
// already exists and is empty.
class TempFile {
 public:
  TempFile(int fd, std::filesystem::path path, std::filesystem::path target)
      : fd_(fd), path_(std::move(path)), target_(std::move(target)) {}

  // The temporary file itself and the file it will replace (symlinks already followed).
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

  // Writes all of `bytes`. Errors: kIo naming the target and the cause.
  Result<void> write(std::string_view bytes);
  // Flushes what was written so far to the disk (fsync), for a writer that checks the file
  // before it is renamed. Errors: kIo naming the target and the cause.
  Result<void> sync();
  // Discards everything written so far (the file is empty again, the next write goes to its
  // start), for a writer whose producer starts over. Errors: kIo naming the target and the cause.
  Result<void> truncate();

 private:
  int fd_;
  std::filesystem::path path_;
  std::filesystem::path target_;
};

using FileWriter = std::function<Result<void>(TempFile&)>;

// Writes `path` atomically with the content `writer` produces (see above). Errors: what the
// writer returns; kIo when the file cannot be created, written, flushed, closed or renamed, or
// the target is not a regular file; kInternal when the writer throws. All leave an existing file
// intact, except a failed fsync of the folder after the rename (the message says so).
Result<void> writeFileAtomically(const std::filesystem::path& path, const FileWriter& writer);
// Writes `content` to `path` atomically. Errors: as above.
Result<void> writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Writes all of `bytes` to the open descriptor `fd` (retries short writes and EINTR). Errors:
// kIo "<file>: cannot write (<cause>): <what to do>".
Result<void> writeAll(int fd, std::string_view bytes, const std::filesystem::path& file);

// The kIo error "<file>: cannot <action> (<strerror(err)>)", followed by what to do about it
// when the cause suggests something (free space, choose another folder, check permissions).
Error fileError(const std::filesystem::path& file, std::string_view action, int err);

}  // namespace flexteach::common
