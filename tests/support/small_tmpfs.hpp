// A small tmpfs of a test's own, to see what every file writer does on a full or read-only disk.
// Mounting needs root (CAP_SYS_ADMIN); elsewhere, or when the mount is refused (a container
// without that capability), available() is false and the test skips with reason().
#pragma once

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace flexteach::test {

class SmallTmpfs {
 public:
  explicit SmallTmpfs(const std::string& size = "256k") {
    if (::geteuid() != 0) {
      reason_ = "needs root to mount a small tmpfs (a full disk is simulated with one)";
      return;
    }
    const std::string options = "size=" + size + ",mode=0755";
    if (::mount("tmpfs", dir_.path().c_str(), "tmpfs", 0, options.c_str()) != 0) {
      reason_ = std::string("mount -t tmpfs failed: ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;
  ~SmallTmpfs() {
    if (mounted_) ::umount2(dir_.path().c_str(), MNT_DETACH);
  }

  [[nodiscard]] bool available() const { return mounted_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] const std::filesystem::path& path() const { return dir_.path(); }
  std::filesystem::path operator/(const std::string& name) const { return dir_.path() / name; }

  // Writes zeros to "<dir>/fill" until the disk is full, then frees `leave` bytes at the end
  // (0: completely full). Returns false if the disk never reported ENOSPC.
  bool fill(std::size_t leave = 0) {
    const auto file = dir_.path() / "fill";
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    const std::vector<char> zeros(4096, 0);
    off_t written = 0;
    bool full = false;
    while (true) {
      const ssize_t n = ::write(fd, zeros.data(), zeros.size());
      if (n > 0) {
        written += n;
        continue;
      }
      full = n < 0 && errno == ENOSPC;
      break;
    }
    if (full && leave > 0) {
      const off_t keep =
          written > static_cast<off_t>(leave) ? written - static_cast<off_t>(leave) : 0;
      full = ::ftruncate(fd, keep) == 0;
    }
    ::close(fd);
    return full;
  }

  // Remounts the tmpfs read-only (root ignores permission bits, so chmod 0555 would not do).
  bool remountReadOnly() {
    return mounted_ &&
           ::mount("tmpfs", dir_.path().c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

  // Every name in the folder except `keep` (leftover temporary files, typically).
  [[nodiscard]] std::vector<std::string> others(const std::vector<std::string>& keep) const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_.path())) {
      const std::string name = e.path().filename().string();
      bool kept = false;
      for (const auto& k : keep) kept = kept || k == name;
      if (!kept) out.push_back(name);
    }
    return out;
  }

 private:
  TempDir dir_;
  bool mounted_ = false;
  std::string reason_;
};

}  // namespace flexteach::test
