#include "flexteach/ui/plot/plot_panel.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "plot_panel_items.hpp"

namespace flexteach::ui {

using plot_detail::adapt;

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot) {
  // The legend is one row: in a narrow window it scrolls sideways instead of stacking into
  // rows that take the plots' height or cutting the labels.
  legend_scroll_ = new QScrollArea(this);
  legend_scroll_->setObjectName(QStringLiteral("legendScroll"));
  legend_scroll_->setFrameShape(QFrame::NoFrame);
  legend_scroll_->setWidgetResizable(true);
  legend_scroll_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  legend_scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  legend_scroll_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  legend_bar_ = new QWidget(legend_scroll_);
  legend_layout_ = new QHBoxLayout(legend_bar_);
  legend_layout_->setContentsMargins(6, 2, 6, 2);
  legend_layout_->setSpacing(2);
  legend_layout_->addStretch(1);
  legend_scroll_->setWidget(legend_bar_);
  cursor_label_ = new QLabel(this);
  cursor_label_->setObjectName(QStringLiteral("cursorLabel"));
  auto* reset = new QToolButton(this);
  reset->setObjectName(QStringLiteral("resetView"));
  reset->setText(tr("Reset view"));
  reset->setAutoRaise(true);
  reset->setToolTip(
      tr("Fit all panels to the data (or double-click a plot).\nWheel: zoom time · Ctrl+wheel: "
         "zoom value · drag: pan"));
  connect(reset, &QToolButton::clicked, this, &PlotPanel::resetView);
  auto* top = new QHBoxLayout;
  top->setContentsMargins(0, 0, 6, 0);
  top->addWidget(legend_scroll_, 1);
  top->addWidget(cursor_label_);
  top->addWidget(reset, 0, Qt::AlignTop);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(top);
  // Each panel keeps kMinPanelHeight: the plot scrolls vertically when they do not all fit.
  plot_scroll_ = new QScrollArea(this);
  plot_scroll_->setObjectName(QStringLiteral("plotScroll"));
  plot_scroll_->setFrameShape(QFrame::NoFrame);
  plot_scroll_->setWidgetResizable(true);
  plot_scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  plot_scroll_->setWidget(plot_);
  layout->addWidget(plot_scroll_, 1);

  plot_->setAutoAddPlottableToLegend(false);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->plotLayout()->clear();
  plot_->plotLayout()->setRowSpacing(6);
  plot_->setMouseTracking(true);
  plot_->installEventFilter(this);
  connect(plot_, &QCustomPlot::afterLayout, this, &PlotPanel::layoutMarkerLabels);
  connect(plot_, &QCustomPlot::mouseMove, this, &PlotPanel::onMouseMove);
  connect(plot_, &QCustomPlot::mousePress, this, [this] { user_view_ = true; });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this](QWheelEvent* e) {
    user_view_ = true;
    const bool value_zoom = e->modifiers() & Qt::ControlModifier;
    for (auto* p : panels_) p->rect->setRangeZoom(value_zoom ? Qt::Vertical : Qt::Horizontal);
  });
  // Draft frames (see setSpec) get their full-quality pens once the edits pause.
  quality_timer_ = new QTimer(this);
  quality_timer_->setSingleShot(true);
  quality_timer_->setInterval(kQualityDelayMs);
  connect(quality_timer_, &QTimer::timeout, this, [this] {
    draft_ = false;
    applyTheme();
    plot_->replot();
  });
  decimate_timer_ = new QTimer(this);
  decimate_timer_->setSingleShot(true);
  decimate_timer_->setInterval(30);
  connect(decimate_timer_, &QTimer::timeout, this, &PlotPanel::redecimate);
  rebuildLegend();
  applyTheme();
}

PlotPanel::~PlotPanel() {
  for (auto* p : panels_) delete p;
}

void PlotPanel::setSpec(PlotSpec spec) {
  bool same_panels = spec.panels.size() == spec_.panels.size();
  for (std::size_t i = 0; same_panels && i < spec.panels.size(); ++i) {
    same_panels = spec.panels[i].id == spec_.panels[i].id;
  }
  // Keep the user's view when the same panels are drawn again.
  const bool keep = user_view_ && same_panels && !panels_.empty();
  // The same panels again is an edit's re-run: drawn at once with 1-pixel cosmetic pens, which
  // Qt's raster engine strokes on its fast path (a wide or dashed pen is outlined and filled,
  // most of a frame's time), then redrawn with the real pens when the edits pause.
  draft_ = same_panels && !panels_.empty() && !spec.panels.empty();
  // Same panels, series and styles: only the data changes, and the QCustomPlot objects stay.
  const bool in_place = !panels_.empty() && plot_detail::sameLayout(spec, spec_);
  std::map<QString, QCPRange> y_ranges;
  QCPRange x_range;
  if (keep && !in_place) {
    x_range = panels_.front()->rect->axis(QCPAxis::atBottom)->range();
    for (auto* p : panels_) y_ranges[p->spec->id] = p->rect->axis(QCPAxis::atLeft)->range();
  }
  const bool legend_changed = [&] {
    if (spec.legend.size() != spec_.legend.size()) return true;
    for (std::size_t i = 0; i < spec.legend.size(); ++i) {
      if (spec.legend[i].group != spec_.legend[i].group) return true;
    }
    return false;
  }();
  spec_ = std::move(spec);
  for (const auto& e : spec_.legend) group_visible_.try_emplace(e.group, e.visible);
  for (const auto& p : spec_.panels) panel_visible_.try_emplace(p.id, p.visible);
  if (legend_changed) rebuildLegend();
  if (in_place) {
    refreshData();
  } else {
    rebuild();
  }
  if (keep && !in_place) {
    for (auto* p : panels_) {
      p->rect->axis(QCPAxis::atBottom)->setRange(x_range);
      if (auto it = y_ranges.find(p->spec->id); it != y_ranges.end()) {
        p->rect->axis(QCPAxis::atLeft)->setRange(it->second);
      }
    }
  } else if (!keep) {
    fitView();
  }
  plot_->replot();  // the only replot of an edit's frame
  if (draft_) {
    quality_timer_->start();
  } else {
    quality_timer_->stop();
  }
}

void PlotPanel::clear() {
  cursor_.reset();  // another project: the old cursor time means nothing there
  setSpec({});
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == plot_ && event->type() == QEvent::Leave && cursor_) setCursorTime(std::nullopt);
  return QWidget::eventFilter(watched, event);
}

void PlotPanel::rebuild() {
  for (auto* p : panels_) delete p;
  panels_.clear();
  plot_->clearItems();
  plot_->clearPlottables();
  plot_->plotLayout()->clear();
  auto* margins = findChild<QCPMarginGroup*>();
  if (!margins) margins = new QCPMarginGroup(plot_);
  QFont label_font = font();
  if (font().pointSizeF() > 0) label_font.setPointSizeF(font().pointSizeF() * 0.95);
  const QFont marker_font = markerFont();
  int row = 0;
  for (const PlotPanelSpec& ps : spec_.panels) {
    if (!panel_visible_[ps.id]) continue;
    auto* items = new PanelItems;
    items->spec = &ps;
    items->rect = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(row++, 0, items->rect);
    items->rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    items->rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    items->rect->setRangeZoom(Qt::Horizontal);
    items->rect->setMinimumSize(100, 36);
    QCPAxis* xa = items->rect->axis(QCPAxis::atBottom);
    QCPAxis* ya = items->rect->axis(QCPAxis::atLeft);
    ya->setLabel(ps.y_label);
    ya->setLabelFont(label_font);
    ya->setTickLabelFont(label_font);
    xa->setTickLabelFont(label_font);
    xa->setLabelFont(label_font);
    if (spec_.x_log) {
      xa->setScaleType(QCPAxis::stLogarithmic);
      xa->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    }
    if (ps.y_log) {
      ya->setScaleType(QCPAxis::stLogarithmic);
      ya->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    }
    ya->ticker()->setTickCount(4);
    for (const PlotSeries& s : ps.series) {
      QCPGraph* g = plot_->addGraph(xa, ya);
      g->setName(s.name);
      setGraphData(g, s);
      g->setAdaptiveSampling(true);
      items->graphs.emplace_back(&s, g);
    }
    addMarkers(items);
    addVLines(items, row == 1);
    items->cursor_line = new QCPItemStraightLine(plot_);
    items->cursor_line->setClipAxisRect(items->rect);
    items->cursor_line->point1->setAxes(xa, ya);
    items->cursor_line->point2->setAxes(xa, ya);
    items->cursor_line->setVisible(false);
    items->readout = new QCPItemText(plot_);
    items->readout->setClipAxisRect(items->rect);
    items->readout->position->setType(QCPItemPosition::ptAxisRectRatio);
    items->readout->position->setAxisRect(items->rect);
    items->readout->position->setCoords(0.005, 0.03);
    items->readout->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    items->readout->setFont(marker_font);
    items->readout->setPadding(QMargins(4, 2, 4, 2));
    items->readout->setVisible(false);
    connect(xa, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this, rect = items->rect] {
              linkTimeAxes(rect);
              decimate_timer_->start();
            });
    panels_.push_back(items);
  }
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    QCPAxis* xa = panels_[i]->rect->axis(QCPAxis::atBottom);
    const bool last = i + 1 == panels_.size();
    xa->setTickLabels(last);
    xa->setLabel(last ? spec_.x_label : QString());
  }
  applyTheme();
  updateGraphVisibility();
  updateCursorItems();
  updatePlotMinimumHeight();
}

void PlotPanel::updatePlotMinimumHeight() {
  plot_->setMinimumHeight(static_cast<int>(panels_.size()) * kMinPanelHeight);
}

std::vector<int> PlotPanel::panelHeights() const {
  std::vector<int> out;
  for (const auto* p : panels_) out.push_back(p->rect->outerRect().height());
  return out;
}

QFont PlotPanel::markerFont() const {
  QFont f = font();
  if (font().pointSizeF() > 0) f.setPointSizeF(font().pointSizeF() * 0.85);
  return f;
}

void PlotPanel::addMarkers(PanelItems* items) {
  QCPAxis* xa = items->rect->axis(QCPAxis::atBottom);
  QCPAxis* ya = items->rect->axis(QCPAxis::atLeft);
  const QFont font = markerFont();
  for (const PlotMarker& m : items->spec->markers) {
    auto* tracer = new QCPItemTracer(plot_);
    tracer->setClipAxisRect(items->rect);
    tracer->position->setAxes(xa, ya);
    tracer->position->setCoords(m.x, m.y);
    tracer->setStyle(QCPItemTracer::tsCircle);
    tracer->setSize(9);
    items->markers.push_back(tracer);
    auto* label = new QCPItemText(plot_);
    label->setClipAxisRect(items->rect);
    label->position->setType(QCPItemPosition::ptAbsolute);
    label->position->setParentAnchor(tracer->position);
    label->setText(m.label);
    label->setFont(font);
    label->setPadding(QMargins(4, 2, 4, 2));
    items->labels.push_back(label);
  }
}

void PlotPanel::removeMarkers(PanelItems* items) {
  for (auto* label : items->labels) plot_->removeItem(label);  // before its parent anchor
  for (auto* tracer : items->markers) plot_->removeItem(tracer);
  items->labels.clear();
  items->markers.clear();
}

void PlotPanel::refreshData() {
  std::size_t i = 0;
  for (const PlotPanelSpec& ps : spec_.panels) {
    if (!panel_visible_[ps.id]) continue;
    PanelItems* items = panels_[i++];
    items->spec = &ps;
    for (std::size_t j = 0; j < ps.series.size(); ++j) {
      items->graphs[j].first = &ps.series[j];
      setGraphData(items->graphs[j].second, ps.series[j]);
    }
    if (items->markers.size() == ps.markers.size()) {
      for (std::size_t j = 0; j < ps.markers.size(); ++j) {
        items->markers[j]->position->setCoords(ps.markers[j].x, ps.markers[j].y);
        items->labels[j]->setText(ps.markers[j].label);
      }
    } else {
      removeMarkers(items);
      addMarkers(items);
    }
  }
  applyTheme();
  updateCursorItems();
}

void PlotPanel::linkTimeAxes(QCPAxisRect* source) {
  if (syncing_) return;
  syncing_ = true;
  const QCPRange range = source->axis(QCPAxis::atBottom)->range();
  for (auto* p : panels_) {
    if (p->rect != source) p->rect->axis(QCPAxis::atBottom)->setRange(range);
  }
  syncing_ = false;
}

void PlotPanel::resetView() {
  fitView();
  plot_->replot();
}

void PlotPanel::fitView() {
  user_view_ = false;
  const auto [t0, t1] = timeRange();
  for (auto* p : panels_) {
    p->rect->axis(QCPAxis::atBottom)->setRange(t0, t1 > t0 ? t1 : t0 + 1.0);
    QCPAxis* ya = p->rect->axis(QCPAxis::atLeft);
    if (p->spec->y_range) {
      ya->setRange(p->spec->y_range->first, p->spec->y_range->second);
      continue;
    }
    ya->rescale(true);
    QCPRange r = ya->range();
    if (ya->scaleType() == QCPAxis::stLogarithmic) {
      // Multiplicative padding; a flat curve gets a decade either side.
      // A nearly flat curve (a multisine's spectrum) spans at least a decade, not its rounding.
      const double ratio = r.upper > r.lower ? r.upper / r.lower : 1.0;
      const double f = std::max(std::pow(ratio, 0.08), std::sqrt(10.0 / std::min(ratio, 10.0)));
      if (r.lower > 0) ya->setRange(r.lower / f, r.upper * f);
      continue;
    }
    double pad = 0.08 * r.size();
    if (!(pad > 0)) pad = std::max(1e-12, 0.1 * std::abs(r.center()));
    ya->setRange(r.lower - pad, r.upper + pad);
  }
}

std::pair<double, double> PlotPanel::timeRange() const {
  double t0 = 0.0, t1 = 0.0;
  bool any = false;
  for (const auto& p : spec_.panels) {
    for (const auto& s : p.series) {
      if (s.x.isEmpty()) continue;
      t0 = any ? std::min(t0, s.x.front()) : s.x.front();
      t1 = any ? std::max(t1, s.x.back()) : s.x.back();
      any = true;
    }
  }
  for (const PlotVLine& v : spec_.vlines) {  // the marked frequencies stay in view
    if (!any) continue;
    t0 = std::min(t0, v.x);
    t1 = std::max(t1, v.x);
  }
  return {t0, t1};
}

void PlotPanel::setGroupVisible(const QString& group, bool visible) {
  group_visible_[group] = visible;
  if (auto it = legend_buttons_.find(group); it != legend_buttons_.end()) {
    QSignalBlocker block(it->second);
    it->second->setChecked(visible);
  }
  updateGraphVisibility();
  updateCursorItems();
  plot_->replot();
}

bool PlotPanel::isGroupVisible(const QString& group) const {
  auto it = group_visible_.find(group);
  return it == group_visible_.end() || it->second;
}

void PlotPanel::setPanelVisible(const QString& panel, bool visible) {
  panel_visible_[panel] = visible;
  rebuild();
  resetView();
}

bool PlotPanel::isPanelVisible(const QString& panel) const {
  auto it = panel_visible_.find(panel);
  return it == panel_visible_.end() || it->second;
}

void PlotPanel::updateGraphVisibility() {
  for (auto* p : panels_) {
    for (auto& [s, g] : p->graphs) g->setVisible(isGroupVisible(s->group));
  }
}

void PlotPanel::applyTheme() {
  const auto theme = plot_detail::themeOf(palette());
  plot_->setBackground(QBrush(theme.background));
  for (auto* p : panels_) {
    p->rect->setBackground(QBrush(theme.background));
    for (QCPAxis* a : p->rect->axes()) plot_detail::styleAxis(a, theme);
    for (auto& [s, g] : p->graphs) {
      QPen pen(adapt(s->style.color, theme), draft_ ? 1.0 : s->style.width, s->style.pen);
      pen.setCosmetic(draft_);
      g->setPen(pen);
    }
    for (std::size_t i = 0; i < p->markers.size(); ++i) {
      const QColor c = adapt(p->spec->markers[i].color, theme);
      p->markers[i]->setPen(QPen(c, 2));
      p->markers[i]->setBrush(QBrush(theme.background));
      p->labels[i]->setColor(c);
      p->labels[i]->setPen(QPen(c, 1));
      p->labels[i]->setBrush(QBrush(theme.readout_bg));
    }
    styleVLines(p, theme);
    p->cursor_line->setPen(QPen(theme.zero, 1, Qt::DashLine));
    p->readout->setColor(theme.text);
    p->readout->setBrush(QBrush(theme.readout_bg));
    p->readout->setPen(QPen(theme.grid));
  }
  for (const auto& e : spec_.legend) {
    if (auto it = legend_buttons_.find(e.group); it != legend_buttons_.end()) {
      it->second->setIcon(plot_detail::lineIcon(e.style, theme));
    }
  }
}

void PlotPanel::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange) {
    if (event->type() == QEvent::FontChange) rebuild();
    applyTheme();
    plot_->replot();
  }
}

void PlotPanel::finishDraft() {
  if (!draft_) return;
  quality_timer_->stop();
  draft_ = false;
  applyTheme();
  plot_->replot();
}

bool PlotPanel::exportPng(const QString& path, int width, int height) {
  finishDraft();
  return plot_->savePng(path, width, height, 1.0, -1);
}

bool PlotPanel::exportPdf(const QString& path, int width, int height) {
  finishDraft();
  return plot_->savePdf(path, width, height, QCP::epNoCosmetic);
}

}  // namespace flexteach::ui
