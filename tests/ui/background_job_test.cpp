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

}  // namespace
}  // namespace flexteach::ui
