// The Export dialog: the preview is the exporter's own text, the totals follow the settings, a
// rejected export (counts without counts per revolution) is stopped before writing, and each
// export is recorded in the experiment log.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>

#include "flexteach/io/export/exporter.hpp"
#include "flexteach/pipeline/export_run.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/export_dialog.hpp"
#include "support/temp_dir.hpp"
#include "ui_fixtures.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

namespace ex = io::exporting;
using test::waitFor;

using test::paperRun;

TEST(ExportDialog, PreviewAndTotalsAreTheExportersAndABadSettingIsStopped) {
  ExportPresenter presenter(paperRun());
  ExportDialog dialog(&presenter);
  QComboBox* unit = dialog.unitBox();
  unit->setCurrentIndex(unit->findData(static_cast<int>(ex::Unit::kRad)));
  QComboBox* format = dialog.formatBox();
  format->setCurrentIndex(format->findData(static_cast<int>(ex::Format::kGalil)));
  // Galil writes encoder counts: the unit follows the format instead of an error in key names.
  EXPECT_EQ(unit->currentData().toInt(), static_cast<int>(ex::Unit::kCounts));
  EXPECT_FALSE(unit->isEnabled());
  // The field cannot hold what the core refuses (counts per revolution >= 1).
  dialog.countsPerRevField()->setValue(0);
  EXPECT_EQ(dialog.countsPerRevField()->value(), 1.0);
  // A cycle Galil cannot play (not 2^n × TM) is stopped, in the dialog's words, with an icon.
  dialog.cycleField()->setValue(0.3);  // ms
  EXPECT_FALSE(dialog.exportButton()->isEnabled());
  const QString message = dialog.totalsText();
  EXPECT_TRUE(message.startsWith(QStringLiteral("Cannot export: "))) << message.toStdString();
  EXPECT_TRUE(message.contains(QStringLiteral("Galil contour segment"))) << message.toStdString();
  EXPECT_FALSE(message.contains(QLatin1Char('_'))) << message.toStdString();
  EXPECT_FALSE(message.contains(QStringLiteral("--"))) << message.toStdString();
  auto* icon = dialog.findChild<QLabel*>(QStringLiteral("exportStatusIcon"));
  ASSERT_NE(icon, nullptr);
  EXPECT_FALSE(icon->isHidden());
  EXPECT_FALSE(icon->pixmap().isNull());
  dialog.cycleField()->setValue(0.0);
  EXPECT_FALSE(dialog.totalsText().contains(QStringLiteral("Cannot export")));
  // The icon stays only for the exporter's warnings, which the totals then spell out.
  EXPECT_EQ(!icon->isHidden(), dialog.totalsText().contains(QStringLiteral("\nWarning: ")))
      << dialog.totalsText().toStdString();

  dialog.countsPerRevField()->setValue(131072);
  ASSERT_TRUE(dialog.exportButton()->isEnabled()) << dialog.totalsText().toStdString();
  // The same settings through the core directly: the preview is the file's first lines and the
  // totals carry its final count.
  auto data =
      pipeline::beltExportData(io::defaultProject(), *paperRun().belt, ex::SignalKind::kTaught);
  ASSERT_TRUE(data);
  auto rendered = ex::makeExporter(ex::Format::kGalil)->render(*data, presenter.params());
  ASSERT_TRUE(rendered) << rendered.error().message;
  const QString first = dialog.previewText().section(QLatin1Char('\n'), 0, 5);
  EXPECT_EQ(first, QString::fromStdString(rendered->text).section(QLatin1Char('\n'), 0, 5));
  ASSERT_TRUE(rendered->summary.final_count);
  EXPECT_TRUE(dialog.totalsText().contains(
      QStringLiteral("final count %1").arg(*rendered->summary.final_count)))
      << dialog.totalsText().toStdString();
}

TEST(ExportPresenter, CoreMessagesAreShownInTheDialogsWords) {
  EXPECT_EQ(ExportPresenter::dialogMessage("counts_per_rev must be in [1, 1e+12] counts, got 0"),
            QStringLiteral("Counts per revolution must be in [1, 1e+12] counts, got 0"));
  EXPECT_EQ(ExportPresenter::dialogMessage(
                "cycle 0.00025 s cannot be written (cia402.exponent / --cia-exponent changes "
                "0x60C2:02)"),
            QStringLiteral("Controller cycle 0.00025 s cannot be written (CiA 402 0x60C2:02 "
                           "changes 0x60C2:02)"));
  EXPECT_EQ(ExportPresenter::dialogMessage("cia402.torque_feedforward: no torque"),
            QStringLiteral("CiA 402 torque feed-forward 0x60B2: no torque"));
  // Words that are only English stay.
  EXPECT_EQ(ExportPresenter::dialogMessage("give a cycle among 0.001 s"),
            QStringLiteral("give a cycle among 0.001 s"));
}

TEST(ExportDialog, AnExportIsWrittenAndRecordedInTheLog) {
  const flexteach::test::TempDir tmp;
  const QString db = QString::fromStdString((tmp / "experiments.sqlite").string());
  MainWindow window(io::defaultProject(), nullptr, pipelineRunFunction(), db);
  window.runPresenter()->setDebounce(0);
  auto* experiments = window.experiments()->presenter();
  ASSERT_TRUE(waitFor(
      [&] { return window.runPresenter()->lastResult().belt && experiments->pending() == 0; }));
  experiments->saveRun(window.runPresenter()->lastResult());
  ASSERT_TRUE(waitFor([&] { return experiments->pending() == 0; }));

  ExportPresenter presenter(window.runPresenter()->lastResult());
  ex::ExportParams p = presenter.params();
  p.format = ex::Format::kCsv;
  p.unit = ex::Unit::kDeg;
  presenter.setParams(p);
  ExportDialog dialog(&presenter);
  const QString out = QString::fromStdString((tmp / "u.csv").string());
  ASSERT_TRUE(window.exporter()->exportTo(dialog, out));
  ASSERT_TRUE(waitFor([&] { return experiments->pending() == 0; }));
  EXPECT_TRUE(QFileInfo::exists(out));

  auto log = storage::ExperimentLog::open(db.toStdString());
  ASSERT_TRUE(log);
  auto exports = log->listExports();
  ASSERT_TRUE(exports);
  ASSERT_EQ(exports->size(), 1u);
  EXPECT_EQ((*exports)[0].what, "csv");
  ASSERT_TRUE((*exports)[0].run_id);  // linked to the run saved from this window
  EXPECT_EQ((*exports)[0].settings["unit"], "deg");
  window.document()->undoStack()->setClean();
}

}  // namespace
}  // namespace flexteach::ui
