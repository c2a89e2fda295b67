// Experiments → Frequency Response of Selected Run: an excitation run saved to the log, a
// measurement simulated here with a drive that differs from the project's (noise added) and
// imported onto it; the dialog estimates the FRF and fits the model off the GUI thread, shows the
// Bode plot with coherence, the project and fitted models and the fitted modes marked, the table
// as the core computes it (checked against the pipeline run here on the stored records), and
// Use Fitted Model sets the parameters in one undo step.
#include <gtest/gtest.h>

#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <cstdio>
#include <fstream>
#include <random>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/pipeline/fit_frf_run.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/frf_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/frf_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/frf_dialog.hpp"
#include "ui_fixtures.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::saveShot;
using test::waitFor;

using test::softBeltExcitation;

belt::BeltParams frfTruth(const io::Project& p) {
  belt::BeltParams b = p.belt.drive;
  b.J_L *= 0.85;
  b.K_L *= 1.2;
  b.D_L *= 1.3;
  return b;
}

using test::numberText;

// The excitation's u applied to the true drive: t [s], motor [rad], load [rad], seeded noise.
void writeMeasurement(const pipeline::ExcitationRun& run, const belt::BeltParams& drive,
                      const std::string& file) {
  auto sim = simulation::simulateNumeric(*belt::makeBeltModel(drive), run.u, run.T);
  ASSERT_TRUE(sim) << sim.error().message;
  std::mt19937 gen(11);
  std::normal_distribution<double> noise(0.0, 2e-3 * run.design.amplitude);
  std::ofstream out(file);
  out << "time [s],motor [rad],load [rad]\n";
  char line[160];
  for (Eigen::Index k = 0; k < run.u.size(); ++k) {
    std::snprintf(line, sizeof line, "%.15g,%.15g,%.15g\n", static_cast<double>(k) * run.T,
                  sim->motor_pos[k] + noise(gen), sim->load_pos[k] + noise(gen));
    out << line;
  }
}

TEST(FrfDialog, EstimatesFitsShowsTheBodeAndAppliesAsOneUndoStep) {
  QTemporaryDir dir;
  const io::Project project = softBeltExcitation();
  const QString db = dir.filePath(QStringLiteral("e.sqlite"));
  MainWindow window(project, nullptr, pipelineRunFunction(), db);
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] { return experiments->isOpen() && experiments->pending() == 0; }));
  auto excitation = pipeline::runExcitation(project);
  ASSERT_TRUE(excitation) << excitation.error().message;
  QSignalSpy saved(experiments, &ExperimentsPresenter::runSaved);
  experiments->saveRecord(pipeline::excitationRunRecord(project, *excitation));
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && experiments->pending() == 0; }));
  const qint64 run_id = saved.at(0).at(0).toLongLong();
  const QString log = dir.filePath(QStringLiteral("scope.csv"));
  writeMeasurement(*excitation, frfTruth(project), log.toStdString());
  auto table = ExperimentsPresenter::previewLog(log);
  ASSERT_TRUE(table) << table.error().message;
  QSignalSpy imported(experiments, &ExperimentsPresenter::measurementImported);
  experiments->importMeasurement(run_id, log, storage::guessChannelMap(*table));
  ASSERT_TRUE(waitFor([&] { return imported.count() == 1 && experiments->pending() == 0; }));

  // What the Experiments menu action emits for the selected run.
  FrfPresenter* presenter = window.frf()->presenter();
  QSignalSpy done(presenter, &FrfPresenter::finished);
  emit window.experiments()->frequencyResponseRequested(run_id);
  ASSERT_TRUE(waitFor([&] { return done.count() == 1 && !presenter->isBusy(); }, 60000));
  FrfDialog* dialog = window.frf()->showDialog();
  const FrfAnalysis& a = *presenter->result();
  ASSERT_TRUE(a.fit) << a.fit_error;

  // The core on the stored records, independently of the presenter.
  auto store = storage::ExperimentLog::open(db.toStdString());
  ASSERT_TRUE(store);
  auto run = store->loadRun(run_id);
  auto ms = store->listMeasurements(run_id);
  ASSERT_TRUE(run && ms && ms->size() == 1);
  auto m = store->loadMeasurement(ms->front().id);
  auto frf = pipeline::frfOfMeasurement(*run, *m);
  ASSERT_TRUE(frf) << frf.error().message;
  pipeline::FrfChannelRoles roles;
  roles.ratio = false;
  auto data = pipeline::frfDataFromEstimate(frf->frf, frf->T, roles);
  identification::FitFrfParams params;
  params.initial = project.belt.drive;
  auto fit = identification::fitFrf(*data, params);
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_EQ(a.measurement.frf.f_hz, frf->frf.f_hz);

  QTableWidget* t = dialog->table();
  ASSERT_GE(t->rowCount(), 8);  // 4 parameters, delay, f_r, ζ_r, f_a, ζ_a
  EXPECT_EQ(t->item(2, 0)->text(), QStringLiteral("K_L"));
  EXPECT_EQ(t->item(2, 2)->text(), numberText(fit->params.K_L));
  EXPECT_EQ(t->item(2, 1)->text(), numberText(project.belt.drive.K_L));
  EXPECT_EQ(t->item(2, 3)->text(), QStringLiteral("[%1, %2]")
                                       .arg(numberText(fit->identified[2].ci_low),
                                            numberText(fit->identified[2].ci_high)));
  EXPECT_EQ(t->item(2, 4)->text(), QStringLiteral("N·m/rad"));
  EXPECT_NEAR(fit->params.K_L, frfTruth(project).K_L, 0.03 * frfTruth(project).K_L);
  // The fit explains the measurement within its noise (the dialog shows no warning).
  EXPECT_NEAR(fit->sigma, 1.0, 0.15);
  EXPECT_NEAR(fit->params.D_L, frfTruth(project).D_L, 0.12 * frfTruth(project).D_L);
  for (const auto& w : a.fit->warnings) ADD_FAILURE() << w.code << ": " << w.message;
  EXPECT_NEAR(fit->params.J_L, frfTruth(project).J_L, 0.03 * frfTruth(project).J_L);
  bool modal = false;
  for (int r = 0; r < t->rowCount(); ++r) {
    if (t->item(r, 0)->text() == QStringLiteral("resonance f_r")) {
      EXPECT_EQ(t->item(r, 2)->text(), numberText(fit->resonance_hz.value));
      modal = true;
    }
  }
  EXPECT_TRUE(modal);

  // Bode: magnitude, phase and coherence over log f; fitted modes marked.
  PlotPanel* plot = dialog->plot();
  const PlotSpec& spec = plot->spec();
  EXPECT_TRUE(spec.x_log);
  ASSERT_EQ(spec.panels.size(), 3u);
  EXPECT_EQ(spec.panels[2].id, QStringLiteral("coherence"));
  for (const auto& panel : spec.panels) EXPECT_TRUE(panel.y_label.contains(QLatin1Char('[')));
  const auto coherence =
      plot->graphData(QStringLiteral("coherence"), QStringLiteral("measured_motor"));
  ASSERT_TRUE(coherence);
  EXPECT_EQ(coherence->second[3], frf->frf.channels[0].coherence[3]);
  EXPECT_TRUE(plot->graphData(QStringLiteral("magnitude"), QStringLiteral("fit_load")));
  EXPECT_TRUE(plot->graphData(QStringLiteral("phase"), QStringLiteral("model_load_zoh")));
  const auto lines = plot->vlinePositions(QStringLiteral("magnitude"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], fit->resonance_hz.value);
  EXPECT_EQ(lines[1], fit->antiresonance_hz.value);
  saveShot(dialog, "frf.png");

  // Use Fitted Model: J_M, J_L, K_L, D_L in one undo step.
  ProjectDocument* doc = window.document();
  const belt::BeltParams before = doc->project().belt.drive;
  const int steps = doc->undoStack()->count();
  ASSERT_TRUE(dialog->applyButton()->isEnabled());
  dialog->applyButton()->click();
  // Each value as far as its standard error allows (within SE/20), not 10 digits of noise.
  ASSERT_EQ(a.fit->identified.size(), 4u);
  for (const auto& p : a.fit->identified) {
    const double applied = identification::getParam(doc->project().belt.drive, p.param);
    EXPECT_NEAR(applied, p.value, p.std_error / 20) << identification::beltParamName(p.param);
    std::string text;
    appendRoundTrip(text, applied);
    EXPECT_LE(text.size(), 10u) << text;  // e.g. "1.7047e-05", "0.60012"
  }
  EXPECT_EQ(doc->project().belt.drive.Kp, before.Kp);
  EXPECT_EQ(doc->undoStack()->count(), steps + 1);
  doc->undoStack()->undo();
  EXPECT_EQ(doc->project().belt.drive.K_L, before.K_L);
  EXPECT_EQ(doc->project().belt.drive.J_L, before.J_L);
  dialog->close();
  doc->undoStack()->setClean();
}

TEST(FrfController, ARunOfAnotherKindIsRefused) {
  QTemporaryDir dir;
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  window.runPresenter()->setDebounce(0);
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] {
    return window.runPresenter()->lastResult().belt && experiments->isOpen() &&
           experiments->pending() == 0;
  }));
  QSignalSpy failed(experiments, &ExperimentsPresenter::failed);
  emit window.experiments()->frequencyResponseRequested(4242);  // no such run
  ASSERT_TRUE(waitFor([&] { return failed.count() == 1 && experiments->pending() == 0; }));
  EXPECT_FALSE(window.frf()->presenter()->hasSource());
}

}  // namespace
}  // namespace flexteach::ui
