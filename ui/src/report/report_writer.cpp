// The commissioning report's layout and painting: A4 pages at 96 px/in (one unit is a screen
// pixel, so the plots look as on screen), laid out twice — once to count the pages, once to
// paint them with "Page n of N" in the footer.
#include <qcustomplot.h>
#include <QAbstractTextDocumentLayout>
#include <QFileInfo>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <algorithm>
#include <cmath>
#include <functional>

#include "flexteach/common/version.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/report/report_writer.hpp"

namespace flexteach::ui {

namespace {

constexpr int kDpi = 96;
constexpr double kMargin = 60.0;  // ≈ 16 mm
constexpr double kFooter = 28.0;  // room for the footer line below the text area

const QColor kInk(0x20, 0x22, 0x25);
const QColor kMuted(0x60, 0x64, 0x6a);
const QColor kRule(0xc8, 0xcc, 0xd2);
const QColor kShade(0xf1, 0xf3, 0xf6);
const QColor kAccent(0x1f, 0x5f, 0xa8);
const QColor kWarn(0xc7, 0x7c, 0x02);
const QColor kError(0xc6, 0x28, 0x28);
const QColor kGood(0x2e, 0x7d, 0x32);

struct Fonts {
  QFont body, small, bold, title, heading, mono;
};

Fonts makeFonts() {
  Fonts f;
  f.body = QFont(QStringLiteral("DejaVu Sans"));
  f.body.setPointSizeF(8.5);
  // Any letter spacing turns the ligatures off, so that "fl" stays two letters in the PDF's text
  // (searchable, and what pdftotext reads back).
  f.body.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
  f.small = f.body;
  f.small.setPointSizeF(7.0);
  f.bold = f.body;
  f.bold.setBold(true);
  f.title = f.body;
  f.title.setPointSizeF(17.0);
  f.title.setBold(true);
  f.heading = f.body;
  f.heading.setPointSizeF(11.5);
  f.heading.setBold(true);
  f.mono = QFont(QStringLiteral("DejaVu Sans Mono"));
  f.mono.setPointSizeF(7.0);
  f.mono.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
  return f;
}

// A table column: share of the text width and alignment.
struct Column {
  double width;
  Qt::Alignment align = Qt::AlignLeft;
  bool rich = false;   // rich text (the parameter symbols)
  bool small = false;  // the small font; breaks anywhere rather than overflow
};

class Pages {
 public:
  Pages(QPdfWriter& writer, QCPPainter* painter, const ReportContent& content, int total)
      : writer_(writer), painter_(painter), content_(content), total_(total), fonts_(makeFonts()) {
    const QRectF page(0, 0, writer.width(), writer.height());
    area_ = page.adjusted(kMargin, kMargin, -kMargin, -(kMargin + kFooter));
    y_ = area_.top();
  }

  [[nodiscard]] int page() const { return page_; }
  [[nodiscard]] const Fonts& fonts() const { return fonts_; }
  [[nodiscard]] double width() const { return area_.width(); }
  [[nodiscard]] double left() const { return area_.left(); }
  [[nodiscard]] double y() const { return y_; }
  [[nodiscard]] double remaining() const { return area_.bottom() - y_; }
  [[nodiscard]] QCPPainter* painter() const { return painter_; }
  void skip(double h) { y_ += h; }

  // Starts a new page unless `h` still fits (or the page is empty).
  void need(double h) {
    if (y_ + h > area_.bottom() && y_ > area_.top()) newPage();
  }
  void newPage() {
    footer();
    if (painter_) writer_.newPage();
    ++page_;
    y_ = area_.top();
  }
  void finish() { footer(); }

  [[nodiscard]] QFontMetricsF metrics(const QFont& font) const { return {font, &writer_}; }
  [[nodiscard]] double textHeight(const QFont& font, double w, const QString& text,
                                  Qt::TextFlag wrap = Qt::TextWordWrap) const {
    const QFontMetricsF fm(font, &writer_);
    if (text.isEmpty()) return fm.height();
    return fm.boundingRect(QRectF(0, 0, w, 1e6), wrap, text).height();
  }
  [[nodiscard]] double richHeight(const QFont& font, double w, const QString& html) const {
    QTextDocument doc;
    prepare(doc, font, w, html);
    return doc.size().height();
  }

  void text(const QRectF& r, const QFont& font, const QString& s, const QColor& color = kInk,
            Qt::Alignment align = Qt::AlignLeft, Qt::TextFlag wrap = Qt::TextWordWrap) {
    if (!painter_) return;
    painter_->setFont(font);
    painter_->setPen(color);
    // The rows were measured to hold the text: never clip it.
    painter_->drawText(r, (align | Qt::AlignTop).toInt() | wrap | Qt::TextDontClip, s);
  }
  void rich(const QRectF& r, const QFont& font, const QString& html) {
    if (!painter_) return;
    QTextDocument doc;
    prepare(doc, font, r.width(), html);
    painter_->save();
    painter_->translate(r.topLeft());
    QAbstractTextDocumentLayout::PaintContext ctx;
    ctx.palette.setColor(QPalette::Text, kInk);
    doc.documentLayout()->draw(painter_, ctx);
    painter_->restore();
  }

  // A wrapped paragraph over the full width.
  void paragraph(const QFont& font, const QString& s, const QColor& color = kInk, double gap = 3) {
    for (const QString& line : s.split(QLatin1Char('\n'))) {
      const double h = textHeight(font, width(), line);
      need(h);
      text(QRectF(left(), y_, width(), h), font, line, color);
      y_ += h;
    }
    y_ += gap;
  }

  void heading(const QString& s) {
    const double h = textHeight(fonts_.heading, width(), s);
    need(h + 40);  // never alone at the bottom of a page
    if (y_ > area_.top()) y_ += 10;
    text(QRectF(left(), y_, width(), h), fonts_.heading, s, kAccent);
    y_ += h + 2;
    if (painter_) {
      painter_->setPen(QPen(kAccent, 1.0));
      painter_->drawLine(QPointF(left(), y_), QPointF(left() + width(), y_));
    }
    y_ += 5;
  }

  // One table row; returns its height. `shade` fills the background.
  double row(const std::vector<Column>& cols, const QStringList& cells, const QFont& font,
             bool shade = false, const QColor& color = kInk) {
    constexpr double kPad = 3.0;
    double h = 0;
    for (int i = 0; i < cells.size(); ++i) {
      const double w = cols[std::size_t(i)].width * width() - 2 * kPad;
      const Column& c = cols[std::size_t(i)];
      h = std::max(h, c.rich    ? richHeight(font, w, cells[i])
                      : c.small ? textHeight(fonts_.small, w, cells[i], Qt::TextWrapAnywhere)
                                : textHeight(font, w, cells[i]));
    }
    h += 2 * 1.5;
    need(h);
    if (painter_ && shade) painter_->fillRect(QRectF(left(), y_, width(), h), kShade);
    double x = left();
    for (int i = 0; i < cells.size(); ++i) {
      const Column& c = cols[std::size_t(i)];
      const QRectF r(x + kPad, y_ + 1.5, c.width * width() - 2 * kPad, h - 3);
      if (c.rich) {
        rich(r, font, cells[i]);
      } else if (c.small) {
        text(r.adjusted(0, 1, 0, 0), fonts_.small, cells[i], color, c.align, Qt::TextWrapAnywhere);
      } else {
        text(r, font, cells[i], color, c.align);
      }
      x += c.width * width();
    }
    y_ += h;
    return h;
  }

  void rule(const QColor& color = kRule) {
    if (painter_) {
      painter_->setPen(QPen(color, 0.8));
      painter_->drawLine(QPointF(left(), y_), QPointF(left() + width(), y_));
    }
    y_ += 2;
  }

 private:
  void prepare(QTextDocument& doc, const QFont& font, double w, const QString& html) const {
    doc.documentLayout()->setPaintDevice(&writer_);
    doc.setDefaultFont(font);
    doc.setDocumentMargin(0);
    doc.setTextWidth(w);
    doc.setHtml(html);
  }

  void footer() {
    if (!painter_) return;
    const double y = area_.bottom() + kFooter - 10;
    painter_->setPen(QPen(kRule, 0.8));
    painter_->drawLine(QPointF(left(), y - 4), QPointF(left() + width(), y - 4));
    QString hash;
    for (const auto& [label, value] : content_.info) {
      if (label == QStringLiteral("Project hash")) hash = value;
    }
    const QString left_text =
        QStringLiteral("FlexTeach %1 · %2 · project hash %3")
            .arg(QString::fromLatin1(kVersionString), content_.project_name, hash);
    const QRectF r(left(), y, width(), 20);
    text(r, fonts_.small, left_text, kMuted, Qt::AlignLeft);
    text(r, fonts_.small, QStringLiteral("Page %1 of %2").arg(page_).arg(total_), kMuted,
         Qt::AlignRight);
  }

  QPdfWriter& writer_;
  QCPPainter* painter_;
  const ReportContent& content_;
  int total_;
  Fonts fonts_;
  QRectF area_;
  double y_ = 0;
  int page_ = 1;
};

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
      // The plot adapts its labels to the panel height after its layout: lay it out once at
      // this size (into a scratch image), so that the margins fit the labels drawn.
      QImage scratch(int(pg.width()), int(h), QImage::Format_ARGB32_Premultiplied);
      scratch.setDotsPerMeterX(int(std::lround(kDpi / 0.0254)));
      scratch.setDotsPerMeterY(int(std::lround(kDpi / 0.0254)));
      {
        QCPPainter layout_pass(&scratch);
        panel->plot()->toPainter(&layout_pass, int(pg.width()), int(h));
      }
      QCPPainter* p = pg.painter();
      p->save();
      p->translate(pg.left(), pg.y());
      panel->plot()->toPainter(p, int(pg.width()), int(h));
      p->restore();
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

void layout(Pages& pg, const ReportContent& c, PlotPanel* panel) {
  titleBlock(pg, c);
  parameterTable(pg, c);
  metricsTable(pg, c);
  if (!c.comparison.isEmpty() || !c.exports.isEmpty()) textSections(pg, c);
  plotPages(pg, c, panel);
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
  QPdfWriter writer(path);
  writer.setResolution(kDpi);
  writer.setPageLayout(
      QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  writer.setTitle(QStringLiteral("Commissioning report: %1").arg(content.project_name));
  writer.setCreator(QStringLiteral("FlexTeach %1").arg(QString::fromLatin1(kVersionString)));

  // Pass 1: count the pages.
  Pages dry(writer, nullptr, content, 0);
  layout(dry, content, nullptr);
  const int total = dry.page();

  // Pass 2: paint. The plot component draws on the PDF painter, light, at its screen size.
  PlotPanel panel;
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
  panel.setSpec(content.plots);

  QCPPainter painter;
  if (!painter.begin(&writer)) return fail(QStringLiteral("cannot be written"));
  painter.setMode(QCPPainter::pmVectorized);
  painter.setMode(QCPPainter::pmNoCaching);
  painter.setMode(QCPPainter::pmNonCosmetic);
  painter.setRenderHint(QPainter::Antialiasing);
  Pages pages(writer, &painter, content, total);
  layout(pages, content, &panel);
  if (!painter.end()) return fail(QStringLiteral("cannot be written"));
  QFile check(path);
  if (!check.exists() || check.size() == 0) return fail(QStringLiteral("cannot be written"));
  return total;
}

}  // namespace flexteach::ui
