// The commissioning report's layout and painting: A4 pages at 96 px/in (one unit is a screen
// pixel, so the plots look as on screen), laid out twice — once to count the pages, once to
// paint them with "Page n of N" in the footer.
#include <qcustomplot.h>
#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/common/version.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/report/report_writer.hpp"
#include "report_pages.hpp"

namespace flexteach::ui {

namespace {

using namespace report_detail;  // NOLINT(google-build-using-namespace): one file's helpers

void titleBlock(Pages& pg, const ReportContent& c) {
  const Fonts& f = pg.fonts();
  pg.paragraph(f.small, QStringLiteral("COMMISSIONING REPORT"), kMuted, 1);
  pg.paragraph(f.title, c.project_name, kInk, 6);
  const std::vector<Column> cols = {{0.22}, {0.78}};
  for (const auto& [label, value] : c.info) {
    if (label == QStringLiteral("Project")) continue;  // the title
    pg.row(cols, {label, value}, f.body);
  }
  pg.row(cols, {QStringLiteral("Notes"), c.notes.isEmpty() ? QStringLiteral("—") : c.notes},
         f.body);
  pg.rule();
}

// The default column: the default where the value differs from it, else a mark.
QString defaultCell(const ReportParamRow& r) { return r.is_default ? QStringLiteral("•") : r.def; }

void parameterTable(Pages& pg, const ReportContent& c) {
  const Fonts& f = pg.fonts();
  pg.heading(QStringLiteral("Parameters"));
  pg.paragraph(f.small,
               QStringLiteral("Every value as entered (SI units). “Default” is what the core "
                              "fills in when the key is missing from the project file; • marks a "
                              "value equal to its default."),
               kMuted, 4);
  // Values, units, defaults and keys never wrap: their columns are as wide as their widest
  // entry; the names take the rest and wrap between words.
  const QFontMetricsF body = pg.metrics(f.body);
  const QFontMetricsF bold = pg.metrics(f.bold);
  const QFontMetricsF small = pg.metrics(f.small);
  double value_w = bold.horizontalAdvance(QStringLiteral("value"));
  double unit_w = bold.horizontalAdvance(QStringLiteral("unit"));
  double def_w = bold.horizontalAdvance(QStringLiteral("default"));
  double key_w = bold.horizontalAdvance(QStringLiteral("JSON key"));
  for (const ReportParamRow& r : c.params) {
    value_w = std::max(value_w, body.horizontalAdvance(r.value));
    unit_w = std::max(unit_w, body.horizontalAdvance(r.unit));
    def_w = std::max(def_w, body.horizontalAdvance(defaultCell(r)));
    key_w = std::max(key_w, small.horizontalAdvance(r.key));
  }
  const double pad = 8.0, w = pg.width();
  auto share = [&](double px) { return (px + pad) / w; };
  const double symbol = 0.075;
  const double rest = 1.0 - symbol - share(value_w) - share(unit_w) - share(def_w) - share(key_w);
  const std::vector<Column> cols = {
      {std::max(rest, 0.12)},           {symbol, Qt::AlignLeft, true},
      {share(value_w), Qt::AlignRight}, {share(unit_w)},
      {share(def_w), Qt::AlignRight},   {share(key_w), Qt::AlignLeft, false, true}};
  QString group;
  bool shade = false;
  for (const ReportParamRow& r : c.params) {
    if (r.group != group) {
      group = r.group;
      pg.need(40);
      pg.skip(3);
      pg.row(cols,
             {group, QString(), QStringLiteral("value"), QStringLiteral("unit"),
              QStringLiteral("default"), QStringLiteral("JSON key")},
             f.bold, false, kInk);
      pg.rule();
      shade = false;
    }
    pg.row(cols, {r.name, r.symbol, r.value, r.unit, defaultCell(r), r.key}, f.body, shade);
    shade = !shade;
  }
}

QColor severityColor(Severity s) {
  switch (s) {
    case Severity::kWarning:
      return kWarn;
    case Severity::kError:
      return kError;
    case Severity::kGood:
      return kGood;
    case Severity::kInfo:
      break;
  }
  return kInk;
}

void metricsTable(Pages& pg, const ReportContent& c) {
  const Fonts& f = pg.fonts();
  pg.heading(QStringLiteral("Metrics"));
  if (c.metrics.rows.empty()) {
    pg.paragraph(f.body, c.problem, kError);
    return;
  }
  const QFontMetricsF body = pg.metrics(f.body);
  double value_w = 0, unit_w = 0;
  for (const MetricRow& r : c.metrics.rows) {
    if (r.section == QStringLiteral("Warnings")) continue;
    value_w = std::max(value_w, body.horizontalAdvance(r.value));
    unit_w = std::max(unit_w, body.horizontalAdvance(r.unit));
  }
  const double value_share = std::min(0.6, (value_w + 8) / pg.width());
  const double unit_share = std::max(0.1, (unit_w + 8) / pg.width());
  const std::vector<Column> cols = {
      {1.0 - value_share - unit_share}, {value_share, Qt::AlignRight}, {unit_share}};
  const std::vector<Column> wide = {{0.04}, {0.96}};
  QString section;
  bool shade = false;
  for (const MetricRow& r : c.metrics.rows) {
    if (r.section != section) {
      section = r.section;
      pg.need(36);
      pg.skip(4);
      pg.row(cols, {section, QString(), QString()}, f.bold);
      pg.rule();
      shade = false;
    }
    const bool warning_row = r.section == QStringLiteral("Warnings");
    if (warning_row) {
      const QString mark =
          r.severity == Severity::kGood ? QStringLiteral("✓") : QStringLiteral("⚠");
      const QString what =
          r.value.isEmpty() ? r.name : QStringLiteral("%1 (%2)").arg(r.value, r.name);
      pg.row(wide, {mark, what}, f.body, shade, severityColor(r.severity));
    } else {
      pg.row(cols, {r.name, r.value, r.unit == QStringLiteral("1") ? QString() : r.unit}, f.body,
             shade, r.severity == Severity::kGood ? kInk : severityColor(r.severity));
    }
    shade = !shade;
  }
}

// The legend entries as line samples with their labels, wrapped over the width.
double legend(Pages& pg, const PlotSpec& spec, bool paint) {
  const Fonts& f = pg.fonts();
  const QFontMetricsF fm = pg.metrics(f.small);
  double x = 0, y = 0;
  const double line_h = fm.height() + 4;
  for (const LegendEntry& e : spec.legend) {
    if (!e.visible) continue;
    const double w = 26 + fm.horizontalAdvance(e.label) + 14;
    if (x > 0 && x + w > pg.width()) {
      x = 0;
      y += line_h;
    }
    if (paint && pg.painter()) {
      QCPPainter* p = pg.painter();
      const double cy = pg.y() + y + line_h / 2;
      p->setPen(QPen(e.style.color, e.style.width, e.style.pen));
      p->drawLine(QPointF(pg.left() + x, cy), QPointF(pg.left() + x + 22, cy));
      pg.text(QRectF(pg.left() + x + 26, pg.y() + y + 2, w, line_h), f.small, e.label, kInk);
    }
    x += w;
  }
  return y + line_h + 4;
}

// Draws the plot at the page's position, pg.width() × h. The plot adapts its labels to the panel
// height after its layout: it is laid out once at this size (into a scratch image) first, so that
// the margins fit the labels drawn.
void drawPlot(Pages& pg, PlotPanel& panel, double h) {
  QImage scratch(int(pg.width()), int(h), QImage::Format_ARGB32_Premultiplied);
  scratch.setDotsPerMeterX(int(std::lround(kDpi / 0.0254)));
  scratch.setDotsPerMeterY(int(std::lround(kDpi / 0.0254)));
  {
    QCPPainter layout_pass(&scratch);
    panel.plot()->toPainter(&layout_pass, int(pg.width()), int(h));
  }
  QCPPainter* p = pg.painter();
  p->save();
  p->translate(pg.left(), pg.y());
  panel.plot()->toPainter(p, int(pg.width()), int(h));
  p->restore();
}

// The plot pages, drawn by a PlotPanel as vectors; every panel has the same height.
void plotPages(Pages& pg, const ReportContent& c, PlotPanel* panel) {
  const auto& panels = c.plots.panels;
  const auto groups = reportPlotPages(panels.size());
  std::size_t most = 1;
  for (const auto& [first, last] : groups) most = std::max(most, last - first);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    pg.newPage();
    pg.heading(groups.size() > 1
                   ? QStringLiteral("Response (%1 of %2)").arg(g + 1).arg(groups.size())
                   : QStringLiteral("Response"));
    const double legend_h = legend(pg, c.plots, false);
    legend(pg, c.plots, true);
    pg.skip(legend_h);
    const auto [first, last] = groups[g];
    const double per_panel = (pg.remaining() - 4) / double(most);
    const double h = per_panel * double(last - first);
    if (panel && pg.painter()) {
      for (std::size_t i = 0; i < panels.size(); ++i) {
        panel->setPanelVisible(panels[i].id, i >= first && i < last);
      }
      drawPlot(pg, *panel, h);
    }
    pg.skip(h);
  }
}

// One page per Bode plot: heading, summary, legend, the panels over the rest of the page.
void bodePages(Pages& pg, const ReportContent& c, const std::vector<PlotPanel*>& panels) {
  for (std::size_t i = 0; i < c.bode.size(); ++i) {
    const ReportBode& b = c.bode[i];
    pg.newPage();
    pg.heading(b.title);
    pg.paragraph(pg.fonts().body, b.summary);
    const double legend_h = legend(pg, b.spec, false);
    legend(pg, b.spec, true);
    pg.skip(legend_h);
    const double h = std::min(pg.remaining() - 4, 0.75 * pg.width());
    PlotPanel* panel = i < panels.size() ? panels[i] : nullptr;
    if (panel && pg.painter()) {
      drawPlot(pg, *panel, h);
    }
    pg.skip(h);
  }
}

void textSections(Pages& pg, const ReportContent& c) {
  const Fonts& f = pg.fonts();
  if (!c.comparison.isEmpty()) {
    pg.heading(QStringLiteral("Measured vs simulated (experiment log)"));
    pg.paragraph(f.mono, c.comparison);
  }
  if (!c.exports.isEmpty()) {
    pg.heading(QStringLiteral("Exported taught data"));
    for (const QString& e : c.exports) pg.paragraph(f.body, e);
  }
}

void layout(Pages& pg, const ReportContent& c, PlotPanel* panel,
            const std::vector<PlotPanel*>& bode_panels) {
  titleBlock(pg, c);
  parameterTable(pg, c);
  metricsTable(pg, c);
  if (!c.comparison.isEmpty() || !c.exports.isEmpty()) textSections(pg, c);
  plotPages(pg, c, panel);
  bodePages(pg, c, bode_panels);
  pg.finish();
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> reportPlotPages(std::size_t panels) {
  const auto per_page = std::size_t(kReportPanelsPerPage);
  std::vector<std::pair<std::size_t, std::size_t>> pages;
  for (std::size_t first = 0; first < panels; first += per_page) {
    pages.emplace_back(first, std::min(panels, first + per_page));
  }
  if (pages.size() > 1 && pages.back().second - pages.back().first == 1) {
    pages.pop_back();
    pages.back().second = panels;
  }
  return pages;
}

Result<int> writeReport(const ReportContent& content, const QString& path) {
  auto fail = [&path](const QString& why) {
    return tl::unexpected(
        Error{ErrorCode::kIo, QStringLiteral("%1: %2").arg(path, why).toStdString()});
  };
  const QFileInfo info(path);
  if (info.isDir() || !info.absoluteDir().exists()) {
    return fail(QStringLiteral("the folder does not exist"));
  }
  // Painted into memory, then written with the checked, atomic writer: QPdfWriter on a file
  // would leave a truncated PDF in place of the old one on a full disk.
  QBuffer pdf;
  if (!pdf.open(QIODevice::WriteOnly)) return fail(QStringLiteral("cannot be painted"));
  QPdfWriter writer(&pdf);
  writer.setResolution(kDpi);
  writer.setPageLayout(
      QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  writer.setTitle(QStringLiteral("Commissioning report: %1").arg(content.project_name));
  writer.setCreator(QStringLiteral("FlexTeach %1").arg(QString::fromLatin1(kVersionString)));

  // Pass 1: count the pages.
  Pages dry(writer, nullptr, content, 0);
  layout(dry, content, nullptr, {});
  const int total = dry.page();

  // Pass 2: paint. The plot component draws on the PDF painter, light, at its screen size.
  auto setUp = [&writer](PlotPanel& panel, const PlotSpec& spec) {
    QPalette palette = panel.palette();
    palette.setColor(QPalette::Base, Qt::white);
    palette.setColor(QPalette::Window, Qt::white);
    palette.setColor(QPalette::Text, kInk);
    palette.setColor(QPalette::WindowText, kInk);
    panel.setPalette(palette);
    QFont plot_font = makeFonts().small;
    plot_font.setPointSizeF(7.5);
    panel.setFont(plot_font);
    panel.resize(int(writer.width() - 2 * kMargin), 800);
    panel.setSpec(spec);
  };
  PlotPanel panel;
  setUp(panel, content.plots);
  std::vector<std::unique_ptr<PlotPanel>> bode_owned;
  std::vector<PlotPanel*> bode_panels;
  for (const ReportBode& b : content.bode) {
    bode_owned.push_back(std::make_unique<PlotPanel>());
    setUp(*bode_owned.back(), b.spec);
    bode_panels.push_back(bode_owned.back().get());
  }

  QCPPainter painter;
  if (!painter.begin(&writer)) return fail(QStringLiteral("cannot be written"));
  painter.setMode(QCPPainter::pmVectorized);
  painter.setMode(QCPPainter::pmNoCaching);
  painter.setMode(QCPPainter::pmNonCosmetic);
  painter.setRenderHint(QPainter::Antialiasing);
  Pages pages(writer, &painter, content, total);
  layout(pages, content, &panel, bode_panels);
  if (!painter.end() || pdf.data().isEmpty()) return fail(QStringLiteral("cannot be painted"));
  const QByteArray& bytes = pdf.data();
  const std::string_view pdf_bytes(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  auto written = common::writeFileAtomically(path.toStdString(), pdf_bytes);
  if (!written) return tl::unexpected(written.error());
  return total;
}

}  // namespace flexteach::ui
