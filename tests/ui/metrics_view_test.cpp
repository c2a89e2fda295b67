#include <gtest/gtest.h>

#include <QTreeWidget>

#include "flexteach/ui/views/metrics_view.hpp"

namespace flexteach::ui {
namespace {

MetricsReport report(const QString& spike) {
  MetricsReport r;
  r.rows = {{"Motion", "move time", "0.267", "s", {}, Severity::kInfo},
            {"Spikes", "largest spike", spike, "rad/s", "tip", Severity::kInfo}};
  return r;
}

TEST(MetricsView, AReRunUpdatesTheValuesAndKeepsTheTreeAsTheUserLeftIt) {
  MetricsView view;
  view.setReport(report("0.5"));
  QTreeWidget* tree = view.tree();
  ASSERT_EQ(tree->topLevelItemCount(), 2);
  QTreeWidgetItem* spikes = tree->topLevelItem(1);
  spikes->setExpanded(false);  // the user folded a section
  view.setReport(report("0.25"));
  EXPECT_EQ(tree->topLevelItem(1), spikes);
  EXPECT_FALSE(spikes->isExpanded());
  EXPECT_EQ(spikes->child(0)->text(1), QStringLiteral("0.25"));
  EXPECT_EQ(spikes->child(0)->toolTip(1), QStringLiteral("tip"));
  // Different rows: rebuilt, every section open again.
  MetricsReport more = report("0.1");
  more.rows.push_back({"Warnings", "limit", "velocity at its limit", "1", {}, Severity::kWarning});
  view.setReport(more);
  ASSERT_EQ(tree->topLevelItemCount(), 3);
  EXPECT_TRUE(tree->topLevelItem(1)->isExpanded());
  EXPECT_EQ(tree->topLevelItem(1)->child(0)->text(1), QStringLiteral("0.1"));
  EXPECT_EQ(tree->topLevelItem(2)->child(0)->text(0), QStringLiteral("velocity at its limit"));
  EXPECT_TRUE(tree->topLevelItem(2)->child(0)->text(2).isEmpty());  // unit "1" is not shown
  // The value column fits its widest value.
  view.setReport(report("0.123456789012345678901234567890"));
  EXPECT_GE(tree->columnWidth(1), tree->fontMetrics().horizontalAdvance(
                                      QStringLiteral("0.123456789012345678901234567890")));
}

}  // namespace
}  // namespace flexteach::ui
