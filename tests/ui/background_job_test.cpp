// The presenters' background job: the latest start wins, busy on change, errors dispatched.
#include <gtest/gtest.h>

#include <QObject>
#include <QSemaphore>
#include <QTest>
#include <QThread>
#include <vector>

#include "flexteach/ui/presenters/background_job.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

struct Log {
  std::vector<bool> busy;
  int cancelled = 0;
  QStringList failed;
  std::vector<int> done;
};

TEST(BackgroundJob, ANewerStartDropsTheOlderResult) {
  QObject context;
  Log log;
  BackgroundJob job({[&](bool b) { log.busy.push_back(b); }, [&] { ++log.cancelled; },
                     [&](const QString& m) { log.failed << m; }});
  QSemaphore release;
  // The first job waits until the second has started, then ends normally: its result is stale.
  job.start<int>(
      &context,
      [&](const std::atomic<bool>*, quint64) -> Result<int> {
        release.acquire();
        return 1;
      },
      [&](int v) { log.done.push_back(v); });
  quint64 second = 0;
  job.start<int>(
      &context,
      [&](const std::atomic<bool>*, quint64 generation) -> Result<int> {
        second = generation;
        return 2;
      },
      [&](int v) { log.done.push_back(v); });
  release.release();
  ASSERT_TRUE(waitFor([&] { return !job.isBusy(); }));
  QTest::qWait(50);  // the first job's continuation, if it were delivered
  EXPECT_EQ(log.done, std::vector<int>{2});
  EXPECT_EQ(second, job.generation());
  EXPECT_EQ(log.busy, (std::vector<bool>{true, false}));  // reported on change only
}

TEST(BackgroundJob, CancellationAndErrorsReachTheirHandlers) {
  QObject context;
  Log log;
  BackgroundJob job({[&](bool b) { log.busy.push_back(b); }, [&] { ++log.cancelled; },
                     [&](const QString& m) { log.failed << m; }});
  QSemaphore started;
  job.start<int>(
      &context,
      [&](const std::atomic<bool>* cancel, quint64) -> Result<int> {
        started.release();
        while (!cancel->load()) QThread::msleep(1);
        return fail(ErrorCode::kCancelled, "cancelled");
      },
      [&](int v) { log.done.push_back(v); });
  started.acquire();
  job.cancel();
  ASSERT_TRUE(waitFor([&] { return !job.isBusy(); }));
  EXPECT_EQ(log.cancelled, 1);
  job.start<int>(
      &context,
      [](const std::atomic<bool>*, quint64) -> Result<int> {
        return fail(ErrorCode::kInvalidArgument, "drive.J_L = -1 kg·m²: must be > 0");
      },
      [&](int v) { log.done.push_back(v); });
  ASSERT_TRUE(waitFor([&] { return !job.isBusy(); }));
  EXPECT_EQ(log.failed, QStringList{"drive.J_L = -1 kg·m²: must be > 0"});
  EXPECT_TRUE(log.done.empty());
}

// kNewer: the older job's value arrives first and is newer than anything shown, so it is shown;
// the latest's value follows. An older value arriving after the latest one is dropped.
TEST(BackgroundJob, NewerPolicyShowsAnOlderValueOnlyWhileNothingNewerIsShown) {
  QObject context;
  Log log;
  BackgroundJob job({[&](bool b) { log.busy.push_back(b); }, nullptr, nullptr},
                    {JobPolicy::kNewer, 3});
  QSemaphore first_go, second_go, third_go;
  auto waiting = [](QSemaphore& go, int value) {
    return [&go, value](const std::atomic<bool>*, quint64) -> Result<int> {
      go.acquire();
      return value;
    };
  };
  auto record = [&](int v) { log.done.push_back(v); };
  job.start<int>(&context, waiting(first_go, 1), record);
  job.start<int>(&context, waiting(second_go, 2), record);
  job.start<int>(&context, waiting(third_go, 3), record);
  second_go.release();  // the second (older than the latest) ends first: shown
  ASSERT_TRUE(waitFor([&] { return log.done.size() == 1; }));
  EXPECT_TRUE(job.isBusy());  // the latest is not answered yet
  third_go.release();
  ASSERT_TRUE(waitFor([&] { return !job.isBusy(); }));
  first_go.release();  // older than what is shown: dropped
  ASSERT_TRUE(waitFor([&] { return job.pending() == 0; }));
  EXPECT_EQ(log.done, (std::vector<int>{2, 3}));
  EXPECT_EQ(job.dropped(), 1);
  EXPECT_EQ(log.busy, (std::vector<bool>{true, false}));
}

TEST(BackgroundJob, NewerPolicyDropsAnOlderError) {
  QObject context;
  Log log;
  BackgroundJob job({nullptr, nullptr, [&](const QString& m) { log.failed << m; }},
                    {JobPolicy::kNewer, 2});
  QSemaphore latest_go;
  job.start<int>(
      &context,
      [](const std::atomic<bool>*, quint64) -> Result<int> {
        return fail(ErrorCode::kInvalidArgument, "older");
      },
      [&](int v) { log.done.push_back(v); });
  job.start<int>(
      &context,
      [&](const std::atomic<bool>*, quint64) -> Result<int> {
        latest_go.acquire();
        return 7;
      },
      [&](int v) { log.done.push_back(v); });
  QTest::qWait(30);
  latest_go.release();
  ASSERT_TRUE(waitFor([&] { return job.pending() == 0; }));
  EXPECT_TRUE(log.failed.isEmpty());
  EXPECT_EQ(log.done, std::vector<int>{7});
}

// kQueue on one thread: every job runs, in order, none is cancelled by the next, every result
// (errors too, through submit) is delivered; busy while any is pending.
TEST(BackgroundJob, QueueRunsEveryJobInOrderOnItsOwnThread) {
  QObject context;
  Log log;
  std::vector<int> ran;  // written by the one worker thread only
  BackgroundJob job({[&](bool b) { log.busy.push_back(b); }, nullptr, nullptr},
                    {JobPolicy::kQueue, 1});
  QSemaphore go;
  for (int i = 0; i < 5; ++i) {
    job.submit<int>(
        &context,
        [&, i](const std::atomic<bool>* cancel, quint64) -> Result<int> {
          if (i == 0) go.acquire();
          ran.push_back(cancel->load() ? -i : i);
          if (i == 3) return fail(ErrorCode::kIo, "disk full");
          return i;
        },
        [&](Result<int> r) { log.done.push_back(r ? *r : -100); });
  }
  EXPECT_EQ(job.pending(), 5);
  go.release();
  ASSERT_TRUE(waitFor([&] { return job.pending() == 0; }));
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(log.done, (std::vector<int>{0, 1, 2, -100, 4}));
  EXPECT_EQ(log.busy, (std::vector<bool>{true, false}));
}

// The job's own pool is waited for: a worker never outlives the job (work may refer to its
// owner's state).
TEST(BackgroundJob, DestroyingAJobWithItsOwnPoolWaitsForTheWorker) {
  QObject context;
  std::atomic<bool> finished{false};
  {
    BackgroundJob job({}, {JobPolicy::kLatest, 1});
    job.start<int>(
        &context,
        [&](const std::atomic<bool>* cancel, quint64) -> Result<int> {
          while (!cancel->load()) QThread::msleep(1);
          QThread::msleep(20);
          finished = true;
          return fail(ErrorCode::kCancelled, "cancelled");
        },
        [](int) {});
  }
  EXPECT_TRUE(finished.load());
}

}  // namespace
}  // namespace flexteach::ui
