#pragma once
// The main window's docks on a small screen: below kCompactWidth the Metrics dock becomes a tab
// next to Parameters, below kCompactHeight the Experiments dock too, so the plots get the width
// and height (a 1024×700 laptop or HMI panel gave them ~250×270 px). Growing the window past a
// threshold puts the dock back where it was. Docks the user floats are left alone.

#include <QObject>

class QDockWidget;
class QMainWindow;

namespace flexteach::ui {

class DockLayout : public QObject {
  Q_OBJECT
 public:
  static constexpr int kCompactWidth = 1280;  // px of the window
  static constexpr int kCompactHeight = 800;

  // `main` (the docks' window) is watched for resizes; `side` is the dock the others join.
  DockLayout(QMainWindow* main, QDockWidget* side, QDockWidget* right, QDockWidget* bottom);

  [[nodiscard]] bool narrow() const { return narrow_; }
  [[nodiscard]] bool low() const { return low_; }
  // Applies the arrangement for the window's current size (also done on every resize).
  void update();
  // Takes the docks' current arrangement as the state (after QMainWindow::restoreState: a
  // window closed small and reopened large gets its docks back beside the plots).
  void sync();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QMainWindow* main_;
  QDockWidget* side_;
  QDockWidget* right_;
  QDockWidget* bottom_;
  bool narrow_ = false, low_ = false;
};

}  // namespace flexteach::ui
