#pragma once
// The plot component: stacked, time-linked panels drawn with QCustomPlot from a PlotSpec, a
// legend bar whose entries show or hide series groups, zoom (wheel: time; Ctrl+wheel: value) and
// pan (drag), reset view (double-click or button), a cursor with the values of every visible
// series at one time, spike markers whose labels avoid each other, PNG/PDF export. It is the
// only code that creates QCustomPlot graphs. Small windows: the legend is one row that scrolls
// sideways, and each panel keeps at least kMinPanelHeight pixels, the plot scrolling vertically
// when the panels do not fit (a 1024×700 laptop, an HMI panel).

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "flexteach/ui/plot/plot_spec.hpp"

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemText;
class QCPItemStraightLine;
class QCPItemTracer;
class QFont;
class QHBoxLayout;
class QLabel;
class QMouseEvent;
class QScrollArea;
class QTimer;
class QToolButton;

namespace flexteach::ui {

namespace plot_detail {
struct Theme;
}

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotPanel(QWidget* parent = nullptr);
  ~PlotPanel() override;

  // Draws `spec`. The view (zoom) is kept when the user has zoomed and the panels are the same,
  // so that an edit can be compared at the same place; otherwise the axes fit the data.
  void setSpec(PlotSpec spec);
  void clear();
  [[nodiscard]] const PlotSpec& spec() const { return spec_; }

  void setGroupVisible(const QString& group, bool visible);
  [[nodiscard]] bool isGroupVisible(const QString& group) const;
  void setPanelVisible(const QString& panel, bool visible);
  [[nodiscard]] bool isPanelVisible(const QString& panel) const;
  void resetView();

  // The cursor readout at time t (as the mouse sets it); nullopt hides it. It is hidden when the
  // mouse leaves the plot and when clear() starts another project.
  void setCursorTime(std::optional<double> t);
  [[nodiscard]] QString readoutText() const;  // all visible series at the cursor

  // Whether the last setSpec drew a draft frame (an edit's re-run of the same panels, drawn with
  // 1-pixel pens); the real pens follow kQualityDelayMs after the last setSpec, and before an
  // export.
  [[nodiscard]] bool isDraft() const { return draft_; }
  static constexpr int kQualityDelayMs = 250;
  void finishDraft();  // redraws a draft with the real pens now (exports and screenshots do)

  bool exportPng(const QString& path, int width, int height);
  bool exportPdf(const QString& path, int width, int height);

  // For tests: the series a graph plots (x, y), the points QCustomPlot holds for it (the same
  // for a short series, its min/max reduction for a long one), and the markers of a panel.
  [[nodiscard]] std::optional<std::pair<QVector<double>, QVector<double>>> graphData(
      const QString& panel, const QString& series) const;
  [[nodiscard]] std::optional<std::pair<QVector<double>, QVector<double>>> drawnData(
      const QString& panel, const QString& series) const;
  [[nodiscard]] std::vector<std::pair<double, double>> markerPositions(const QString& panel) const;
  // The vertical lines drawn in a panel (x) and the labels shown (top panel only).
  [[nodiscard]] std::vector<double> vlinePositions(const QString& panel) const;
  [[nodiscard]] QStringList vlineLabels() const;
  [[nodiscard]] std::pair<double, double> timeRange() const;
  [[nodiscard]] QCustomPlot* plot() const { return plot_; }
  // The scroll areas of the plot and of the legend (tests: what is visible at a window size).
  [[nodiscard]] QScrollArea* plotScroll() const { return plot_scroll_; }
  [[nodiscard]] QScrollArea* legendScroll() const { return legend_scroll_; }
  [[nodiscard]] std::vector<QToolButton*> legendButtons() const;
  // Height in pixels of each visible panel's axis rect, top to bottom.
  [[nodiscard]] std::vector<int> panelHeights() const;
  static constexpr int kMinPanelHeight = 110;       // px per panel, axis labels included
  static constexpr double kTickSpacingLines = 2.2;  // y tick labels at least this many lines apart

 signals:
  void cursorMoved(double t);

 protected:
  void changeEvent(QEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;  // the mouse leaving the plot

 private:
  struct PanelItems;
  void rebuild();
  // The same layout again (an edit's re-run): the graphs' data and the markers are replaced in
  // place, so axis rects, graphs and labels are not recreated.
  void refreshData();
  // The graph's data: the series itself, or its min/max reduction over the visible x range when
  // it is long (plot_decimation.hpp). redecimate() redoes the reduction after a zoom or pan.
  void setGraphData(QCPGraph* graph, const PlotSeries& series);
  void redecimate();
  void addMarkers(PanelItems* items);
  void removeMarkers(PanelItems* items);
  void addVLines(PanelItems* items, bool with_labels);  // plot_panel_vlines.cpp
  void styleVLines(PanelItems* items, const plot_detail::Theme& theme);
  [[nodiscard]] QFont markerFont() const;
  void fitView();  // the axes fit the data, without a replot
  void updateGraphVisibility();
  void updateCursorItems();
  void rebuildLegend();
  void applyTheme();
  void layoutMarkerLabels();
  void fitTickCounts();  // y tick count from each panel's height
  void linkTimeAxes(QCPAxisRect* source);
  void onMouseMove(QMouseEvent* event);
  [[nodiscard]] QString panelReadout(const PanelItems& panel, double t) const;

  void updatePlotMinimumHeight();

  QCustomPlot* plot_;
  QScrollArea* plot_scroll_;
  QScrollArea* legend_scroll_;
  QWidget* legend_bar_;
  QHBoxLayout* legend_layout_;
  QLabel* cursor_label_;
  PlotSpec spec_;
  std::vector<PanelItems*> panels_;
  std::map<QString, bool> group_visible_;
  std::map<QString, bool> panel_visible_;
  std::map<QString, QToolButton*> legend_buttons_;
  std::optional<double> cursor_;
  bool user_view_ = false;  // the user zoomed or panned since the last fit
  bool syncing_ = false;
  bool draft_ = false;
  QTimer* quality_timer_ = nullptr;
  QTimer* decimate_timer_ = nullptr;  // a zoom or pan of a reduced series, coalesced
};

}  // namespace flexteach::ui
