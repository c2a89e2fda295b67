// The run presenter without any view: debouncing, stale results, invalid fields, cancelling.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSemaphore>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

// A fake pipeline: the run's name records the J_L it was computed for.
RunOutcome fakeRun(const io::Project& p) {
  auto run = std::make_shared<pipeline::BeltRun>();
  run->name = std::to_string(p.belt.drive.J_L);
  run->metrics.move_time = p.belt.drive.J_L;
  RunOutcome out;
  out.belt = run;
  return out;
}

io::Project withJL(double j) {
  io::Project p = io::defaultProject();
  p.belt.drive.J_L = j;
  return p;
}

// A burst of edits: the first runs at once (leading edge), the rest are coalesced into one run
// at the end of the interval (trailing edge). The leading run's result may show meanwhile; the
// last request's result is the one left on screen.
TEST(RunPresenter, ABurstOfRequestsRunsAtMostTwiceAndTheLastWins) {
  std::atomic<int> calls{0};
  RunPresenter presenter([&](const io::Project& p, RunControl&) {
    ++calls;
    return fakeRun(p);
  });
  presenter.setDebounce(30);
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  QSignalSpy settled(&presenter, &RunPresenter::settled);
  for (int i = 1; i <= 5; ++i) presenter.request(withJL(i * 1e-5));
  EXPECT_TRUE(presenter.isBusy());
  ASSERT_TRUE(waitFor([&] { return settled.count() > 0 && !presenter.isBusy(); }));
  EXPECT_LE(calls.load(), 2);
  ASSERT_GE(ready.count(), 1);
  ASSERT_LE(ready.count(), 2);
  auto run = ready.last().at(0).value<std::shared_ptr<const pipeline::BeltRun>>();
  EXPECT_EQ(run->metrics.move_time, 5e-5);  // the last request won
  if (ready.count() == 2) {                 // the leading run, shown while the burst was coalesced
    EXPECT_EQ(
        ready.first().at(0).value<std::shared_ptr<const pipeline::BeltRun>>()->metrics.move_time,
        1e-5);
  }
  EXPECT_EQ(settled.count(), 1);  // settled once, for the latest request
  EXPECT_FALSE(presenter.isBusy());
}

// By default the interval follows the runs' wall time within [0, 120] ms: a sub-millisecond
// belt run is not held back, a slow run coalesces the edits over longer.
TEST(RunPresenter, TheDefaultIntervalAdaptsToTheRunTime) {
  std::atomic<int> delay_ms{0};
  RunPresenter presenter([&](const io::Project& p, RunControl&) {
    QThread::msleep(static_cast<unsigned long>(delay_ms.load()));
    return fakeRun(p);
  });
  EXPECT_EQ(presenter.debounce(), RunPresenter::kMaxDebounceMs);  // before any run
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  presenter.request(withJL(2e-5));
  ASSERT_TRUE(waitFor([&] { return ready.count() == 1 && !presenter.isBusy(); }));
  // The run's own wall time in ms (a fake run: well under a millisecond, more under a sanitizer).
  const auto measured = [&] {
    return static_cast<int>(std::lround(presenter.lastResult().seconds * 1e3));
  };
  EXPECT_EQ(presenter.debounce(), std::max(RunPresenter::kMinDebounceMs, measured()));
  EXPECT_LT(presenter.debounce(), 16);  // not a frame's wait for a fast run
  delay_ms = 40;                        // within the range: the interval is the run time
  presenter.runNow(withJL(2.5e-5));
  ASSERT_TRUE(waitFor([&] { return ready.count() == 2 && !presenter.isBusy(); }));
  EXPECT_EQ(presenter.debounce(), std::min(RunPresenter::kMaxDebounceMs, measured()));
  EXPECT_GE(presenter.debounce(), 40);
  delay_ms = 400;  // slower than the cap
  presenter.runNow(withJL(3e-5));
  ASSERT_TRUE(waitFor([&] { return ready.count() == 3 && !presenter.isBusy(); }));
  EXPECT_EQ(presenter.debounce(), RunPresenter::kMaxDebounceMs);
  presenter.setDebounce(50);  // fixed from now on
  presenter.runNow(withJL(4e-5));
  ASSERT_TRUE(waitFor([&] { return ready.count() == 4 && !presenter.isBusy(); }));
  EXPECT_EQ(presenter.debounce(), 50);
}

// A drag: a request every 5 ms for 0.6 s with a 60 ms interval. Runs follow during the drag
// (about one per interval), not only once it stops; the last request wins at the end.
TEST(RunPresenter, AContinuousStreamOfRequestsRunsOncePerInterval) {
  RunPresenter presenter([&](const io::Project& p, RunControl&) { return fakeRun(p); });
  presenter.setDebounce(60);
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  QElapsedTimer clock;
  clock.start();
  int i = 0;
  while (clock.elapsed() < 600) {
    presenter.request(withJL(++i * 1e-6));
    QTest::qWait(5);
  }
  const auto during = ready.count();
  EXPECT_GE(during, 3);             // ~10 intervals; a loaded machine may skip some
  EXPECT_LE(during, 600 / 60 + 2);  // not one per request
  ASSERT_TRUE(waitFor([&] { return !presenter.isBusy(); }));
  auto run = ready.last().at(0).value<std::shared_ptr<const pipeline::BeltRun>>();
  EXPECT_EQ(run->metrics.move_time, i * 1e-6);
}

// An edit after a quiet spell does not wait for the debounce interval.
TEST(RunPresenter, AnIsolatedRequestStartsAtOnce) {
  std::atomic<int> calls{0};
  RunPresenter presenter([&](const io::Project& p, RunControl&) {
    ++calls;
    return fakeRun(p);
  });
  presenter.setDebounce(60000);
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  presenter.request(withJL(2e-5));
  ASSERT_TRUE(waitFor([&] { return ready.count() == 1; }, 10000));
  EXPECT_EQ(calls.load(), 1);
}

TEST(RunPresenter, AStaleResultIsDroppedAndItsRunCancelled) {
  QSemaphore release_first;
  std::atomic<bool> first_saw_cancel{false};
  RunPresenter presenter([&](const io::Project& p, RunControl& control) {
    if (p.belt.drive.J_L == 1e-5) {
      release_first.acquire();
      first_saw_cancel = control.cancel.load();
    }
    return fakeRun(p);
  });
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  presenter.runNow(withJL(1e-5));  // blocks in the worker
  presenter.runNow(withJL(2e-5));  // supersedes it
  ASSERT_TRUE(waitFor([&] { return ready.count() == 1; }));
  release_first.release();
  ASSERT_TRUE(waitFor([&] { return presenter.droppedResults() == 1; }));
  EXPECT_TRUE(first_saw_cancel.load());
  ASSERT_EQ(ready.count(), 1);
  EXPECT_EQ(ready.at(0).at(0).value<std::shared_ptr<const pipeline::BeltRun>>()->metrics.move_time,
            2e-5);
  EXPECT_EQ(presenter.lastResult().belt->metrics.move_time, 2e-5);
}

TEST(RunPresenter, InvalidFieldsAreReportedAndNothingRuns) {
  std::atomic<int> calls{0};
  RunPresenter presenter([&](const io::Project& p, RunControl&) {
    ++calls;
    return fakeRun(p);
  });
  QSignalSpy errors(&presenter, &RunPresenter::fieldErrorsChanged);
  QSignalSpy settled(&presenter, &RunPresenter::settled);
  presenter.runNow(withJL(-1e-5));
  EXPECT_EQ(errors.count(), 1);
  EXPECT_EQ(settled.count(), 1);
  ASSERT_EQ(presenter.fieldErrors().count("drive.J_L"), 1u);
  EXPECT_EQ(presenter.fieldErrors().at("drive.J_L"), "drive.J_L must be > 0 kg·m², got -1e-05");
  EXPECT_EQ(calls.load(), 0);
  presenter.runNow(withJL(1e-5));  // fixed: the errors clear and it runs
  EXPECT_EQ(errors.count(), 2);
  EXPECT_TRUE(presenter.fieldErrors().empty());
  ASSERT_TRUE(waitFor([&] { return settled.count() == 2; }));
  EXPECT_EQ(calls.load(), 1);
}

TEST(RunPresenter, ACoreErrorNamesItsField) {
  RunPresenter presenter([](const io::Project&, RunControl&) {
    RunOutcome out;
    out.error =
        Error{ErrorCode::kInfeasible, "motion.T = 1 s is not shorter than the move", "motion.T"};
    return out;
  });
  QSignalSpy failed(&presenter, &RunPresenter::runFailed);
  presenter.runNow(io::defaultProject());
  ASSERT_TRUE(waitFor([&] { return failed.count() == 1; }));
  EXPECT_EQ(failed.at(0).at(1).toString(), "motion.T");
}

TEST(RunPresenter, TheFieldComesFromTheErrorNotItsText) {
  // A message that starts with a key but carries no field (a numerical failure) marks nothing;
  // a field the table does not show (a table entry of a multi axis) neither.
  RunPresenter presenter([](const io::Project&, RunControl&) {
    RunOutcome out;
    out.error = Error{ErrorCode::kNotConverged, "drive.K_L: the belt model's poles diverged"};
    return out;
  });
  QSignalSpy failed(&presenter, &RunPresenter::runFailed);
  presenter.runNow(io::defaultProject());
  ASSERT_TRUE(waitFor([&] { return failed.count() == 1; }));
  EXPECT_EQ(failed.at(0).at(1).toString(), "");
  EXPECT_EQ(
      markedField(io::ProjectKind::kBelt, Error{ErrorCode::kInvalidArgument, "", "drive.K_L"}),
      "drive.K_L");
  EXPECT_EQ(markedField(io::ProjectKind::kBelt, Error{ErrorCode::kInvalidArgument, "", "arm.E"}),
            "");
}

TEST(RunPresenter, CancelStopsTheRunAndDropsItsResult) {
  QSemaphore started, release;
  std::atomic<bool> saw_cancel{false};
  RunPresenter presenter([&](const io::Project& p, RunControl& control) {
    started.release();
    release.acquire();
    saw_cancel = control.cancel.load();
    return fakeRun(p);
  });
  QSignalSpy ready(&presenter, &RunPresenter::beltRunReady);
  presenter.runNow(io::defaultProject());
  started.acquire();
  EXPECT_TRUE(presenter.isBusy());
  presenter.cancel();
  EXPECT_FALSE(presenter.isBusy());
  release.release();
  ASSERT_TRUE(waitFor([&] { return presenter.droppedResults() == 1; }));
  EXPECT_TRUE(saw_cancel.load());
  EXPECT_EQ(ready.count(), 0);
}

}  // namespace
}  // namespace flexteach::ui
