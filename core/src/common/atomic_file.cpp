#include "flexteach/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <exception>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

namespace flexteach::common {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxSymlinks = 40;  // as the kernel's limit: a longer chain is a loop
constexpr int kMaxNameTries = 100;

std::string_view hintFor(int err) {
  switch (err) {
    case ENOSPC:
    case EDQUOT:
      return "free some space on that disk or choose another folder";
    case EROFS:
      return "the disk is mounted read-only: choose another folder";
    case EACCES:
    case EPERM:
      return "check the folder's permissions or choose another folder";
    case ENOENT:
    case ENOTDIR:
      return "the folder does not exist: create it or choose another folder";
    default:
      return {};
  }
}

// The target after following symlinks; nullopt stat when it does not exist yet.
struct Target {
  fs::path path;
  std::optional<struct stat> st;
};

Result<Target> resolveTarget(const fs::path& requested) {
  fs::path p = requested;
  for (int hops = 0; hops <= kMaxSymlinks; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      // A new file; a missing folder is reported when the temporary file cannot be created.
      if (errno == ENOENT) return Target{p, std::nullopt};
      return fail(fileError(p, "inspect the file", errno));
    }
    if (S_ISREG(st.st_mode)) return Target{p, st};
    if (!S_ISLNK(st.st_mode)) {
      return fail(ErrorCode::kIo, p.string() +
                                      ": is not a regular file (a folder, device or FIFO)"
                                      ": choose a file name");
    }
    std::error_code ec;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) return fail(fileError(p, "read the symbolic link", ec.value()));
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  return fail(fileError(requested, "follow the symbolic links", ELOOP));
}

fs::path folderOf(const fs::path& file) {
  return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

// Owns the temporary file until it is renamed: closes it and removes it on every other path.
class TempGuard {
 public:
  TempGuard(int fd, fs::path path) : fd_(fd), path_(std::move(path)) {}
  TempGuard(TempGuard&& other) noexcept
      : fd_(std::exchange(other.fd_, -1)),
        path_(std::move(other.path_)),
        renamed_(std::exchange(other.renamed_, true)) {}
  TempGuard(const TempGuard&) = delete;
  TempGuard& operator=(const TempGuard&) = delete;
  TempGuard& operator=(TempGuard&&) = delete;
  ~TempGuard() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
  }
  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] const fs::path& path() const { return path_; }
  // close(2) reports delayed write errors (NFS, some FUSE file systems): check it.
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void renamed() { renamed_ = true; }

 private:
  int fd_;
  fs::path path_;
  bool renamed_ = false;
};

Result<TempGuard> createTemp(const Target& target) {
  static std::atomic<unsigned> counter{0};
  // An existing target's mode is set with fchmod below; until then only the owner may read.
  // A new file: 0666 less the umask, applied by open(2) as for any new file.
  const mode_t mode = target.st ? 0600 : 0666;
  for (int attempt = 0; attempt < kMaxNameTries; ++attempt) {
    fs::path tmp = target.path;
    tmp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd >= 0) return TempGuard(fd, tmp);
    if (errno != EEXIST) {
      return fail(fileError(target.path, "create a temporary file next to it", errno));
    }
  }
  return fail(fileError(target.path, "create a temporary file next to it", EEXIST));
}

Result<void> keepMode(const TempGuard& tmp, const Target& target) {
  if (!target.st) return {};
  const struct stat& st = *target.st;
  // The owner can be kept only by root (or a process with CAP_CHOWN); others keep their own.
  if ((st.st_uid != ::geteuid() || st.st_gid != ::getegid()) &&
      ::fchown(tmp.fd(), st.st_uid, st.st_gid) != 0 && errno != EPERM) {
    return fail(fileError(target.path, "keep the file's owner", errno));
  }
  if (::fchmod(tmp.fd(), st.st_mode & 07777) != 0) {
    return fail(fileError(target.path, "keep the file's permissions", errno));
  }
  return {};
}

Result<void> runWriter(const FileWriter& writer, TempFile& file) {
  try {
    return writer(file);
  } catch (const std::exception& e) {
    return fail(ErrorCode::kInternal, file.target().string() + ": writing failed: " + e.what());
  } catch (...) {
    return fail(ErrorCode::kInternal, file.target().string() + ": writing failed");
  }
}

// The rename is durable only once the folder's entry is on the disk.
Result<void> syncFolder(const fs::path& target) {
  const int dir = ::open(folderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return {};  // nothing to sync through (a folder we may write but not read)
  const int rc = ::fsync(dir);
  const int err = errno;
  ::close(dir);
  if (rc != 0 && err != EINVAL && err != ENOTSUP) {  // EINVAL: the file system cannot
    return fail(fileError(target,
                          "flush the folder to the disk after replacing the file; the new "
                          "content may be lost on a power failure",
                          err));
  }
  return {};
}

Result<void> writeResolved(const Target& target, const FileWriter& writer) {
  auto unchanged = [&](Error e) {
    if (target.st) e.message += "; the existing file is unchanged";
    return fail(std::move(e));
  };
  auto tmp = createTemp(target);
  if (!tmp) return unchanged(tmp.error());
  TempFile file(tmp->fd(), tmp->path(), target.path);
  if (auto r = runWriter(writer, file); !r) return unchanged(r.error());
  // After the writer: a library that opens the file by name must still be allowed to.
  if (auto r = keepMode(*tmp, target); !r) return unchanged(r.error());
  if (auto r = file.sync(); !r) return unchanged(r.error());
  if (tmp->close() != 0) return unchanged(fileError(target.path, "close the written file", errno));
  if (::rename(tmp->path().c_str(), target.path.c_str()) != 0) {
    return unchanged(fileError(target.path, "replace the file", errno));
  }
  tmp->renamed();
  return syncFolder(target.path);
}

}  // namespace

Result<void> TempFile::write(std::string_view bytes) { return writeAll(fd_, bytes, target_); }

Result<void> TempFile::sync() {
  if (::fsync(fd_) != 0) return fail(fileError(target_, "flush the file to the disk", errno));
  return {};
}

Result<void> TempFile::truncate() {
  if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0) {
    return fail(fileError(target_, "truncate the temporary file", errno));
  }
  return {};
}

Result<void> writeAll(int fd, std::string_view bytes, const fs::path& file) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail(fileError(file, "write", n < 0 ? errno : EIO));
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return {};
}

Result<void> writeFileAtomically(const fs::path& path, const FileWriter& writer) {
  auto target = resolveTarget(path);
  if (!target) return fail(target.error());
  return writeResolved(*target, writer);
}

Result<void> writeFileAtomically(const fs::path& path, std::string_view content) {
  return writeFileAtomically(path, [content](TempFile& file) { return file.write(content); });
}

Error fileError(const fs::path& file, std::string_view action, int err) {
  std::string message = file.string() + ": cannot " + std::string(action) + " (" +
                        std::generic_category().message(err) + ")";
  if (const std::string_view hint = hintFor(err); !hint.empty()) {
    message += ": ";
    message += hint;
  }
  return Error{ErrorCode::kIo, std::move(message)};
}

}  // namespace flexteach::common
