#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QFileInfo>
#include <QFontMetrics>
#include <QImage>
#include <QPointer>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "../../ui/src/plot/plot_decimation.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"

namespace flexteach::ui {
namespace {

PlotSpec twoPanels() {
  PlotSpec spec;
  spec.x_label = "time t [s]";
  spec.legend = {{"a", "series a", {Qt::blue}, true}, {"b", "series b", {Qt::red}, true}};
  QVector<double> t{0.0, 0.1, 0.2, 0.3};
  PlotPanelSpec p1{"pos", "position [rad]", "rad", {}, {}, true, {}};
  p1.series = {{"a_pos", "a", "a", t, {0.0, 1.0, 2.0, 3.0}, {Qt::blue}},
               {"b_pos", "b", "b", t, {0.0, 0.5, 1.0, 1.5}, {Qt::red}}};
  p1.markers = {{0.1, 1.0, "+1 rad\n@ 100 ms", Qt::red}, {0.12, 1.1, "close by", Qt::red}};
  PlotPanelSpec p2{"vel", "velocity [rad/s]", "rad/s", {}, {}, true, {}};
  p2.series = {{"a_vel", "a", "ȧ", t, {10.0, 10.0, 10.0, 10.0}, {Qt::blue}}};
  spec.panels = {p1, p2};
  return spec;
}

// Issue 20.5: the tick labels of a short panel (the S-curve dialog, the arm's tip error) must not
// run into each other: consecutive y tick labels at least a text line apart.
TEST(PlotPanel, TickLabelsOfShortPanelsDoNotOverlap) {
  PlotSpec spec;
  spec.x_label = "time t [s]";
  const QVector<double> t{0.0, 0.1, 0.2, 0.3};
  for (int i = 0; i < 6; ++i) {
    PlotPanelSpec ps{QStringLiteral("p%1").arg(i), "torque [N·m]", "N·m", {}, {}, true, {}};
    ps.series = {{"s", "s", "s", t, {-0.02, 0.03, 0.01, -0.015}, {Qt::blue}}};
    spec.panels.push_back(ps);
  }
  PlotPanel panel;
  panel.resize(600, 6 * PlotPanel::kMinPanelHeight);
  panel.setSpec(spec);
  panel.show();
  for (int i = 0; i < 3; ++i) {
    panel.grab();
    QCoreApplication::processEvents();
  }
  QCustomPlot* plot = panel.plot();
  ASSERT_EQ(plot->axisRectCount(), 6);
  for (int r = 0; r < plot->axisRectCount(); ++r) {
    QCPAxis* y = plot->axisRect(r)->axis(QCPAxis::atLeft);
    const int line = QFontMetrics(y->tickLabelFont()).height();
    QVector<double> ticks;
    for (double v : y->tickVector()) {
      if (y->range().contains(v)) ticks.push_back(y->coordToPixel(v));
    }
    ASSERT_GE(ticks.size(), 2) << "panel " << r;
    for (qsizetype k = 1; k < ticks.size(); ++k) {
      EXPECT_GE(std::abs(ticks[k] - ticks[k - 1]), line)
          << "panel " << r << ": " << ticks.size() << " ticks in " << plot->axisRect(r)->height()
          << " px";
    }
  }
}

// A random walk: every column of the reduction keeps its sample's extremes and ends, in order.
TEST(PlotDecimation, EveryColumnKeepsItsMinMaxFirstAndLast) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> step;
  const qsizetype n = 1'000'003;
  QVector<double> x(n), y(n);
  double v = 0.0;
  for (qsizetype i = 0; i < n; ++i) {
    x[i] = 1e-4 * static_cast<double>(i);
    y[i] = v += step(rng);
  }
  const int columns = 97;
  const double lo = x[1000], hi = x[900'000];
  const auto r = plot_detail::decimateMinMax(x, y, lo, hi, columns);
  EXPECT_LE(r.x.size(), 4 * columns + 2 * 4);
  EXPECT_TRUE(std::is_sorted(r.x.begin(), r.x.end()));
  // Reference: one pass over the samples inside [lo, hi], each into its column.
  const double w = (hi - lo) / columns;
  auto column = [&](double xi) { return static_cast<int>(std::floor((xi - lo) / w)); };
  std::vector<double> mn(columns + 1, INFINITY), mx(columns + 1, -INFINITY);
  std::vector<double> rmn = mn, rmx = mx;
  for (qsizetype i = 0; i < n; ++i) {
    if (x[i] < lo || x[i] > hi) continue;
    mn[column(x[i])] = std::min(mn[column(x[i])], y[i]);
    mx[column(x[i])] = std::max(mx[column(x[i])], y[i]);
  }
  for (qsizetype k = 0; k < r.x.size(); ++k) {
    if (r.x[k] < lo || r.x[k] > hi) continue;
    rmn[column(r.x[k])] = std::min(rmn[column(r.x[k])], r.y[k]);
    rmx[column(r.x[k])] = std::max(rmx[column(r.x[k])], r.y[k]);
  }
  EXPECT_EQ(rmn, mn);
  EXPECT_EQ(rmx, mx);
  // The samples just outside the range are there, so the line reaches the axis ends.
  EXPECT_EQ(r.x.front(), x[999]);
  EXPECT_EQ(r.x.back(), x[900'001]);
  // Every point is a sample of the series.
  for (qsizetype k = 0; k < r.x.size(); ++k) {
    const auto i = static_cast<qsizetype>(std::llround(r.x[k] / 1e-4));
    EXPECT_EQ(r.y[k], y[i]);
  }
}

// Issue 18/22: a long run is handed to QCustomPlot reduced to what the pixels show, the full
// data again once zoomed in far enough, and the cursor still reads the full series.
TEST(PlotPanel, ALongSeriesIsReducedToThePixelsAndRefinedOnZoom) {
  const qsizetype n = 2'000'000;
  QVector<double> t(n), y(n);
  for (qsizetype i = 0; i < n; ++i) {
    t[i] = 1e-5 * static_cast<double>(i);
    y[i] = std::sin(0.37 * static_cast<double>(i)) * (1.0 + t[i]);  // a fast oscillation
  }
  PlotSpec spec;
  spec.x_label = "time t [s]";
  PlotPanelSpec ps{"p", "value [1]", "1", {}, {}, true, {}};
  ps.series = {{"s", "s", "s", t, y, {Qt::blue}}};
  spec.panels = {ps};
  PlotPanel panel;
  panel.resize(800, 400);
  panel.setSpec(spec);
  auto data = panel.drawnData("p", "s");
  ASSERT_TRUE(data);
  EXPECT_EQ(panel.graphData("p", "s")->second, y);  // the series itself is kept
  EXPECT_LE(data->first.size(), 4 * plot_detail::kDecimationColumns + 8);
  // The extremes survive, so the fitted y range is the full data's.
  const auto [mn, mx] = std::minmax_element(y.begin(), y.end());
  EXPECT_EQ(*std::min_element(data->second.begin(), data->second.end()), *mn);
  EXPECT_EQ(*std::max_element(data->second.begin(), data->second.end()), *mx);
  // Zoomed to 1000 samples: every one of them is drawn.
  panel.plot()->axisRect(0)->axis(QCPAxis::atBottom)->setRange(5.0, 5.0 + 999e-5);
  QTest::qWait(100);
  data = panel.drawnData("p", "s");
  ASSERT_TRUE(data);
  qsizetype inside = 0;
  for (double x : data->first) inside += (x >= 5.0 && x <= 5.0 + 999e-5) ? 1 : 0;
  EXPECT_GE(inside, 999);
  // The cursor reads the series itself, not the reduction.
  panel.setCursorTime(5.00001);
  EXPECT_TRUE(panel.readoutText().contains(QString::number(y[500'001], 'g', 6)))
      << panel.readoutText().toStdString();
}

TEST(PlotPanel, DrawsTheSeriesItIsGiven) {
  PlotPanel panel;
  panel.resize(800, 500);
  panel.setSpec(twoPanels());
  auto data = panel.graphData("pos", "b_pos");
  ASSERT_TRUE(data);
  EXPECT_EQ(data->first, (QVector<double>{0.0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(data->second, (QVector<double>{0.0, 0.5, 1.0, 1.5}));
  EXPECT_FALSE(panel.graphData("pos", "nope"));
  // A short series is drawn as it is.
  EXPECT_EQ(panel.drawnData("pos", "b_pos"), data);
  EXPECT_EQ(panel.plot()->axisRectCount(), 2);
  EXPECT_EQ(panel.plot()->graphCount(), 3);
  const auto markers = panel.markerPositions("pos");
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_DOUBLE_EQ(markers[0].first, 0.1);
}

TEST(PlotPanel, TimeAxesAreLinkedAndResetFitsTheData) {
  PlotPanel panel;
  panel.resize(800, 500);
  panel.setSpec(twoPanels());
  QCPAxis* top = panel.plot()->axisRect(0)->axis(QCPAxis::atBottom);
  QCPAxis* bottom = panel.plot()->axisRect(1)->axis(QCPAxis::atBottom);
  EXPECT_DOUBLE_EQ(bottom->range().lower, 0.0);
  EXPECT_DOUBLE_EQ(bottom->range().upper, 0.3);
  top->setRange(0.1, 0.2);
  EXPECT_DOUBLE_EQ(bottom->range().lower, 0.1);
  EXPECT_DOUBLE_EQ(bottom->range().upper, 0.2);
  panel.resetView();
  EXPECT_DOUBLE_EQ(top->range().upper, 0.3);
}

TEST(PlotPanel, TheLegendShowsAndHidesAGroupInEveryPanel) {
  PlotPanel panel;
  panel.setSpec(twoPanels());
  auto* button = panel.findChild<QToolButton*>("legend_a");
  ASSERT_NE(button, nullptr);
  EXPECT_TRUE(button->isChecked());
  button->click();
  EXPECT_FALSE(panel.isGroupVisible("a"));
  int visible = 0;
  for (int i = 0; i < panel.plot()->graphCount(); ++i) visible += panel.plot()->graph(i)->visible();
  EXPECT_EQ(visible, 1);
  panel.setSpec(twoPanels());  // a new run keeps the choice
  EXPECT_FALSE(panel.isGroupVisible("a"));
  panel.setGroupVisible("a", true);
  EXPECT_TRUE(button->isChecked());
}

TEST(PlotPanel, TheCursorReadsEverySeriesAtOneTime) {
  PlotPanel panel;
  panel.setSpec(twoPanels());
  panel.setCursorTime(0.21);
  const QString text = panel.readoutText();
  EXPECT_TRUE(text.contains("t = 0.21 s")) << text.toStdString();
  EXPECT_TRUE(text.contains("a 2   b 1  rad")) << text.toStdString();
  EXPECT_TRUE(text.contains("ȧ 10  rad/s")) << text.toStdString();
  panel.setCursorTime(std::nullopt);
  EXPECT_TRUE(panel.readoutText().isEmpty());
}

TEST(PlotPanel, ExportsPngAndPdf) {
  QTemporaryDir dir;
  PlotPanel panel;
  panel.resize(640, 480);
  panel.setSpec(twoPanels());
  ASSERT_TRUE(panel.exportPng(dir.filePath("p.png"), 640, 400));
  EXPECT_EQ(QImage(dir.filePath("p.png")).size(), QSize(640, 400));
  ASSERT_TRUE(panel.exportPdf(dir.filePath("p.pdf"), 640, 400));
  EXPECT_GT(QFileInfo(dir.filePath("p.pdf")).size(), 1000);
}

// An edit's re-run (same panels) is drawn at once with 1-pixel cosmetic pens, Qt's fast stroking
// path, and redrawn with the spec's pens when the edits pause or before an export.
TEST(PlotPanel, AReRunIsADraftUntilTheEditsPause) {
  PlotPanel panel;
  panel.resize(640, 480);
  PlotSpec spec = twoPanels();
  spec.panels[0].series[0].style = {Qt::blue, Qt::DashLine, 1.6};
  panel.setSpec(spec);
  EXPECT_FALSE(panel.isDraft());  // a new view is drawn in full
  EXPECT_DOUBLE_EQ(panel.plot()->graph(0)->pen().widthF(), 1.6);
  panel.setSpec(spec);
  ASSERT_TRUE(panel.isDraft());
  EXPECT_TRUE(panel.plot()->graph(0)->pen().isCosmetic());
  EXPECT_DOUBLE_EQ(panel.plot()->graph(0)->pen().widthF(), 1.0);
  EXPECT_EQ(panel.plot()->graph(0)->pen().style(), Qt::DashLine);
  QTest::qWait(PlotPanel::kQualityDelayMs + 150);
  EXPECT_FALSE(panel.isDraft());
  EXPECT_FALSE(panel.plot()->graph(0)->pen().isCosmetic());
  EXPECT_DOUBLE_EQ(panel.plot()->graph(0)->pen().widthF(), 1.6);
  // An export never shows the draft.
  panel.setSpec(spec);
  ASSERT_TRUE(panel.isDraft());
  QTemporaryDir dir;
  ASSERT_TRUE(panel.exportPng(dir.filePath("p.png"), 640, 400));
  EXPECT_FALSE(panel.isDraft());
  EXPECT_DOUBLE_EQ(panel.plot()->graph(0)->pen().widthF(), 1.6);
  // A different set of panels is a new view.
  panel.setSpec(spec);
  spec.panels.pop_back();
  panel.setSpec(spec);
  EXPECT_FALSE(panel.isDraft());
}

TEST(PlotPanel, AReRunReplacesTheDataInPlaceWithOneReplot) {
  PlotPanel panel;
  panel.resize(800, 500);
  PlotSpec spec = twoPanels();
  panel.setSpec(spec);
  // QPointer: an address alone could be reused by a rebuild.
  const QPointer<QCPGraph> graph = panel.plot()->graph(0);
  const QPointer<QCPAxisRect> rect = panel.plot()->axisRect(0);
  QTest::qWait(20);
  int replots = 0;
  QObject::connect(panel.plot(), &QCustomPlot::afterReplot, [&] { ++replots; });
  // New data and one spike fewer: the same graphs and axis rects take the new values.
  spec.panels[0].series[1].y = {0.0, 0.25, 0.5, 0.75};
  spec.panels[0].markers.pop_back();
  spec.panels[0].markers[0].x = 0.2;
  spec.panels[1].series[0].x = {0.0, 0.2, 0.4, 0.6};
  panel.setSpec(spec);
  EXPECT_EQ(replots, 1);  // one frame per edit, no queued second one
  QTest::qWait(20);
  EXPECT_EQ(replots, 1);
  ASSERT_TRUE(graph && rect);
  EXPECT_EQ(panel.plot()->graph(0), graph.data());
  EXPECT_EQ(panel.plot()->axisRect(0), rect.data());
  EXPECT_EQ(panel.plot()->graphCount(), 3);
  EXPECT_EQ(panel.graphData("pos", "b_pos")->second, (QVector<double>{0.0, 0.25, 0.5, 0.75}));
  const auto markers = panel.markerPositions("pos");
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_DOUBLE_EQ(markers[0].first, 0.2);
  EXPECT_EQ(panel.plot()->itemCount(), 1 * 2 + 2 * 2);  // a tracer and a label; cursor items
  // The view was not zoomed, so it fits the new data.
  EXPECT_DOUBLE_EQ(panel.plot()->axisRect(1)->axis(QCPAxis::atBottom)->range().upper, 0.6);
  panel.setCursorTime(0.4);
  EXPECT_NE(panel.readoutText().indexOf(QStringLiteral("ȧ 10")), -1)
      << panel.readoutText().toStdString();
  // A different style is a new layout: rebuilt.
  spec.panels[0].series[0].style.color = Qt::green;
  panel.setSpec(spec);
  EXPECT_FALSE(rect);
  EXPECT_EQ(panel.plot()->graph(0)->pen().color(), QColor(Qt::green));
}

TEST(PlotPanel, APanelCanBeHidden) {
  PlotPanel panel;
  panel.setSpec(twoPanels());
  panel.setPanelVisible("vel", false);
  EXPECT_EQ(panel.plot()->axisRectCount(), 1);
  EXPECT_FALSE(panel.graphData("vel", "a_vel"));
  panel.setPanelVisible("vel", true);
  EXPECT_TRUE(panel.graphData("vel", "a_vel"));
}

}  // namespace
}  // namespace flexteach::ui
