#pragma once
// A comparison dialog (input shapers, trapezoid vs S-curve): optional settings on top, the table
// (read-only, copyable), the plot (the one plot component), a note and a status line, and the
// buttons Copy and Close plus whatever actions the controller adds. Passive: it shows what it is
// given and reports clicks.

#include <QDialog>

#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/comparison_table.hpp"

class QDialogButtonBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QVBoxLayout;

namespace flexteach::ui {

class PlotPanel;

class ComparisonDialog : public QDialog {
  Q_OBJECT
 public:
  // `plot_name`: the plot panel's object name (tests find it by name).
  ComparisonDialog(const QString& object_name, const QString& plot_name, QWidget* parent);

  void setSettings(QWidget* settings);  // shown above the table; the dialog owns it
  void showTable(const ComparisonTable& table);
  void showPlot(PlotSpec spec);
  void setStatus(const QString& text);
  QPushButton* addAction(const QString& text);  // next to Copy

  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] PlotPanel* plot() const { return plot_; }
  [[nodiscard]] QString tableText() const { return comparisonTableText(shown_); }
  [[nodiscard]] QString status() const;

 private:
  QVBoxLayout* layout_;
  QLabel *title_, *note_, *status_;
  QTableWidget* table_;
  PlotPanel* plot_;
  QDialogButtonBox* buttons_;
  ComparisonTable shown_;
};

}  // namespace flexteach::ui
