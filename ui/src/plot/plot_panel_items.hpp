#pragma once
// Private parts of the PlotPanel: what one stacked panel consists of, and the theme colours.
#include <vector>

#include <qcustomplot.h>
#include <QColor>
#include <QPalette>

#include "flexteach/ui/plot/plot_panel.hpp"

namespace flexteach::ui {

struct PlotPanel::PanelItems {
  const PlotPanelSpec* spec = nullptr;
  QCPAxisRect* rect = nullptr;
  std::vector<std::pair<const PlotSeries*, QCPGraph*>> graphs;
  std::vector<QCPItemTracer*> markers;
  std::vector<QCPItemText*> labels;
  std::vector<QCPItemStraightLine*> vlines;  // PlotSpec::vlines, in order
  std::vector<QCPItemText*> vlabels;         // their labels (top panel only)
  QCPItemStraightLine* cursor_line = nullptr;
  QCPItemText* readout = nullptr;
};

namespace plot_detail {

struct Theme {
  bool dark = false;
  QColor background, text, grid, zero, readout_bg;
};
Theme themeOf(const QPalette& palette);
// A series colour adapted to the background (lighter on a dark one).
QColor adapt(const QColor& color, const Theme& theme);
QIcon lineIcon(const SeriesStyle& style, const Theme& theme);
void styleAxis(QCPAxis* axis, const Theme& theme);
// Whether b draws the same panels, series and styles as a (only data and markers may differ),
// so that a PlotPanel can replace the data in place.
bool sameLayout(const PlotSpec& a, const PlotSpec& b);
// The sample of `x` nearest to t (x ascending), or -1 when x is empty.
qsizetype nearestIndex(const QVector<double>& x, double t);

}  // namespace plot_detail
}  // namespace flexteach::ui
