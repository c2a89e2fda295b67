// Run → Tune γ… and Run → Robustness…: the dialogs run the core's studies off the GUI thread,
// plot what the core computed, apply the recommended γ as an undoable edit and save the study.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QCoreApplication>
#include <QPixmap>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <algorithm>

#include "flexteach/common/validate.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/study_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/study_presenter.hpp"
#include "flexteach/ui/presenters/study_view_model.hpp"
#include "flexteach/ui/views/study_dialog.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::saveShot;
using test::waitFor;

// FLEXTEACH_SHOT_DIR=docs/screenshots regenerates the README's pictures of the dialogs.
pipeline::TuneResult tuneUnderTorque(double torque) {
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits = {};
  p.belt.motion.motor_limits.torque = torque;
  pipeline::TuneParams tp;
  tp.scan_points = 11;
  auto r = pipeline::tuneGamma(p, tp);
  EXPECT_TRUE(r && r->recommended);
  return *r;
}

TEST(StudyViewModel, TheTradeOffPlotsCarryTheLimitAndTheChosenPoint) {
  const auto r = tuneUnderTorque(0.02);
  const PlotSpec spec = tunePlotSpec(r);
  EXPECT_TRUE(spec.x_log);
  EXPECT_TRUE(spec.x_label.contains(QStringLiteral("[rad/s]")));
  const PlotPanelSpec* torque = nullptr;
  for (const auto& p : spec.panels) {
    EXPECT_TRUE(p.y_label.contains(QLatin1Char('['))) << p.y_label.toStdString();
    if (p.id == QStringLiteral("torque")) torque = &p;
  }
  ASSERT_NE(torque, nullptr);
  // Every run of the study is on the curve, in increasing γ; the limit line is at 0.02 N·m.
  ASSERT_EQ(torque->series.size(), 2u);
  EXPECT_EQ(torque->series[0].x.size(),
            static_cast<qsizetype>(r.scan.size() + r.refinement.size()));
  EXPECT_TRUE(std::is_sorted(torque->series[0].x.begin(), torque->series[0].x.end()));
  EXPECT_EQ(torque->series[1].id, QStringLiteral("limit"));
  EXPECT_DOUBLE_EQ(torque->series[1].y[0], 0.02);
  ASSERT_EQ(torque->markers.size(), 2u);  // the project's γ and the recommendation
  EXPECT_DOUBLE_EQ(torque->markers[1].x, r.recommended->gamma);
  EXPECT_DOUBLE_EQ(torque->markers[1].y, r.recommended->peak_torque);
  EXPECT_TRUE(tuneSummary(r).contains(QStringLiteral("Recommended")));
}

// Issue 20.7: every legend entry has its own look, and every series belongs to one of them.
TEST(StudyViewModel, TheTuneLegendHasOneEntryPerStyleCoveringEverySeries) {
  const PlotSpec spec = tunePlotSpec(tuneUnderTorque(0.02));
  for (std::size_t i = 0; i < spec.legend.size(); ++i) {
    for (std::size_t j = i + 1; j < spec.legend.size(); ++j) {
      const auto& a = spec.legend[i].style;
      const auto& b = spec.legend[j].style;
      EXPECT_FALSE(a.color == b.color && a.pen == b.pen)
          << spec.legend[i].label.toStdString() << " / " << spec.legend[j].label.toStdString();
    }
  }
  for (const auto& panel : spec.panels) {
    for (const auto& series : panel.series) {
      const auto entry =
          std::find_if(spec.legend.begin(), spec.legend.end(),
                       [&](const LegendEntry& e) { return e.group == series.group; });
      ASSERT_NE(entry, spec.legend.end()) << series.id.toStdString();
      EXPECT_EQ(entry->style.color, series.style.color) << series.id.toStdString();
    }
  }
}

// Issue 20.7: after "Use γ", the markers no longer call the old γ the project's.
TEST(StudyViewModel, TheMarkersFollowTheProjectsGammaAfterApplying) {
  const auto r = tuneUnderTorque(0.02);
  ASSERT_TRUE(r.project_point);
  auto labels = [](const PlotSpec& spec) {
    QStringList out;
    for (const auto& m : spec.panels.front().markers) out << m.label;
    return out.join(QLatin1Char('|'));
  };
  const QString before = labels(tunePlotSpec(r, r.project_point->gamma));
  EXPECT_TRUE(before.contains(QStringLiteral("project γ = 130"))) << before.toStdString();
  const double applied =
      roundSignificant(r.recommended->gamma, kShownGammaDigits, Rounding::kTowardZero);
  const QString after = labels(tunePlotSpec(r, applied));
  EXPECT_FALSE(after.contains(QStringLiteral("project γ = 130"))) << after.toStdString();
  EXPECT_TRUE(after.contains(QStringLiteral("study start γ = 130"))) << after.toStdString();
  EXPECT_TRUE(after.contains(QStringLiteral("applied = recommended γ"))) << after.toStdString();
  // Edited to something else: the recommendation is only recommended.
  const QString edited = labels(tunePlotSpec(r, 150.0));
  EXPECT_TRUE(edited.contains(QStringLiteral("study start γ"))) << edited.toStdString();
  EXPECT_FALSE(edited.contains(QStringLiteral("applied"))) << edited.toStdString();
}

TEST(StudyViewModel, TheRobustnessPlotIsTheCoresGrid) {
  pipeline::RobustnessParams rp;
  rp.points = 5;
  rp.monte_carlo = 10;
  auto r = pipeline::robustness(io::defaultProject(), rp);
  ASSERT_TRUE(r);
  const PlotSpec spec = robustnessPlotSpec(*r);
  ASSERT_EQ(spec.panels.size(), 3u);
  EXPECT_TRUE(spec.panels[0].y_log);
  const QVector<double> x = {-20, -10, 0, 10, 20};
  ASSERT_EQ(spec.panels[0].series[0].x.size(), x.size());
  for (qsizetype k = 0; k < x.size(); ++k) EXPECT_NEAR(spec.panels[0].series[0].x[k], x[k], 1e-12);
  EXPECT_DOUBLE_EQ(spec.panels[0].series[0].y[2], r->nominal.residual_vibration);
  const PlotSpec mc = monteCarloPlotSpec(*r);
  ASSERT_EQ(mc.panels.size(), 1u);
  EXPECT_EQ(mc.panels[0].series[0].x.size(), 10);
  EXPECT_DOUBLE_EQ(mc.panels[0].series[0].y.back(), 100.0);
  EXPECT_TRUE(robustnessSummary(*r).contains(QStringLiteral("Monte Carlo")));
}

TEST(StudyDialogs, TuneRunsAppliesTheGammaAndSavesTheStudy) {
  QTemporaryDir dir;
  io::Project p = io::defaultProject();
  p.belt.motion.motor_limits.torque = 0.02;
  MainWindow window(p, nullptr, pipelineRunFunction(), dir.filePath(QStringLiteral("e.sqlite")));
  StudyDialog* dialog = window.studies()->showTune();
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->torqueLimitCheck()->isChecked());  // the project's limit
  dialog->pointsBox()->setValue(11);
  QSignalSpy done(window.studies()->presenter(), &StudyPresenter::tuneFinished);
  dialog->runButton()->click();
  EXPECT_TRUE(window.studies()->presenter()->isBusy());
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; }));
  const auto& r = window.studies()->presenter()->tuneResult();
  ASSERT_TRUE(r && r->recommended);
  EXPECT_LE(r->recommended->peak_torque, 0.02);
  EXPECT_TRUE(dialog->plot()->graphData(QStringLiteral("torque"), QStringLiteral("torque")));
  // The largest a_max at that γ, from the core, in the summary.
  const auto& max = window.studies()->presenter()->maxLimits();
  ASSERT_TRUE(max && max->max_a_max);
  EXPECT_DOUBLE_EQ(max->gamma, r->recommended->gamma);
  EXPECT_TRUE(dialog->summaryText().contains(QStringLiteral("a_max = ")));
  saveShot(dialog, "tune-gamma.png");
  ASSERT_TRUE(dialog->applyButton()->isEnabled());
  // What the button says is what is set: 4 significant digits, not above the recommendation.
  const double shown = dialog->applyButton()->text().section(' ', 3, 3).toDouble();
  EXPECT_LE(shown, r->recommended->gamma);
  EXPECT_GT(shown, r->recommended->gamma * (1 - 2e-3));
  dialog->applyButton()->click();
  EXPECT_EQ(window.document()->project().belt.compensation.gamma, shown);
  window.document()->undoStack()->undo();
  EXPECT_DOUBLE_EQ(window.document()->project().belt.compensation.gamma, 130.0);
  // Save to Log stores a "tune" run.
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] { return experiments->isOpen() && experiments->pending() == 0; }));
  QSignalSpy saved(experiments, &ExperimentsPresenter::runSaved);
  dialog->saveButton()->click();
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && experiments->pending() == 0; }));
  bool found = false;
  for (const auto& run : experiments->runs()) found = found || run.kind == "tune";
  EXPECT_TRUE(found);
  dialog->close();
  window.document()->undoStack()->setClean();
}

TEST(StudyDialogs, RobustnessWithMonteCarloShowsBothPlots) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  StudyDialog* dialog = window.studies()->showRobustness();
  dialog->pointsBox()->setValue(21);
  dialog->monteCarloBox()->setValue(64);
  QSignalSpy done(window.studies()->presenter(), &StudyPresenter::robustnessFinished);
  dialog->runButton()->click();
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; }));
  EXPECT_FALSE(dialog->monteCarloPlot()->isHidden());
  EXPECT_TRUE(dialog->plot()->graphData(QStringLiteral("residual"), QStringLiteral("ff")));
  EXPECT_TRUE(dialog->summaryText().contains(QStringLiteral("Monte Carlo")));
  saveShot(dialog, "robustness.png");
  dialog->close();
  window.document()->undoStack()->setClean();
}

}  // namespace
}  // namespace flexteach::ui
