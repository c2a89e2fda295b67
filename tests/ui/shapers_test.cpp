// Run → Compare Input Shapers: the table is the core's comparison, row for row, with units.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include "flexteach/ui/app/shapers_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::waitFor;

TEST(ShaperTable, OneRowPerMethodWithUnits) {
  auto c = pipeline::compareShapers(io::defaultProject());
  ASSERT_TRUE(c) << c.error().message;
  const ComparisonTable t = shaperTable(*c);
  ASSERT_EQ(t.rows.size(), c->rows.size());
  EXPECT_EQ(t.rows[0][0], QStringLiteral("none"));
  EXPECT_EQ(t.rows[0][6], QStringLiteral("none"));  // no band for the unshaped move
  EXPECT_EQ(t.rows[2][0], QStringLiteral("ZV"));
  EXPECT_EQ(t.rows[2][4], QString::number(c->rows[2].residual_vibration, 'g', 3));
  EXPECT_TRUE(t.headers[4].contains(QStringLiteral("[rad]")));
  EXPECT_TRUE(t.headers[5].contains(QStringLiteral("[N·m]")));
  EXPECT_TRUE(t.title.contains(QStringLiteral("389.27 Hz")));
  EXPECT_EQ(comparisonTableText(t).count(QLatin1Char('\n')), 2 + static_cast<int>(t.rows.size()));
}

TEST(ShaperTable, TheMenuRunsOffTheGuiThreadAndShowsTheTable) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  QSignalSpy done(window.shapers(), &ShapersController::finished);
  window.shapers()->showDialog();
  EXPECT_TRUE(window.shapers()->isBusy());
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; }));
  QTableWidget* table = nullptr;
  for (QWidget* w : QApplication::topLevelWidgets()) {
    if (w->objectName() == QStringLiteral("shaperDialog")) table = w->findChild<QTableWidget*>();
  }
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->rowCount(), 6);
  EXPECT_EQ(table->item(1, 0)->text(), QStringLiteral("feed-forward"));
  // The robustness curves: every method's residual on the K_L-error grid, from the core.
  auto* plot = table->window()->findChild<PlotPanel*>(QStringLiteral("shaperPlot"));
  ASSERT_NE(plot, nullptr);
  const auto ff = plot->graphData(QStringLiteral("residual"), QStringLiteral("feed-forward"));
  ASSERT_TRUE(ff);
  EXPECT_EQ(ff->first.size(), 31);
  EXPECT_TRUE(plot->graphData(QStringLiteral("residual"), QStringLiteral("ZV")));
  table->window()->close();
  window.document()->undoStack()->setClean();
}

}  // namespace
}  // namespace flexteach::ui
