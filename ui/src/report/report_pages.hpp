#pragma once
// The report's page machinery: A4 geometry at 96 px/in, its fonts and colours, and Pages, which
// flows paragraphs, tables and plots onto pages (counting them, or painting them with the
// footer). report_writer.cpp draws the report's sections with it.
#include <qcustomplot.h>
#include <QAbstractTextDocumentLayout>
#include <QImage>
#include <QPdfWriter>
#include <QTextDocument>
#include <algorithm>
#include <cmath>
#include <functional>

#include "flexteach/common/version.hpp"
#include "flexteach/ui/report/report_writer.hpp"

namespace flexteach::ui::report_detail {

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

inline Fonts makeFonts() {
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

}  // namespace flexteach::ui::report_detail
