#pragma once
// Support for the offscreen GUI tests: waiting for a condition while the event loop runs, and
// saving a widget's picture for the README.
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QTest>
#include <QWidget>
#include <functional>

#include "flexteach/ui/plot/plot_panel.hpp"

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

// Saves `w` as FLEXTEACH_SHOT_DIR/name when that variable is set (docs/screenshots are made so).
inline void saveShot(QWidget* w, const char* name) {
  const QString dir = qEnvironmentVariable("FLEXTEACH_SHOT_DIR");
  if (dir.isEmpty()) return;
  for (int i = 0; i < 5; ++i) QCoreApplication::processEvents();        // the legend's flow layout
  for (PlotPanel* p : w->findChildren<PlotPanel*>()) p->finishDraft();  // the real pens
  w->grab().save(dir + QLatin1Char('/') + QLatin1String(name));
}

}  // namespace flexteach::ui::test
