// The main window on a commissioning laptop (1024×700) and on a desktop (1920×1000): the plots
// get the space (docks tabbed below DockLayout's thresholds, each panel at least
// PlotPanel::kMinPanelHeight, the plot scrolling), the legend is one row that scrolls, no metric
// name or value is cut, and no parameter field is under the scroll bar.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QHeaderView>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyleOptionViewItem>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <memory>

#include "flexteach/ui/app/dock_layout.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/file_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/metrics_view.hpp"
#include "flexteach/ui/views/parameter_panel.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

std::unique_ptr<MainWindow> windowAt(int width, int height, const char* example) {
  auto w = std::make_unique<MainWindow>(io::defaultProject());
  w->runPresenter()->setDebounce(0);
  w->resize(width, height);
  w->show();
  if (example != nullptr) {
    EXPECT_TRUE(w->files()->openExample(example));
  }
  EXPECT_TRUE(waitFor([&] {
    return !w->runPresenter()->isBusy() && w->runPresenter()->runsInFlight() == 0 &&
           !w->plotPanel()->spec().panels.empty();
  }));
  QApplication::processEvents();
  return w;
}

QDockWidget* dockNamed(MainWindow& w, const char* name) {
  return w.findChild<QDockWidget*>(QString::fromLatin1(name));
}

// Every metric's name and value fit their columns (nothing elided with "…").
void expectMetricsNotCut(MainWindow& w) {
  dockNamed(w, "metricsDock")->raise();
  QApplication::processEvents();
  QTreeWidget* tree = w.metricsView()->tree();
  int rows = 0;
  for (int s = 0; s < tree->topLevelItemCount(); ++s) {
    QTreeWidgetItem* section = tree->topLevelItem(s);
    if (section->text(0) == QStringLiteral("Warnings")) continue;  // sentences: in the tooltip
    for (int i = 0; i < section->childCount(); ++i) {
      QTreeWidgetItem* item = section->child(i);
      for (int c = 0; c < 3; ++c) {
        // The delegate's own width for the text (and icon) against the cell it is drawn in:
        // narrower would elide it.
        const QModelIndex index = tree->indexFromItem(item, c);
        QStyleOptionViewItem option;
        option.initFrom(tree->viewport());
        option.font = tree->font();
        option.decorationSize = tree->iconSize();
        const int needed = tree->itemDelegate()->sizeHint(option, index).width();
        EXPECT_LE(needed, tree->visualRect(index).width())
            << item->text(0).toStdString() << " [" << c << "] " << item->text(c).toStdString();
      }
      ++rows;
    }
  }
  EXPECT_GT(rows, 20);
  // The columns fit the view: no sideways scrolling of the metrics.
  EXPECT_LE(tree->header()->length(), tree->viewport()->width());
}

// Every legend entry at its full size, in one row.
void expectLegendOneRow(PlotPanel& plot) {
  const auto buttons = plot.legendButtons();
  ASSERT_GE(buttons.size(), 5u);
  for (QToolButton* b : buttons) {
    EXPECT_GE(b->width(), b->sizeHint().width()) << b->text().toStdString();
    EXPECT_EQ(b->y(), buttons.front()->y()) << b->text().toStdString();
  }
}

void expectFieldsBesideTheScrollBar(ParameterPanel& params) {
  QWidget* viewport = params.scrollArea()->viewport();
  int fields = 0;
  for (const ParamMeta& meta : paramTable(io::ProjectKind::kBelt)) {
    QWidget* editor = params.editor(meta.key);
    if (editor == nullptr || !editor->isVisibleTo(&params)) continue;
    const QPoint right = editor->mapTo(viewport, QPoint(editor->width(), 0));
    EXPECT_LE(right.x(), viewport->width()) << meta.key;
    ++fields;
  }
  EXPECT_GT(fields, 10);
}

TEST(SmallScreen, At1024x700ThePlotsGetTheSpace) {
  auto w = windowAt(1024, 700, nullptr);
  DockLayout* layout = w->dockLayout();
  EXPECT_TRUE(layout->narrow());
  EXPECT_TRUE(layout->low());
  QDockWidget* params = dockNamed(*w, "parametersDock");
  const auto tabs = w->tabifiedDockWidgets(params);
  EXPECT_TRUE(tabs.contains(dockNamed(*w, "metricsDock")));
  EXPECT_TRUE(tabs.contains(w->experiments()->dock()));

  PlotPanel* plot = w->plotPanel();
  const QWidget* viewport = plot->plotScroll()->viewport();
  // Was ~250 × 270 px with three docks beside each other; now the tabbed docks are as narrow as
  // the Parameters' fields allow and the plots get the rest.
  EXPECT_GE(viewport->width(), 520);
  EXPECT_LE(params->width(), params->minimumSizeHint().width() + 24);
  EXPECT_GE(viewport->height(), 450);
  const auto heights = plot->panelHeights();
  ASSERT_GE(heights.size(), 5u);
  for (int h : heights) EXPECT_GE(h, PlotPanel::kMinPanelHeight - 12);
  // Panels that do not fit scroll instead of shrinking.
  EXPECT_GE(plot->plot()->height(), static_cast<int>(heights.size()) * PlotPanel::kMinPanelHeight);
  expectLegendOneRow(*plot);
  expectFieldsBesideTheScrollBar(*w->parameterPanel());
  expectMetricsNotCut(*w);
  w->document()->undoStack()->setClean();
}

TEST(SmallScreen, At1920x1000TheDocksAreBesideThePlots) {
  auto w = windowAt(1920, 1000, nullptr);
  EXPECT_FALSE(w->dockLayout()->narrow());
  EXPECT_FALSE(w->dockLayout()->low());
  EXPECT_EQ(w->dockWidgetArea(dockNamed(*w, "metricsDock")), Qt::RightDockWidgetArea);
  EXPECT_EQ(w->dockWidgetArea(w->experiments()->dock()), Qt::BottomDockWidgetArea);
  PlotPanel* plot = w->plotPanel();
  EXPECT_FALSE(plot->plotScroll()->verticalScrollBar()->isVisible());
  EXPECT_FALSE(plot->legendScroll()->horizontalScrollBar()->isVisible());
  expectLegendOneRow(*plot);
  expectFieldsBesideTheScrollBar(*w->parameterPanel());
  expectMetricsNotCut(*w);
  // Shrinking and growing again puts the docks back.
  w->resize(1024, 700);
  QApplication::processEvents();
  EXPECT_TRUE(w->dockLayout()->narrow());
  w->resize(1920, 1000);
  QApplication::processEvents();
  EXPECT_FALSE(w->dockLayout()->narrow());
  EXPECT_EQ(w->dockWidgetArea(dockNamed(*w, "metricsDock")), Qt::RightDockWidgetArea);
  EXPECT_EQ(w->dockWidgetArea(w->experiments()->dock()), Qt::BottomDockWidgetArea);
  w->document()->undoStack()->setClean();
}

}  // namespace
}  // namespace flexteach::ui
