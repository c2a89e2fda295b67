// Run → Excitation…: the dialog starts from the project's excitation section, designs off the
// GUI thread, shows the achieved peaks against the motor limits as pipeline::runExcitation
// computes them (binding limit marked), previews the signal and its spectrum, exports the taught
// data through the Export dialog and saves a run of kind "excitation" to the log.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>

#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/ui/app/excitation_controller.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/excitation_presenter.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/excitation_dialog.hpp"
#include "flexteach/ui/views/export_dialog.hpp"
#include "ui_fixtures.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::saveShot;
using test::waitFor;

using test::softBeltExcitation;

using test::numberText;

TEST(ExcitationDialog, DesignsShowsLimitsExportsAndSaves) {
  QTemporaryDir dir;
  const io::Project project = softBeltExcitation();
  MainWindow window(project, nullptr, pipelineRunFunction(),
                    dir.filePath(QStringLiteral("e.sqlite")));
  ExcitationDialog* dialog = window.excitation()->showDialog();
  ASSERT_NE(dialog, nullptr);
  // Starts from the section: multisine 5–120 Hz, the largest amplitude within the limits.
  EXPECT_EQ(dialog->kindBox()->currentData().toInt(), int(excitation::SignalKind::kMultisine));
  EXPECT_TRUE(dialog->largestBox()->isChecked());
  const pipeline::ExcitationOptions options = dialog->options();
  EXPECT_EQ(options.band->f_low_hz, 5.0);
  EXPECT_EQ(options.band->f_high_hz, 120.0);
  EXPECT_FALSE(dialog->saveButton()->isEnabled());

  ExcitationPresenter* presenter = window.excitation()->presenter();
  QSignalSpy done(presenter, &ExcitationPresenter::finished);
  dialog->designButton()->click();
  ASSERT_TRUE(waitFor([&] { return done.count() == 1 && !presenter->isBusy(); }))
      << dialog->summaryText().toStdString();
  // The table against the core's own design of the same inputs.
  auto core = pipeline::runExcitation(project, options);
  ASSERT_TRUE(core) << core.error().message;
  QTableWidget* t = dialog->limitsTable();
  ASSERT_EQ(t->rowCount(), 5);
  EXPECT_EQ(t->item(1, 1)->text(), numberText(core->peaks.motor_velocity));
  EXPECT_EQ(t->item(4, 1)->text(), numberText(core->peaks.motor_torque));
  EXPECT_EQ(t->item(4, 2)->text(), numberText(*project.belt.motion.motor_limits.torque));
  EXPECT_EQ(t->item(2, 2)->text(), QStringLiteral("—"));  // no acceleration limit
  EXPECT_EQ(t->item(4, 4)->text(), QStringLiteral("N·m"));
  ASSERT_FALSE(core->design.binding_limit.empty());
  int binding = 0;
  for (int r = 0; r < 5; ++r) binding += t->item(r, 0)->text().contains(QStringLiteral("binding"));
  EXPECT_GE(binding, 1);
  EXPECT_TRUE(dialog->summaryText().contains(QString::fromStdString(core->design.binding_limit)));
  EXPECT_TRUE(dialog->summaryText().contains(numberText(core->design.amplitude)));
  // Preview: u − start over time and the spectrum on log axes, the band marked.
  const auto u = dialog->signalPlot()->graphData(QStringLiteral("position"), QStringLiteral("u"));
  ASSERT_TRUE(u);
  EXPECT_EQ(u->second[100], core->u[100] - core->section.start_position);
  EXPECT_TRUE(dialog->spectrumPlot()->spec().x_log);
  EXPECT_EQ(dialog->spectrumPlot()->vlinePositions(QStringLiteral("spectrum")),
            (std::vector<double>{5.0, 120.0}));
  EXPECT_EQ(dialog->signalPlot()->spec().x_label, QStringLiteral("time t [s]"));
  saveShot(dialog, "excitation.png");

  // Export…: the Export dialog on the excitation's taught data.
  const QString out = dir.filePath(QStringLiteral("excitation.csv"));
  bool exported = false;
  QObject::connect(window.exporter(), &ExportController::dialogOpened, dialog,
                   [&](ExportDialog* d) {
                     QTimer::singleShot(0, d, [&, d] {
                       exported = window.exporter()->exportTo(*d, out);
                       d->reject();
                     });
                   });
  dialog->exportButton()->click();
  EXPECT_TRUE(exported);
  EXPECT_TRUE(QFile::exists(out));

  // Save to Log: a run of kind "excitation".
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor([&] { return experiments->isOpen() && experiments->pending() == 0; }));
  QSignalSpy saved(experiments, &ExperimentsPresenter::runSaved);
  ASSERT_TRUE(dialog->saveButton()->isEnabled());
  dialog->saveButton()->click();
  ASSERT_TRUE(waitFor([&] { return saved.count() == 1 && experiments->pending() == 0; }));
  const qint64 id = saved.at(0).at(0).toLongLong();
  bool found = false;
  for (const auto& r : experiments->runs()) found |= r.id == id && r.kind == "excitation";
  EXPECT_TRUE(found);
  dialog->close();
}

TEST(ExcitationDialog, FieldErrorsAreShown) {
  const io::Project project = softBeltExcitation();
  MainWindow window(project);
  ExcitationDialog* dialog = window.excitation()->showDialog();
  pipeline::ExcitationOptions o = dialog->options();
  o.band = excitation::Band{5.0, 0.6 / project.belt.motion.T};  // above the Nyquist frequency
  dialog->setOptions(o);
  ExcitationPresenter* presenter = window.excitation()->presenter();
  QSignalSpy failed(presenter, &ExcitationPresenter::failed);
  dialog->designButton()->click();
  ASSERT_TRUE(waitFor([&] { return failed.count() == 1 && !presenter->isBusy(); }));
  EXPECT_TRUE(dialog->summaryText().contains(QStringLiteral("f_high_hz")))
      << dialog->summaryText().toStdString();
  dialog->close();
}

}  // namespace
}  // namespace flexteach::ui
