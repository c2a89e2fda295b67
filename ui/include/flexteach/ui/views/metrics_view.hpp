#pragma once
// The metrics panel: a tree of sections (model, motion, spikes, load, accuracy, warnings) with
// value and unit columns and an icon per severity. Passive: it shows the report it is given.

#include <vector>

#include <QWidget>

#include "flexteach/ui/presenters/belt_view_model.hpp"

class QTreeWidget;
class QTreeWidgetItem;
class QLabel;

namespace flexteach::ui {

class MetricsView : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsView(QWidget* parent = nullptr);
  // A report with the same rows as the shown one (an edit's re-run) only updates the values, so
  // the tree keeps its expanded sections and scroll position.
  void setReport(const MetricsReport& report);
  // A run failed: the last report stays, marked as outdated, with the message above it.
  void setProblem(const QString& message);
  [[nodiscard]] const MetricsReport& report() const { return report_; }
  [[nodiscard]] QTreeWidget* tree() const { return tree_; }

 signals:
  void copyRequested();

 private:
  void rebuild();
  QLabel* problem_;
  QTreeWidget* tree_;
  MetricsReport report_;
  std::vector<QTreeWidgetItem*> items_;  // one per report row
};

}  // namespace flexteach::ui
