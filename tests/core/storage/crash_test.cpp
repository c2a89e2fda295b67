// Crash safety and concurrency: a writer killed with SIGKILL at random moments, two writing
// processes at once, and a reader while another connection holds a write transaction.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <random>
#include <set>

#include "flexteach/storage/experiment_log.hpp"
#include "storage_test_util.hpp"

namespace flexteach::storage {
namespace {

using test::TempDir;

// The run a writer adds as its i-th: size and name derived from i, so a reader can rebuild it.
RunRecord crashRun(int writer, int i) {
  const std::size_t n = 500 + static_cast<std::size_t>((i * 7919) % 20000);
  RunRecord r = test::sampleRun(
      "w" + std::to_string(writer) + "-" + std::to_string(i) + "-" + std::to_string(n), n);
  r.parameters["i"] = i;
  r.parameters["n"] = n;
  return r;
}

// In a child process: adds runs forever (or `count` of them), writing each id to `fd` once
// addRun has returned. Never returns.
[[noreturn]] void writerChild(const std::filesystem::path& path, int writer, int first, int count,
                              int fd) {
  auto log = ExperimentLog::open(path, OpenOptions{.busy_timeout_ms = 20000});
  if (!log) _exit(3);
  for (int i = first; count < 0 || i < first + count; ++i) {
    auto id = log->addRun(crashRun(writer, i));
    if (!id) _exit(4);
    const std::int64_t v = *id;
    if (fd >= 0 && write(fd, &v, sizeof v) != static_cast<ssize_t>(sizeof v)) _exit(5);
  }
  _exit(0);
}

// Every stored run must be complete and exactly what its writer added.
void expectAllRunsComplete(ExperimentLog& log, std::size_t* count) {
  auto runs = log.listRuns({.trash = TrashFilter::kInclude});
  ASSERT_TRUE(runs);
  *count = runs->size();
  for (const auto& s : *runs) {
    auto run = log.loadRun(s.id);
    ASSERT_TRUE(run) << run.error().message;
    const int writer = std::stoi(run->name.substr(1, run->name.find('-') - 1));
    const RunRecord expected = crashRun(writer, run->parameters["i"].get<int>());
    EXPECT_EQ(run->name, expected.name);
    EXPECT_EQ(run->tags.size(), 2u);
    ASSERT_EQ(run->series.size(), expected.series.size()) << run->name;
    for (std::size_t k = 0; k < expected.series.size(); ++k) {
      EXPECT_TRUE(test::sameBits(run->series[k].values, expected.series[k].values)) << run->name;
    }
  }
}

TEST(CrashSafety, WriterKilledAtRandomMomentsLeavesOnlyCompleteRuns) {
  TempDir dir;
  const auto path = dir.file("crash.sqlite");
  ASSERT_TRUE(ExperimentLog::open(path));
  std::mt19937 rng(20261214);
  std::set<std::int64_t> returned;
  constexpr int kRounds = 12;
  for (int round = 0; round < kRounds; ++round) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      writerChild(path, 0, round * 1000, -1, fds[1]);
    }
    close(fds[1]);
    // Let it finish a random number of runs, then kill it at a random point of the next one.
    const int wait_for = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int k = 0; k < wait_for; ++k) {
      std::int64_t id = 0;
      ASSERT_EQ(read(fds[0], &id, sizeof id), static_cast<ssize_t>(sizeof id));
      returned.insert(id);
    }
    volatile unsigned spin = std::uniform_int_distribution<unsigned>(0, 3000000)(rng);
    while (spin > 0) spin = spin - 1;
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    std::int64_t id = 0;  // ids written before the kill
    while (read(fds[0], &id, sizeof id) == static_cast<ssize_t>(sizeof id)) returned.insert(id);
    close(fds[0]);
    EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0));
  }
  auto log = ExperimentLog::open(path);  // recovers the WAL; quick_check on open
  ASSERT_TRUE(log) << log.error().message;
  auto check = log->check();
  ASSERT_TRUE(check);
  EXPECT_TRUE(check->ok) << toJson(*check).dump();
  std::size_t stored = 0;
  expectAllRunsComplete(*log, &stored);
  for (std::int64_t id : returned) EXPECT_TRUE(log->loadRun(id, false)) << id;
  EXPECT_GE(stored, returned.size());
  EXPECT_LE(stored, returned.size() + kRounds);  // at most one unreported commit per kill
}

TEST(Concurrency, TwoProcessesWritingAtOnceBothSucceed) {
  TempDir dir;
  const auto path = dir.file("two.sqlite");
  ASSERT_TRUE(ExperimentLog::open(path));
  constexpr int kEach = 15;
  pid_t pids[2];
  for (int w = 0; w < 2; ++w) {
    pids[w] = fork();
    ASSERT_GE(pids[w], 0);
    if (pids[w] == 0) writerChild(path, w + 1, 0, kEach, -1);
  }
  for (pid_t pid : pids) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  auto log = ExperimentLog::open(path);
  ASSERT_TRUE(log);
  std::size_t stored = 0;
  expectAllRunsComplete(*log, &stored);
  EXPECT_EQ(stored, 2u * kEach);
  EXPECT_TRUE(log->check()->ok);
}

TEST(Concurrency, ReadersDoNotWaitForAnOpenWriteTransaction) {
  TempDir dir;
  const auto path = dir.file("wal.sqlite");
  auto writer = ExperimentLog::open(path);
  ASSERT_TRUE(writer);
  const auto id = *writer->addRun(test::sampleRun("before", 5000));
  // Another connection holds a write transaction with an uncommitted run.
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw,
                         "BEGIN IMMEDIATE; INSERT INTO runs (created_at, kind, software_version, "
                         "parameters, metrics, status) VALUES ('2030', 'belt', 'x', '{}', '{}', "
                         "'ok');",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  // busy_timeout 0: any wait would be an immediate SQLITE_BUSY error.
  auto reader = ExperimentLog::open(path, OpenOptions{.busy_timeout_ms = 0});
  ASSERT_TRUE(reader) << reader.error().message;
  auto runs = reader->listRuns();
  ASSERT_TRUE(runs) << runs.error().message;
  EXPECT_EQ(runs->size(), 1u);  // the last commit, not the pending insert
  EXPECT_TRUE(reader->loadRun(id));
  EXPECT_TRUE(reader->check());
  // A second writer that may not wait is told the log is busy; nothing half-written remains.
  auto busy = reader->addRun(test::sampleRun("refused", 10));
  ASSERT_FALSE(busy);
  EXPECT_EQ(busy.error().code, ErrorCode::kIo);
  EXPECT_NE(busy.error().message.find("locked"), std::string::npos) << busy.error().message;
  ASSERT_EQ(sqlite3_exec(raw, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  EXPECT_EQ(reader->listRuns()->size(), 2u);
  EXPECT_TRUE(reader->addRun(test::sampleRun("after", 10)));
}

}  // namespace
}  // namespace flexteach::storage
