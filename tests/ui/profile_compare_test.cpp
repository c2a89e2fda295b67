// Run → Compare Trapezoid / S-curve: the table and plots are the core's comparison, the dialog
// runs it off the GUI thread, Use S-curve is one undo step, Save to Log stores a "profiles" run.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/profile_compare_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/profile_compare_presenter.hpp"
#include "flexteach/ui/presenters/profile_compare_view_model.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/number_spin_box.hpp"
#include "flexteach/ui/views/profile_compare_dialog.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::saveShot;
using test::waitFor;

TEST(ProfileTable, OneRowPerProfileAndCompensationWithUnits) {
  pipeline::ProfileComparisonParams params;
  params.j_max = 2e6;
  auto c = pipeline::compareProfiles(io::defaultProject(), params);
  ASSERT_TRUE(c) << c.error().message;
  const ComparisonTable t = profileTable(*c);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0][0], QStringLiteral("trapezoid"));
  EXPECT_EQ(t.rows[2][0], QStringLiteral("S-curve"));
  EXPECT_EQ(t.rows[3][1], QStringLiteral("none"));
  EXPECT_EQ(t.rows[2][2], QString::number(c->rows[2].move_time, 'g', 5));
  EXPECT_EQ(t.rows[2][6], QString::number(c->rows[2].peak_torque, 'g', 4));
  for (int col = 2; col < t.headers.size(); ++col) {
    EXPECT_TRUE(t.headers[col].contains(QLatin1Char('['))) << t.headers[col].toStdString();
  }
  EXPECT_TRUE(t.title.contains(QStringLiteral("2e+06 rad/s³")));
}

TEST(ProfileTable, PlotShowsBothFeedForwardRunsFromTheCore) {
  auto c = pipeline::compareProfiles(io::defaultProject());
  ASSERT_TRUE(c) << c.error().message;
  const PlotSpec spec = profileComparePlot(*c);
  ASSERT_EQ(spec.panels.size(), 4u);
  EXPECT_EQ(spec.panels[0].id, QStringLiteral("acceleration"));
  EXPECT_EQ(spec.panels[0].series.size(), 2u);  // the objectives
  const PlotPanelSpec& spike = spec.panels[3];
  EXPECT_EQ(spike.id, QStringLiteral("spike"));
  ASSERT_EQ(spike.series.size(), 4u);
  EXPECT_EQ(spike.series[1].id, QStringLiteral("scurve"));
  const auto& s = c->scurve.compensated;
  const Eigen::Index k = s.motor_vel.size() / 3;
  EXPECT_EQ(spike.series[1].y[static_cast<int>(k)], s.motor_vel[k] - s.load_vel[k]);
  EXPECT_TRUE(spec.legend[0].visible);
  EXPECT_FALSE(spec.legend[2].visible);  // no compensation: hidden at first
  for (const auto& p : spec.panels) EXPECT_TRUE(p.y_label.contains(QLatin1Char('[')));
}

// FLEXTEACH_SHOT_DIR=docs/screenshots regenerates the README's picture of the dialog.
TEST(ProfileCompareDialog, RunsFromTheMenuAppliesJerkAndSaves) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  ProfileComparePresenter* presenter = window.profiles()->presenter();
  QSignalSpy done(presenter, &ProfileComparePresenter::finished);
  ProfileCompareDialog* dialog = window.profiles()->showDialog();  // starts a comparison
  ASSERT_NE(dialog, nullptr);
  // Running, or already done: a comparison that finishes before QFuture::then attaches its
  // continuation is delivered at once (the S-curve recursion made it that fast; this was the
  // flake noted in session 8).
  EXPECT_TRUE(presenter->isBusy() || done.count() == 1);
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; }));
  ASSERT_TRUE(presenter->result());
  EXPECT_EQ(presenter->result()->j_max_source, "belt mode");
  EXPECT_EQ(dialog->table()->rowCount(), 4);
  EXPECT_TRUE(dialog->plot()->graphData(QStringLiteral("torque"), QStringLiteral("scurve")));
  EXPECT_DOUBLE_EQ(dialog->jerkField()->value(), *presenter->result()->params.j_max);

  // An entered jerk limit is used as entered.
  dialog->automaticJerk()->setChecked(false);
  dialog->jerkField()->setValue(2e6);
  dialog->compareButton()->click();
  ASSERT_TRUE(waitFor([&] { return done.count() == 2; }));
  EXPECT_EQ(presenter->result()->j_max_source, "option");
  EXPECT_EQ(*presenter->result()->params.j_max, 2e6);
  EXPECT_EQ(dialog->table()->item(2, 0)->text(), QStringLiteral("S-curve"));
  saveShot(dialog, "trapezoid-vs-scurve.png");

  // Use S-curve: the project's j_max, one undo step.
  ASSERT_TRUE(dialog->applyButton()->isEnabled());
  dialog->applyButton()->click();
  ASSERT_TRUE(window.document()->project().belt.motion.j_max);
  EXPECT_EQ(*window.document()->project().belt.motion.j_max, 2e6);
  window.document()->undoStack()->undo();
  EXPECT_FALSE(window.document()->project().belt.motion.j_max);

  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] { return experiments->isOpen() && experiments->pending() == 0; }));
  QSignalSpy saved(experiments, &ExperimentsPresenter::runSaved);
  dialog->saveButton()->click();
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && experiments->pending() == 0; }));
  bool found = false;
  for (const auto& run : experiments->runs()) found = found || run.kind == "profiles";
  EXPECT_TRUE(found);
  dialog->close();
  window.document()->undoStack()->setClean();
}

TEST(ProfileCompareDialog, ArmProjectGivesAMessage) {
  ProjectDocument document;
  io::Project arm;
  arm.kind = io::ProjectKind::kArm;
  document.reset(arm, QString());
  ProfileComparePresenter presenter(&document);
  QSignalSpy failed(&presenter, &ProfileComparePresenter::failed);
  presenter.run({});
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("belt projects")));
  EXPECT_FALSE(presenter.isBusy());
}

}  // namespace
}  // namespace flexteach::ui
