#pragma once
// Input shaping vs feed-forward (pipeline/compare_shapers.hpp) as the table the GUI shows: one
// row per method, every figure with its unit.

#include <QString>
#include <QStringList>
#include <vector>

#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

struct ShaperTable {
  QString title;        // "Belt mode 389.27 Hz, ζ 0.0202; settling to 0.0001 rad"
  QStringList headers;  // with units
  std::vector<QStringList> rows;
  QString note;  // how to read it
};

ShaperTable shaperTable(const pipeline::ShaperComparison& comparison);
QString shaperTableText(const ShaperTable& table);  // tab-separated, for the clipboard

// The robustness curves: residual vibration (log axis) against the K_L error for every method,
// with the band threshold (threshold_ratio × the uncompensated residual on the same plant).
PlotSpec shaperRobustnessPlot(const pipeline::ShaperComparison& comparison);

}  // namespace flexteach::ui
