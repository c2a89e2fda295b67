// writeFileAtomically, the one way FlexTeach writes a file: checked writes (a full disk is an
// error naming the file and the cause), the old file intact and no temporary file left on any
// failure, the mode kept, symlinks followed.
#include "flexteach/common/atomic_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/small_tmpfs.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::common {
namespace {

namespace fs = std::filesystem;
using test::slurp;
using test::TempDir;

std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

mode_t modeOf(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_mode & 07777;
}

TEST(AtomicFile, WritesTheContentAndLeavesNothingElse) {
  const TempDir dir;
  const fs::path file = dir / "a.txt";
  ASSERT_TRUE(writeFileAtomically(file, "first\n"));
  EXPECT_EQ(slurp(file), "first\n");
  auto chunks = writeFileAtomically(file, [](TempFile& f) -> Result<void> {
    EXPECT_EQ(fs::file_size(f.path()), 0u);
    EXPECT_EQ(f.path().parent_path(), f.target().parent_path()) << "same folder: atomic rename";
    if (auto r = f.write("second "); !r) return r;
    return f.write(std::string(100000, 'x'));
  });
  ASSERT_TRUE(chunks) << chunks.error().message;
  EXPECT_EQ(slurp(file), "second " + std::string(100000, 'x'));
  EXPECT_EQ(names(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, AFailingOrThrowingWriterLeavesTheOldFileAndNoTemporaryFile) {
  const TempDir dir;
  const fs::path file = dir / "a.txt";
  std::ofstream(file) << "old\n";
  auto failed = writeFileAtomically(file, [](TempFile& f) -> Result<void> {
    if (auto r = f.write("half a fi"); !r) return r;
    return fail(ErrorCode::kIo, "simulated failure midway");
  });
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "simulated failure midway; the existing file is unchanged");
  auto thrown = writeFileAtomically(file, [](TempFile& f) -> Result<void> {
    (void)f.write("half");
    throw std::runtime_error("boom");
  });
  ASSERT_FALSE(thrown);
  EXPECT_EQ(thrown.error().code, ErrorCode::kInternal);
  EXPECT_NE(thrown.error().message.find("boom"), std::string::npos);
  EXPECT_EQ(slurp(file), "old\n");
  EXPECT_EQ(names(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, KeepsTheModeOfAnExistingFileAndGivesANewOneTheUmasksMode) {
  const TempDir dir;
  const fs::path file = dir / "m.csv";
  std::ofstream(file) << "old\n";
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  ASSERT_TRUE(writeFileAtomically(file, "new\n"));
  EXPECT_EQ(modeOf(file), 0640u);
  ASSERT_EQ(::chmod(file.c_str(), 0604), 0);
  ASSERT_TRUE(writeFileAtomically(file, "newer\n"));
  EXPECT_EQ(modeOf(file), 0604u);
  EXPECT_EQ(slurp(file), "newer\n");

  const mode_t mask = ::umask(022);  // this test's process only: nothing else runs in it
  const fs::path fresh = dir / "fresh.csv";
  ASSERT_TRUE(writeFileAtomically(fresh, "x"));
  ::umask(mask);
  EXPECT_EQ(modeOf(fresh), 0644u);
}

TEST(AtomicFile, FollowsASymlinkAndReplacesItsTargetInTheTargetsFolder) {
  const TempDir dir;
  fs::create_directories(dir / "real");
  fs::create_directories(dir / "links");
  const fs::path target = dir / "real" / "p.json";
  std::ofstream(target) << "old\n";
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  fs::create_symlink("../real/p.json", dir / "links" / "p.json");  // relative to its folder
  fs::create_symlink(dir / "links" / "p.json", dir / "links" / "chain.json");

  ASSERT_TRUE(writeFileAtomically(dir / "links" / "chain.json", "new\n"));
  EXPECT_TRUE(fs::is_symlink(dir / "links" / "p.json")) << "the link stays a link";
  EXPECT_TRUE(fs::is_symlink(dir / "links" / "chain.json"));
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_EQ(modeOf(target), 0640u);
  EXPECT_EQ(names(dir / "real"), std::vector<std::string>{"p.json"});
  EXPECT_EQ(names(dir / "links"), (std::vector<std::string>{"chain.json", "p.json"}));

  // A dangling link: the file it names is created.
  fs::create_symlink("made.json", dir / "links" / "dangling.json");
  ASSERT_TRUE(writeFileAtomically(dir / "links" / "dangling.json", "made\n"));
  EXPECT_EQ(slurp(dir / "links" / "made.json"), "made\n");
  EXPECT_TRUE(fs::is_symlink(dir / "links" / "dangling.json"));

  // A loop is an error, not a hang.
  fs::create_symlink("loop-b", dir / "links" / "loop-a");
  fs::create_symlink("loop-a", dir / "links" / "loop-b");
  auto loop = writeFileAtomically(dir / "links" / "loop-a", "x");
  ASSERT_FALSE(loop);
  EXPECT_EQ(loop.error().code, ErrorCode::kIo);
  EXPECT_NE(loop.error().message.find("symbolic links"), std::string::npos) << loop.error().message;
}

TEST(AtomicFile, RefusesFoldersDevicesAndMissingFolders) {
  const TempDir dir;
  fs::create_directories(dir / "sub");
  auto folder = writeFileAtomically(dir / "sub", "x");
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir / "sub"));

  auto device = writeFileAtomically("/dev/null", "x");
  ASSERT_FALSE(device);
  EXPECT_NE(device.error().message.find("/dev/null: is not a regular file"), std::string::npos);

  auto missing = writeFileAtomically(dir / "no" / "such" / "f.csv", "x");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  EXPECT_NE(missing.error().message.find("f.csv: cannot create a temporary file next to it (No "
                                         "such file or directory): the folder does not exist"),
            std::string::npos)
      << missing.error().message;
}

// /dev/full fails every write with ENOSPC: the checked write loop names the file and the cause.
TEST(AtomicFile, EveryWriteIsCheckedOnDevFull) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) GTEST_SKIP() << "no /dev/full here";
  auto r = writeAll(fd, "some bytes", "/somewhere/u.mat");
  ::close(fd);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_EQ(r.error().message,
            "/somewhere/u.mat: cannot write (No space left on device): free some space on that "
            "disk or choose another folder");
}

TEST(AtomicFile, AFullDiskLeavesTheOldFileByteForByteAndNoTemporaryFile) {
  test::SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const fs::path file = disk / "p.json";
  const std::string old(3000, 'o');
  ASSERT_TRUE(writeFileAtomically(file, old));
  ASSERT_TRUE(disk.fill());
  auto r = writeFileAtomically(file, std::string(64 * 1024, 'n'));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kIo);
  EXPECT_NE(r.error().message.find(file.string() + ": cannot write (No space left on device)"),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("the existing file is unchanged"), std::string::npos);
  EXPECT_EQ(slurp(file), old);
  EXPECT_EQ(disk.others({"p.json", "fill"}), std::vector<std::string>{});
}

TEST(AtomicFile, AReadOnlyDiskIsAClearErrorAndTheOldFileStays) {
  test::SmallTmpfs disk;
  if (!disk.available()) GTEST_SKIP() << disk.reason();
  const fs::path file = disk / "p.json";
  ASSERT_TRUE(writeFileAtomically(file, "old\n"));
  if (!disk.remountReadOnly()) GTEST_SKIP() << "cannot remount the tmpfs read-only";
  auto r = writeFileAtomically(file, "new\n");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("(Read-only file system): the disk is mounted read-only"),
            std::string::npos)
      << r.error().message;
  EXPECT_EQ(slurp(file), "old\n");
  EXPECT_EQ(disk.others({"p.json"}), std::vector<std::string>{});
}

}  // namespace
}  // namespace flexteach::common
