#pragma once
// What the belt preview shows, built from one pipeline::BeltRun: the plot spec (series taken
// from the run as they are) and the metrics report. Qt value types only, no widgets.

#include <vector>

#include <QString>

#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

enum class Severity { kInfo, kGood, kWarning, kError };

struct MetricRow {
  QString section;
  QString name;
  QString value;
  QString unit;
  QString tooltip;
  Severity severity = Severity::kInfo;
};

struct MetricsReport {
  QString title;
  std::vector<MetricRow> rows;
  QString summary;  // one line for the status bar
};

// Panels: position, velocity (spike markers on the motor), belt stretch rate θ̇_M − θ̇_L (where
// the spikes are measured), acceleration, load error, torque (hidden at first).
PlotSpec beltPlotSpec(const pipeline::BeltRun& run);
MetricsReport beltMetricsReport(const pipeline::BeltRun& run);

// Plain text for the clipboard: one "section / name = value unit" line per row.
QString metricsText(const MetricsReport& report);

// Number formatting shared by the reports.
QString formatQuantity(double value, int digits = 5);
QString formatTimeMs(double seconds);

}  // namespace flexteach::ui
