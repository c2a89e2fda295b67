#pragma once
// Support for the offscreen GUI tests: waiting for a condition while the event loop runs.
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QTest>
#include <functional>

namespace flexteach::ui::test {

// Processes events until `done` holds or `timeout_ms` passed; returns whether it holds.
inline bool waitFor(const std::function<bool()>& done, int timeout_ms = 20000) {
  QDeadlineTimer deadline(timeout_ms);
  while (!done()) {
    if (deadline.hasExpired()) return false;
    QTest::qWait(5);
  }
  return true;
}

}  // namespace flexteach::ui::test
