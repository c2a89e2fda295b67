// PlotPanel: legend bar, cursor readout and the placement of the marker labels.
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <algorithm>

#include "plot_panel_items.hpp"

namespace flexteach::ui {

void PlotPanel::rebuildLegend() {
  for (auto& [group, b] : legend_buttons_) {
    legend_layout_->removeWidget(b);
    b->deleteLater();
  }
  legend_buttons_.clear();
  int at = 0;  // before the trailing stretch
  const auto theme = plot_detail::themeOf(palette());
  for (const LegendEntry& e : spec_.legend) {
    auto* b = new QToolButton(legend_bar_);
    b->setObjectName(QStringLiteral("legend_") + e.group);
    b->setText(e.label);
    b->setIcon(plot_detail::lineIcon(e.style, theme));
    b->setIconSize(QSize(28, 14));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setCheckable(true);
    b->setAutoRaise(true);
    b->setChecked(isGroupVisible(e.group));
    b->setToolTip(tr("Show or hide “%1” in every panel").arg(e.label));
    connect(b, &QToolButton::toggled, this,
            [this, group = e.group](bool on) { setGroupVisible(group, on); });
    legend_layout_->insertWidget(at++, b);
    legend_buttons_[e.group] = b;
  }
  // One row of buttons plus room for the sideways scroll bar, so the plots below do not move
  // when it appears.
  // (From the buttons themselves: the bar's own size hint is not updated until its layout runs.)
  int row = 0;
  for (const auto& [group, b] : legend_buttons_) row = std::max(row, b->sizeHint().height());
  const QMargins m = legend_layout_->contentsMargins();
  legend_scroll_->setFixedHeight(
      row == 0 ? 0
               : row + m.top() + m.bottom() +
                     legend_scroll_->horizontalScrollBar()->sizeHint().height());
}

std::vector<QToolButton*> PlotPanel::legendButtons() const {
  std::vector<QToolButton*> out;
  for (int i = 0; i < legend_layout_->count(); ++i) {
    if (auto* b = qobject_cast<QToolButton*>(legend_layout_->itemAt(i)->widget())) out.push_back(b);
  }
  return out;
}

void PlotPanel::onMouseMove(QMouseEvent* event) {
  for (auto* p : panels_) {
    if (p->rect->rect().contains(event->pos())) {
      const double t = p->rect->axis(QCPAxis::atBottom)->pixelToCoord(event->pos().x());
      setCursorTime(t);
      emit cursorMoved(t);
      return;
    }
  }
}

QString PlotPanel::panelReadout(const PanelItems& panel, double t) const {
  QStringList parts;
  for (const auto& [s, g] : panel.graphs) {
    if (!g->visible()) continue;
    const qsizetype i = plot_detail::nearestIndex(s->x, t);
    if (i < 0) continue;
    parts << QStringLiteral("%1 %2").arg(s->name, QString::number(s->y[i], 'g', 6));
  }
  if (parts.isEmpty()) return {};
  return parts.join(QStringLiteral("   ")) + QStringLiteral("  ") + panel.spec->unit;
}

void PlotPanel::setCursorTime(std::optional<double> t) {
  cursor_ = t;
  updateCursorItems();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotPanel::updateCursorItems() {
  const std::optional<double> t = cursor_;
  for (auto* p : panels_) {
    const bool show = t.has_value();
    p->cursor_line->setVisible(show);
    p->readout->setVisible(show);
    if (!show) continue;
    p->cursor_line->point1->setCoords(*t, 0.0);
    p->cursor_line->point2->setCoords(*t, 1.0);
    const QString text = panelReadout(*p, *t);
    p->readout->setText(text);
    p->readout->setVisible(!text.isEmpty());
  }
  cursor_label_->setText(t ? tr("t = %1 s").arg(QString::number(*t, 'g', 7)) : QString());
}

QString PlotPanel::readoutText() const {
  if (!cursor_) return {};
  QStringList lines{QStringLiteral("t = %1 s").arg(QString::number(*cursor_, 'g', 7))};
  for (auto* p : panels_) {
    const QString text = panelReadout(*p, *cursor_);
    if (!text.isEmpty()) lines << p->spec->y_label + QStringLiteral(": ") + text;
  }
  return lines.join(QLatin1Char('\n'));
}

// Labels sit above a marker in the lower half of the panel and below one in the upper half;
// labels on the same side that would overlap are stacked further away.
void PlotPanel::fitTickCounts() {
  // QCustomPlot's ticker aims at a fixed count whatever the panel's height, so a short panel's
  // tick labels run into each other. Aim at one label per kTickSpacingLines text lines; the
  // ticks of this frame are already made, so a change shows in a queued replot.
  bool changed = false;
  for (auto* p : panels_) {
    QCPAxis* y = p->rect->axis(QCPAxis::atLeft);
    const int line = QFontMetrics(y->tickLabelFont()).height();
    const int count =
        std::clamp(static_cast<int>(p->rect->rect().height() / (kTickSpacingLines * line)), 2, 4);
    if (y->ticker()->tickCount() != count) {
      y->ticker()->setTickCount(count);
      changed = true;
    }
  }
  if (changed) plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotPanel::layoutMarkerLabels() {
  fitTickCounts();
  // The rotated y label runs along the panel: a short panel gets the short label (elided if
  // even that does not fit) instead of text that runs into its neighbours.
  for (auto* p : panels_) {
    QCPAxis* y = p->rect->axis(QCPAxis::atLeft);
    const QFontMetrics fm(y->labelFont());
    const int room = p->rect->outerRect().height() - 4;
    const QString& full = p->spec->y_label;
    const QString& brief = p->spec->y_short.isEmpty() ? full : p->spec->y_short;
    QString label = fm.horizontalAdvance(full) <= room ? full : brief;
    if (fm.horizontalAdvance(label) > room) label = fm.elidedText(brief, Qt::ElideMiddle, room);
    if (y->label() != label) y->setLabel(label);
  }
  for (auto* p : panels_) {
    const QRect area = p->rect->rect();
    struct Entry {
      std::size_t index;
      QPointF px;
      QSizeF size;
      bool above;
    };
    std::vector<Entry> entries;
    for (std::size_t i = 0; i < p->labels.size(); ++i) {
      const QPointF px = p->markers[i]->position->pixelPosition();
      const QFontMetricsF fm(p->labels[i]->font());
      const QSizeF size =
          fm.boundingRect(QRectF(0, 0, 1000, 1000), Qt::AlignLeft, p->labels[i]->text()).size() +
          QSizeF(8, 4);
      entries.push_back({i, px, size, px.y() > area.center().y()});
    }
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return a.px.x() < b.px.x(); });
    std::vector<QRectF> placed;
    for (const Entry& e : entries) {
      QCPItemText* label = p->labels[e.index];
      double dy = 12.0;
      QRectF box;
      for (int attempt = 0; attempt < 6; ++attempt) {
        const double top = e.above ? e.px.y() - dy - e.size.height() : e.px.y() + dy;
        double left = e.px.x() - e.size.width() / 2.0;
        left = std::clamp(
            left, double(area.left()) + 2.0,
            std::max(double(area.left()) + 2.0, double(area.right()) - e.size.width() - 2.0));
        box = QRectF(QPointF(left, top), e.size);
        const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const QRectF& r) {
          return r.adjusted(-3, -2, 3, 2).intersects(box);
        });
        if (!overlaps) break;
        dy += e.size.height() + 4.0;
      }
      placed.push_back(box);
      label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
      label->position->setCoords(box.left() - e.px.x(), box.top() - e.px.y());
    }
  }
}

std::optional<std::pair<QVector<double>, QVector<double>>> PlotPanel::graphData(
    const QString& panel, const QString& series) const {
  for (auto* p : panels_) {
    if (p->spec->id != panel) continue;
    for (const auto& [s, g] : p->graphs) {
      if (s->id == series) return std::make_pair(s->x, s->y);
    }
  }
  return std::nullopt;
}

std::optional<std::pair<QVector<double>, QVector<double>>> PlotPanel::drawnData(
    const QString& panel, const QString& series) const {
  for (auto* p : panels_) {
    if (p->spec->id != panel) continue;
    for (const auto& [s, g] : p->graphs) {
      if (s->id != series) continue;
      QVector<double> x, y;
      for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        x.push_back(it->key);
        y.push_back(it->value);
      }
      return std::make_pair(x, y);
    }
  }
  return std::nullopt;
}

std::vector<std::pair<double, double>> PlotPanel::markerPositions(const QString& panel) const {
  std::vector<std::pair<double, double>> out;
  for (auto* p : panels_) {
    if (p->spec->id != panel) continue;
    for (auto* m : p->markers)
      out.emplace_back(m->position->coords().x(), m->position->coords().y());
  }
  return out;
}

}  // namespace flexteach::ui
