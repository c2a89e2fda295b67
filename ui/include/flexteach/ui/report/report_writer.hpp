#pragma once
// The commissioning report: a paginated A4 PDF that documents the run on screen — title block,
// the parameter table with units, the metrics and warnings, the plots (drawn by the PlotPanel as
// vector graphics), the measured-vs-simulated comparison and the exports when known.
//
// reportContent() gathers what the report says (the core computed it, the presenters formatted
// it: no computation here); writeReport() lays it out and paints it with QPdfWriter + QPainter.
// Text is real text (the PDF engine embeds the font subsets), every page carries its number.

#include <optional>
#include <utility>
#include <vector>

#include <QDateTime>
#include <QString>
#include <QStringList>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::ui {

struct PlotOverlay;

// A Bode page of the report: the model's Bode plot, or a measured FRF with the fit.
struct ReportBode {
  QString title;
  QString summary;
  PlotSpec spec;
};

// What the report documents.
struct ReportInput {
  io::Project project;
  RunOutcome run;       // the run on screen (belt or arm; none: the report says so)
  QString comparison;   // the experiment log's comparison text, "" when none
  QStringList exports;  // one line per export made from this run, empty when none
  const std::vector<PlotOverlay>* overlays = nullptr;  // log curves drawn over the run
  QDateTime created = QDateTime::currentDateTimeUtc();
  // Bode pages (the presenters computed them: the model's, and the measured FRF with its fit
  // when one is shown); empty: none.
  std::vector<ReportBode> bode;
};

// One row of the parameter table, every value as the parameter panel shows it.
struct ReportParamRow {
  QString group;
  QString name;
  QString symbol;  // rich text ("J<sub>L</sub>")
  QString value;   // formatValue(), the choice's label, or "not set"
  QString unit;    // "" for dimensionless and choices
  QString def;     // the default the core fills in when the key is missing
  bool is_default = false;
  QString key;  // JSON path
};

struct ReportContent {
  QString project_name;
  std::vector<std::pair<QString, QString>> info;  // title block: label → value
  QString notes;
  std::vector<ReportParamRow> params;
  MetricsReport metrics;  // empty rows when there is no run
  PlotSpec plots;         // every panel (also those hidden on screen)
  QString problem;        // why there is no run ("" when there is one)
  QString comparison;
  QStringList exports;
  std::vector<ReportBode> bode;  // one page each, after the response pages
};

// Plot panels drawn per page, so that none is squeezed: three, or four on the last page rather
// than one alone.
inline constexpr int kReportPanelsPerPage = 3;
// The panels of each plot page: [first, last) indices into the spec's panels.
std::vector<std::pair<std::size_t, std::size_t>> reportPlotPages(std::size_t panels);

// The value of a field as the parameter panel shows it.
QString reportParamValue(const ParamMeta& meta, const io::Project& project);
ReportContent reportContent(const ReportInput& input);
// The report's page with the model's Bode plot (presenters/bode_view_model.hpp's modelBode),
// empty when the project has no model response to show. The GUI's report adds it to every
// single-axis report.
std::optional<ReportBode> modelBodePage(const io::Project& project);

// Paints the PDF (A4 portrait) in memory and writes it to `path` with
// common::writeFileAtomically (a full disk leaves an old report intact); returns the number of
// pages. Errors: kIo naming the file and the cause when it cannot be painted or written.
Result<int> writeReport(const ReportContent& content, const QString& path);

}  // namespace flexteach::ui
