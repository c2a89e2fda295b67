#pragma once
// What the plot component draws: stacked panels sharing one x axis (time, or a log frequency
// axis for Bode plots), each with series and markers, and vertical lines across all panels.
// Presenters build a PlotSpec from a run; the PlotPanel only draws it.

#include <optional>
#include <utility>
#include <vector>

#include <QColor>
#include <QString>
#include <QVector>

namespace flexteach::ui {

struct SeriesStyle {
  QColor color;
  Qt::PenStyle pen = Qt::SolidLine;
  double width = 1.6;
};

struct PlotSeries {
  QString id;     // unique within its panel ("motor_vel")
  QString group;  // legend entry that shows/hides it ("motor")
  QString name;   // for the cursor readout ("ω_M")
  QVector<double> x, y;
  SeriesStyle style;
};

// A marked point (a velocity spike) with its label.
struct PlotMarker {
  double x = 0.0, y = 0.0;
  QString label;  // may hold several lines
  QColor color;
};

struct PlotPanelSpec {
  QString id;       // "velocity"
  QString y_label;  // with its unit: "velocity [rad/s]"
  QString unit;     // for the readout: "rad/s"
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  bool visible = true;
  QString y_short;     // shown instead of y_label when the panel is too short for it ("θ [rad]")
  bool y_log = false;  // logarithmic value axis (values must be > 0)
  // A fixed value range (a coherence 0 … 1) instead of fitting the data on reset.
  std::optional<std::pair<double, double>> y_range{};
};

// A vertical line across every panel at x (a resonance frequency), labelled in the top panel.
struct PlotVLine {
  double x = 0.0;
  QString label;
  QColor color;
  Qt::PenStyle pen = Qt::DashLine;
};

struct LegendEntry {
  QString group;
  QString label;
  SeriesStyle style;
  bool visible = true;  // initially shown
};

struct PlotSpec {
  QString x_label;     // "time t [s]"
  bool x_log = false;  // logarithmic shared x axis (values must be > 0)
  std::vector<PlotPanelSpec> panels;
  std::vector<LegendEntry> legend;
  std::vector<PlotVLine> vlines;
};

}  // namespace flexteach::ui
