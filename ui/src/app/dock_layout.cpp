#include "flexteach/ui/app/dock_layout.hpp"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>

namespace flexteach::ui {

namespace {
constexpr int kRightWidth = 390;    // px, the Metrics dock beside the plots
constexpr int kSideWidth = 360;     // px, the tabbed docks (clamped to Parameters' minimum)
constexpr int kBottomHeight = 190;  // px, the Experiments dock under them
}  // namespace

DockLayout::DockLayout(QMainWindow* main, QDockWidget* side, QDockWidget* right,
                       QDockWidget* bottom)
    : QObject(main), main_(main), side_(side), right_(right), bottom_(bottom) {
  main_->installEventFilter(this);
}

bool DockLayout::eventFilter(QObject* watched, QEvent* event) {
  if (watched == main_ && event->type() == QEvent::Resize) update();
  return QObject::eventFilter(watched, event);
}

void DockLayout::sync() {
  const auto tabs = main_->tabifiedDockWidgets(side_);
  narrow_ = tabs.contains(right_);
  low_ = tabs.contains(bottom_);
  update();
}

void DockLayout::update() {
  const bool narrow = main_->width() < kCompactWidth;
  const bool low = main_->height() < kCompactHeight;
  bool changed = false;
  if (narrow != narrow_ && !right_->isFloating()) {
    if (narrow) {
      main_->tabifyDockWidget(side_, right_);
    } else {
      main_->addDockWidget(Qt::RightDockWidgetArea, right_);
      main_->resizeDocks({right_}, {kRightWidth}, Qt::Horizontal);
    }
    changed = true;
  }
  narrow_ = narrow;
  if (low != low_ && !bottom_->isFloating()) {
    if (low) {
      main_->tabifyDockWidget(side_, bottom_);
    } else {
      main_->addDockWidget(Qt::BottomDockWidgetArea, bottom_);
      main_->resizeDocks({bottom_}, {kBottomHeight}, Qt::Vertical);
    }
    changed = true;
  }
  low_ = low;
  if (changed) {
    // A tab group takes its widest member's width (the Metrics tree's): give the plots the rest.
    if (narrow_ || low_) main_->resizeDocks({side_}, {kSideWidth}, Qt::Horizontal);
    side_->raise();  // the parameters stay the visible tab
  }
}

}  // namespace flexteach::ui
