// Run → Identify Model…: the dialog reads a measured log written here from the simulator with a
// known drive model, guesses its columns, fits off the GUI thread, shows the table and the fit
// plot, and applies the identified model to the project as one undo step.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QLineEdit>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/identification/identify_belt.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/identify_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/identify_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/identify_dialog.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using identification::BeltParam;
using test::saveShot;
using test::waitFor;

// The paper's belt, uncompensated: its taught data (the trapezoid) excites the belt mode.
io::Project startProject() {
  io::Project p = io::defaultProject();
  p.belt.compensation.method = compensation::Method::kNone;
  return p;
}

belt::BeltParams truth() {
  belt::BeltParams b = startProject().belt.drive;
  b.J_M *= 1.3;
  b.J_L *= 0.8;
  b.K_L *= 1.3;
  b.D_L *= 0.8;
  return b;
}

// time [ms], motor [deg], load [deg]; late by 2 samples; white noise 1e-5 rad (seeded).
void writeLog(const std::string& file) {
  const auto r = trajectory::planTrajectory(startProject().belt.motion);
  auto sim = simulation::simulateNumeric(*belt::makeBeltModel(truth()), r->pos, r->T);
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 1e-5);
  std::ofstream out(file);
  out << "time [ms],motor [deg],load [deg]\n";
  const double deg = 180.0 / std::numbers::pi;
  char line[160];
  for (Eigen::Index i = 0; i < r->pos.size(); ++i) {
    const Eigen::Index k = i - 2;
    const double m = (k < 0 ? 0.0 : sim->motor_pos[k]) + noise(gen);
    const double l = (k < 0 ? 0.0 : sim->load_pos[k]) + noise(gen);
    std::snprintf(line, sizeof line, "%.12g,%.12g,%.12g\n", static_cast<double>(i) * r->T * 1e3,
                  m * deg, l * deg);
    out << line;
  }
}

// A path typed into "Measured log" and Enter loads the log (the field was read-only); a wrong
// path says why.
TEST(IdentifyDialog, ATypedPathLoadsTheLog) {
  QTemporaryDir dir;
  const QString log = dir.filePath(QStringLiteral("typed.csv"));
  writeLog(log.toStdString());
  MainWindow window(startProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  IdentifyDialog* dialog = window.identify()->showDialog();
  ASSERT_NE(dialog, nullptr);
  auto* presenter = window.identify()->presenter();
  QSignalSpy failed(presenter, &IdentifyPresenter::failed);
  QLineEdit* field = dialog->pathField();
  ASSERT_FALSE(field->isReadOnly());
  field->setText(dir.filePath(QStringLiteral("missing.csv")));
  QTest::keyClick(field, Qt::Key_Return);
  ASSERT_EQ(failed.count(), 1);
  EXPECT_TRUE(failed.at(0).at(0).toString().contains(QStringLiteral("missing.csv")))
      << failed.at(0).at(0).toString().toStdString();
  EXPECT_FALSE(dialog->fitButton()->isEnabled());
  field->setText(log);
  QTest::keyClick(field, Qt::Key_Return);
  EXPECT_EQ(presenter->logPath(), log);
  EXPECT_EQ(dialog->columnBox(2)->currentText(), QStringLiteral("motor [deg]"));
  EXPECT_TRUE(dialog->fitButton()->isEnabled());
}

TEST(IdentifyDialog, FitsShowsTheTableAndAppliesAsOneUndoStep) {
  QTemporaryDir dir;
  const QString log = dir.filePath(QStringLiteral("measured.csv"));
  writeLog(log.toStdString());
  MainWindow window(startProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  IdentifyDialog* dialog = window.identify()->showDialog();
  ASSERT_NE(dialog, nullptr);
  EXPECT_FALSE(dialog->fitButton()->isEnabled());  // no log yet
  ASSERT_TRUE(dialog->setLogPath(log));
  // The columns are guessed from the headers, units shown.
  EXPECT_EQ(dialog->columnBox(0)->currentText(), QStringLiteral("time [ms]"));
  EXPECT_EQ(dialog->columnBox(1)->currentData().toInt(), -1);  // no input: the project's
  EXPECT_EQ(dialog->columnBox(2)->currentText(), QStringLiteral("motor [deg]"));
  EXPECT_EQ(dialog->columnBox(3)->currentText(), QStringLiteral("load [deg]"));
  EXPECT_TRUE(dialog->freeBox(BeltParam::kK_L)->isChecked());
  EXPECT_FALSE(dialog->freeBox(BeltParam::kKp)->isChecked());
  ASSERT_TRUE(dialog->fitButton()->isEnabled());

  auto* presenter = window.identify()->presenter();
  QSignalSpy done(presenter, &IdentifyPresenter::finished);
  dialog->fitButton()->click();
  EXPECT_TRUE(presenter->isBusy());
  auto* progress = dialog->findChild<QProgressBar*>();
  ASSERT_NE(progress, nullptr);
  EXPECT_EQ(progress->maximum(), 0);  // a busy indicator, never a full bar, while fitting
  EXPECT_EQ(dialog->summaryText(), QStringLiteral("Fitting…"));
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; })) << dialog->summaryText().toStdString();
  EXPECT_EQ(progress->value(), progress->maximum());
  EXPECT_EQ(progress->text(), QStringLiteral("Fitted"));
  ASSERT_TRUE(presenter->result().has_value());
  // Table: four parameters and the offset; K_L (row 2) near the truth, with its unit.
  QTableWidget* table = dialog->table();
  ASSERT_EQ(table->rowCount(), 5);
  EXPECT_EQ(table->item(2, 0)->text(), QStringLiteral("K_L"));
  EXPECT_NEAR(table->item(2, 2)->text().toDouble(), truth().K_L, 0.02 * truth().K_L);
  EXPECT_EQ(table->item(2, 4)->text(), QStringLiteral("N·m/rad"));
  // Absolute half-width in the unit, and the relative one in its own column.
  EXPECT_EQ(table->horizontalHeaderItem(3)->text(), QStringLiteral("± 95 % interval"));
  EXPECT_EQ(table->horizontalHeaderItem(5)->text(), QStringLiteral("± relative [%]"));
  EXPECT_NEAR(table->item(2, 5)->text().toDouble(),
              100.0 * table->item(2, 3)->text().toDouble() / table->item(2, 2)->text().toDouble(),
              0.02 * table->item(2, 5)->text().toDouble());
  EXPECT_TRUE(dialog->plot()->graphData(QStringLiteral("motor"), QStringLiteral("motor_measured")));
  EXPECT_TRUE(
      dialog->plot()->graphData(QStringLiteral("residual"), QStringLiteral("load_residual")));
  EXPECT_TRUE(dialog->summaryText().contains(QStringLiteral("RMS residual")));
  saveShot(dialog, "identify.png");

  // Use Identified Model: the four values, one undo step that restores all of them.
  ProjectDocument* doc = window.document();
  const belt::BeltParams before = doc->project().belt.drive;
  const int steps = doc->undoStack()->count();
  ASSERT_TRUE(dialog->applyButton()->isEnabled());
  dialog->applyButton()->click();
  // Each value as far as its standard error allows (within SE/20), not 10 digits of noise.
  for (const auto& p : presenter->result()->fit.identified) {
    const double applied = identification::getParam(doc->project().belt.drive, p.param);
    EXPECT_NEAR(applied, p.value, p.std_error / 20) << identification::beltParamName(p.param);
    EXPECT_EQ(applied, roundToUncertainty(p.value, p.std_error));
  }
  EXPECT_EQ(doc->project().belt.drive.Kp, before.Kp);
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);
  doc->undoStack()->undo();
  EXPECT_EQ(doc->project().belt.drive.J_M, before.J_M);
  EXPECT_EQ(doc->project().belt.drive.J_L, before.J_L);
  EXPECT_EQ(doc->project().belt.drive.K_L, before.K_L);
  EXPECT_EQ(doc->project().belt.drive.D_L, before.D_L);
}

// Experiments → Identify Model from Selected Run's Measurement: the log imported onto a run is
// read back from the experiment log and fitted like a file.
TEST(IdentifyDialog, AStoredMeasurementIsFittedLikeAFile) {
  QTemporaryDir dir;
  const QString log = dir.filePath(QStringLiteral("measured.csv"));
  writeLog(log.toStdString());
  MainWindow window(startProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  window.runPresenter()->setDebounce(0);
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] {
    return window.runPresenter()->lastResult().belt && experiments->isOpen() &&
           experiments->pending() == 0;
  }));
  QSignalSpy saved(experiments, &ExperimentsPresenter::runSaved);
  experiments->saveRun(window.runPresenter()->lastResult());
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && experiments->pending() == 0; }));
  const qint64 run_id = saved.at(0).at(0).toLongLong();
  auto table = ExperimentsPresenter::previewLog(log);
  ASSERT_TRUE(table) << table.error().message;
  const storage::ChannelMap map = storage::guessChannelMap(*table);
  QSignalSpy imported(experiments, &ExperimentsPresenter::measurementImported);
  experiments->importMeasurement(run_id, log, map);
  ASSERT_TRUE(waitFor([&] { return imported.count() == 1 && experiments->pending() == 0; }));

  QSignalSpy failed(experiments, &ExperimentsPresenter::failed);
  experiments->loadLatestMeasurement(run_id);  // what the Experiments menu action does
  auto* presenter = window.identify()->presenter();
  ASSERT_TRUE(waitFor([&] { return presenter->hasLog() && experiments->pending() == 0; }))
      << (failed.isEmpty() ? std::string() : failed.at(0).at(0).toString().toStdString());
  IdentifyDialog* dialog = window.identify()->showDialog();
  EXPECT_TRUE(presenter->logPath().contains(QStringLiteral("measurement #")));
  EXPECT_EQ(dialog->columnBox(2)->currentText(), QStringLiteral("motor [rad]"));
  QSignalSpy done(presenter, &IdentifyPresenter::finished);
  dialog->fitButton()->click();
  ASSERT_TRUE(waitFor([&] { return done.count() == 1; })) << dialog->summaryText().toStdString();
  EXPECT_NEAR(presenter->result()->fit.params.K_L, truth().K_L, 0.02 * truth().K_L);
  EXPECT_TRUE(presenter->result()->input_from_project);
  // A run without a measurement: a message, no dialog change.
  experiments->loadLatestMeasurement(run_id + 1000);
  ASSERT_TRUE(waitFor([&] { return failed.count() == 1 && experiments->pending() == 0; }));
  dialog->close();
  window.document()->undoStack()->setClean();
}

TEST(IdentifyPresenter, StaleFitDroppedCancelAndBadLog) {
  QTemporaryDir dir;
  const QString log = dir.filePath(QStringLiteral("measured.csv"));
  writeLog(log.toStdString());
  ProjectDocument doc;
  doc.reset(startProject(), QString());
  IdentifyPresenter presenter(&doc);
  QSignalSpy failed(&presenter, &IdentifyPresenter::failed);
  EXPECT_FALSE(presenter.loadLog(dir.filePath(QStringLiteral("missing.csv"))));
  EXPECT_EQ(failed.count(), 1);
  ASSERT_TRUE(presenter.loadLog(log));
  QSignalSpy done(&presenter, &IdentifyPresenter::finished);
  QSignalSpy cancelled(&presenter, &IdentifyPresenter::cancelled);
  // Two fits in a row: only the second one's result arrives.
  presenter.run(presenter.guessedColumns(), {BeltParam::kJ_M});
  presenter.run(presenter.guessedColumns(), identification::defaultFreeParams());
  ASSERT_TRUE(waitFor([&] { return done.count() == 1 && !presenter.isBusy(); }));
  QTest::qWait(50);
  EXPECT_EQ(done.count(), 1);
  EXPECT_EQ(presenter.result()->fit.identified.size(), 4u);
  // Cancel right after the start.
  presenter.run(presenter.guessedColumns(), identification::defaultFreeParams());
  presenter.cancel();
  ASSERT_TRUE(waitFor([&] { return !presenter.isBusy(); }));
  EXPECT_EQ(cancelled.count(), 1);
  // A fit that cannot work: the scale-invariant set.
  presenter.run(presenter.guessedColumns(), {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L,
                                             BeltParam::kD_L, BeltParam::kKv});
  ASSERT_TRUE(waitFor([&] { return !presenter.isBusy(); }));
  ASSERT_EQ(failed.count(), 2);
  EXPECT_TRUE(failed.last().at(0).toString().contains(QStringLiteral("not identifiable")));
}

}  // namespace
}  // namespace flexteach::ui
