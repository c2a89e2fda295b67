#pragma once
// What a plot hands QCustomPlot of a long series: at most what the pixels can show. A 1e7-sample
// run would otherwise be copied into every graph (16 B a point, 25 series: 4 GB, the --report
// crash of issue 18) and walked on every frame. Min/max per pixel column (the "M4" reduction:
// first, min, max and last sample of each column, in their order) draws the same line as the full
// data at that width: every extreme and every column's ends are kept.
#include <QVector>

namespace flexteach::ui::plot_detail {

// Series up to this many samples are drawn as they are (every plot of an ordinary run).
inline constexpr qsizetype kDecimateAbove = 16384;
// Columns of the visible x range: a 4K screen's width, so the reduction is invisible at any
// window size (≤ 4 points each).
inline constexpr int kDecimationColumns = 4096;

struct XyData {
  QVector<double> x, y;
};

// Whether x is non-decreasing (and finite at the ends): only such series are reduced.
bool isAscending(const QVector<double>& x);

// The M4 reduction of (x, y) over [x_lo, x_hi] in `columns` equal columns, plus the sample just
// outside each end so the line runs to the edge. x ascending, x.size() == y.size(), columns >= 1.
// NaN samples are kept (they break the line, as in the full data).
XyData decimateMinMax(const QVector<double>& x, const QVector<double>& y, double x_lo, double x_hi,
                      int columns);

}  // namespace flexteach::ui::plot_detail
