#include <QPainter>
#include <QPixmap>
#include <algorithm>

#include "plot_panel_items.hpp"

namespace flexteach::ui::plot_detail {

Theme themeOf(const QPalette& palette) {
  Theme t;
  t.background = palette.color(QPalette::Base);
  t.text = palette.color(QPalette::Text);
  t.dark = t.background.lightness() < 128;
  t.grid = t.text;
  t.grid.setAlpha(t.dark ? 45 : 35);
  t.zero = t.text;
  t.zero.setAlpha(110);
  t.readout_bg = t.background;
  t.readout_bg.setAlpha(225);
  return t;
}

QColor adapt(const QColor& color, const Theme& theme) {
  if (!theme.dark || color.lightness() > 150) return color;
  return color.lighter(150);
}

QIcon lineIcon(const SeriesStyle& style, const Theme& theme) {
  QPixmap pm(28, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(
      QPen(adapt(style.color, theme), std::max(2.0, style.width + 0.4), style.pen, Qt::FlatCap));
  p.drawLine(QPointF(1, 7), QPointF(27, 7));
  return QIcon(pm);
}

void styleAxis(QCPAxis* axis, const Theme& theme) {
  const QPen pen(theme.text, 1);
  axis->setBasePen(pen);
  axis->setTickPen(pen);
  axis->setSubTickPen(pen);
  axis->setTickLabelColor(theme.text);
  axis->setLabelColor(theme.text);
  axis->grid()->setPen(QPen(theme.grid, 1, Qt::SolidLine));
  axis->grid()->setZeroLinePen(QPen(theme.zero, 1, Qt::SolidLine));
  axis->grid()->setSubGridVisible(false);
}

bool sameLayout(const PlotSpec& a, const PlotSpec& b) {
  const auto same_style = [](const SeriesStyle& x, const SeriesStyle& y) {
    return x.color == y.color && x.pen == y.pen && x.width == y.width;
  };
  if (a.x_label != b.x_label || a.x_log != b.x_log || a.panels.size() != b.panels.size() ||
      a.vlines.size() != b.vlines.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.vlines.size(); ++i) {
    const PlotVLine& v = a.vlines[i];
    const PlotVLine& w = b.vlines[i];
    if (v.x != w.x || v.label != w.label || v.color != w.color || v.pen != w.pen) return false;
  }
  for (std::size_t i = 0; i < a.panels.size(); ++i) {
    const PlotPanelSpec& p = a.panels[i];
    const PlotPanelSpec& q = b.panels[i];
    if (p.id != q.id || p.y_label != q.y_label || p.y_short != q.y_short || p.unit != q.unit ||
        p.y_log != q.y_log || p.y_range != q.y_range || p.series.size() != q.series.size()) {
      return false;
    }
    for (std::size_t j = 0; j < p.series.size(); ++j) {
      const PlotSeries& s = p.series[j];
      const PlotSeries& t = q.series[j];
      if (s.id != t.id || s.group != t.group || s.name != t.name || !same_style(s.style, t.style)) {
        return false;
      }
    }
  }
  return true;
}

qsizetype nearestIndex(const QVector<double>& x, double t) {
  if (x.isEmpty()) return -1;
  const auto it = std::lower_bound(x.begin(), x.end(), t);
  if (it == x.begin()) return 0;
  if (it == x.end()) return x.size() - 1;
  const qsizetype i = it - x.begin();
  return (t - x[i - 1] <= x[i] - t) ? i - 1 : i;
}

}  // namespace flexteach::ui::plot_detail
