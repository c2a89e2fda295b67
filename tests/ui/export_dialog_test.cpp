// The Export dialog: the preview is the exporter's own text, the totals follow the settings, a
// rejected export (counts without counts per revolution) is stopped before writing, and each
// export is recorded in the experiment log.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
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
  QComboBox* format = dialog.formatBox();
  format->setCurrentIndex(format->findData(static_cast<int>(ex::Format::kGalil)));
  QComboBox* unit = dialog.unitBox();
  unit->setCurrentIndex(unit->findData(static_cast<int>(ex::Unit::kCounts)));
  dialog.countsPerRevField()->setValue(0);  // counts need counts per revolution
  EXPECT_FALSE(dialog.exportButton()->isEnabled());
  EXPECT_TRUE(dialog.totalsText().contains(QStringLiteral("counts_per_rev")))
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
