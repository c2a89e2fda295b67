// PlotPanel: the vertical lines of a PlotSpec (resonance and anti-resonance of a Bode plot),
// across every panel, labelled in the top one.
#include <QStringList>

#include "flexteach/ui/plot/plot_panel.hpp"
#include "plot_panel_items.hpp"

namespace flexteach::ui {

void PlotPanel::addVLines(PanelItems* items, bool with_labels) {
  QCPAxis* xa = items->rect->axis(QCPAxis::atBottom);
  QCPAxis* ya = items->rect->axis(QCPAxis::atLeft);
  const QFont font = markerFont();
  int k = 0;
  for (const PlotVLine& v : spec_.vlines) {
    // x in plot coordinates, y as a fraction of the axis rect: independent of the value axis
    // (linear or log) and of its range.
    auto* line = new QCPItemStraightLine(plot_);
    line->setClipAxisRect(items->rect);
    for (QCPItemPosition* pos : {line->point1, line->point2}) {
      pos->setAxes(xa, ya);
      pos->setAxisRect(items->rect);
      pos->setTypeX(QCPItemPosition::ptPlotCoords);
      pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
    }
    line->point1->setCoords(v.x, 0.0);
    line->point2->setCoords(v.x, 1.0);
    items->vlines.push_back(line);
    if (!with_labels) continue;  // one label per line (hidden when empty): same index
    auto* label = new QCPItemText(plot_);
    label->setClipAxisRect(items->rect);
    label->position->setAxes(xa, ya);
    label->position->setAxisRect(items->rect);
    label->position->setTypeX(QCPItemPosition::ptPlotCoords);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    // Staggered downwards so that two close lines keep readable labels.
    label->position->setCoords(v.x, 0.03 + 0.16 * (k++ % 3));
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    label->setText(v.label);
    label->setFont(font);
    label->setPadding(QMargins(4, 1, 4, 1));
    label->setVisible(!v.label.isEmpty());
    items->vlabels.push_back(label);
  }
}

void PlotPanel::styleVLines(PanelItems* items, const plot_detail::Theme& theme) {
  for (std::size_t i = 0; i < items->vlines.size(); ++i) {
    const PlotVLine& v = spec_.vlines[i];
    const QColor c = plot_detail::adapt(v.color, theme);
    items->vlines[i]->setPen(QPen(c, 1.4, v.pen));
    if (i < items->vlabels.size()) {
      items->vlabels[i]->setColor(c);
      items->vlabels[i]->setBrush(QBrush(theme.readout_bg));
    }
  }
}

std::vector<double> PlotPanel::vlinePositions(const QString& panel) const {
  std::vector<double> out;
  for (auto* p : panels_) {
    if (p->spec->id != panel) continue;
    for (auto* l : p->vlines) out.push_back(l->point1->coords().x());
  }
  return out;
}

QStringList PlotPanel::vlineLabels() const {
  QStringList out;
  for (auto* p : panels_) {
    for (auto* l : p->vlabels) {
      if (!l->text().isEmpty()) out << l->text();
    }
  }
  return out;
}

}  // namespace flexteach::ui
