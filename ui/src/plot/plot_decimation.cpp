#include "plot_decimation.hpp"

#include "plot_panel_items.hpp"

#include <algorithm>
#include <cmath>

namespace flexteach::ui::plot_detail {

bool isAscending(const QVector<double>& x) {
  if (x.isEmpty()) return false;
  if (!std::isfinite(x.front()) || !std::isfinite(x.back())) return false;
  return std::is_sorted(x.begin(), x.end());
}

XyData decimateMinMax(const QVector<double>& x, const QVector<double>& y, double x_lo, double x_hi,
                      int columns) {
  Q_ASSERT(x.size() == y.size() && columns >= 1);
  XyData out;
  const qsizetype n = x.size();
  if (n == 0) return out;
  // One sample either side of the range, so the line is drawn up to the axis ends.
  qsizetype first = std::lower_bound(x.begin(), x.end(), x_lo) - x.begin();
  qsizetype last = std::upper_bound(x.begin(), x.end(), x_hi) - x.begin();  // one past
  first = std::max<qsizetype>(0, first - 1);
  last = std::min(n, last + 1);
  out.x.reserve(4 * columns + 4);
  out.y.reserve(4 * columns + 4);
  const double width = x_hi > x_lo ? (x_hi - x_lo) / columns : 1.0;
  auto push = [&](qsizetype i) {
    if (!out.x.isEmpty() && out.x.back() == x[i] && out.y.back() == y[i]) return;
    out.x.push_back(x[i]);
    out.y.push_back(y[i]);
  };
  qsizetype i = first;
  while (i < last) {
    // The column of sample i; samples outside [x_lo, x_hi] are columns of their own.
    const double c = std::floor((x[i] - x_lo) / width);
    qsizetype j = i + 1;
    qsizetype lo = i, hi = i;
    bool nan = std::isnan(y[i]);
    while (j < last && std::floor((x[j] - x_lo) / width) == c) {
      if (std::isnan(y[j])) {
        nan = true;
      } else if (std::isnan(y[lo]) || y[j] < y[lo]) {
        lo = j;
      } else if (std::isnan(y[hi]) || y[j] > y[hi]) {
        hi = j;
      }
      ++j;
    }
    if (nan) {
      // A gap inside the column: keep every sample so the gap stays where it is (rare).
      for (qsizetype k = i; k < j; ++k) push(k);
    } else {
      push(i);
      push(std::min(lo, hi));
      push(std::max(lo, hi));
      push(j - 1);
    }
    i = j;
  }
  return out;
}

}  // namespace flexteach::ui::plot_detail

namespace flexteach::ui {

void PlotPanel::setGraphData(QCPGraph* graph, const PlotSeries& series) {
  if (series.x.size() <= plot_detail::kDecimateAbove || !plot_detail::isAscending(series.x)) {
    graph->setData(series.x, series.y, true);
    return;
  }
  // The visible range once the panel has one (a re-run keeps the user's zoom), else all of it.
  QCPRange view = graph->keyAxis()->range();
  if (!user_view_ || view.size() <= 0) view = QCPRange(series.x.front(), series.x.back());
  const auto reduced = plot_detail::decimateMinMax(series.x, series.y, view.lower, view.upper,
                                                   plot_detail::kDecimationColumns);
  graph->setData(reduced.x, reduced.y, true);
}

void PlotPanel::redecimate() {
  bool any = false;
  for (auto* p : panels_) {
    const QCPRange view = p->rect->axis(QCPAxis::atBottom)->range();
    for (const auto& [series, graph] : p->graphs) {
      if (series->x.size() <= plot_detail::kDecimateAbove || !plot_detail::isAscending(series->x))
        continue;
      const auto reduced = plot_detail::decimateMinMax(series->x, series->y, view.lower, view.upper,
                                                       plot_detail::kDecimationColumns);
      graph->setData(reduced.x, reduced.y, true);
      any = true;
    }
  }
  if (any) plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace flexteach::ui
