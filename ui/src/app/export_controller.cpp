#include "flexteach/ui/app/export_controller.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include "flexteach/pipeline/export_multi.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/views/export_dialog.hpp"

namespace flexteach::ui {

namespace ex = io::exporting;

ExportController::ExportController(QWidget* window, RunPresenter* runner,
                                   ExperimentsPresenter* experiments)
    : QObject(window), window_(window), runner_(runner), experiments_(experiments) {}

namespace {

// A multi-axis run is exported with the dialog's settings for all axes; the dialog previews the
// first axis (an aliasing pointer into the multi run keeps it alive).
RunOutcome firstAxis(const RunOutcome& run) {
  if (!run.multi || run.multi->axes.empty()) return run;
  RunOutcome first;
  const pipeline::AxisRun& a = run.multi->axes.front();
  first.project = std::shared_ptr<const io::Project>(run.multi, &a.project);
  if (a.belt) first.belt = std::shared_ptr<const pipeline::BeltRun>(run.multi, &*a.belt);
  if (a.arm) first.arm = std::shared_ptr<const ArmRunResult>(run.multi, &*a.arm);
  return first;
}

}  // namespace

void ExportController::showDialog() {
  const RunOutcome& run = runner_->lastResult();
  if (!run.belt && !run.arm && !run.multi) {
    QMessageBox::information(window_, tr("Export Taught Data"),
                             tr("There is no valid run to export yet."));
    return;
  }
  ExportPresenter presenter(firstAxis(run));
  ExportDialog dialog(&presenter, window_);
  runDialog(dialog);
}

void ExportController::showDialogFor(
    const std::function<Result<ex::ExportData>(ex::SignalKind)>& source, const QString& name) {
  ExportPresenter presenter(source, name);
  ExportDialog dialog(&presenter, window_);
  runDialog(dialog);
}

void ExportController::runDialog(ExportDialog& dialog) {
  ExportPresenter& presenter = *dialog.presenter();
  connect(&dialog, &ExportDialog::exportRequested, this, [this, &dialog, &presenter] {
    const QString path = QFileDialog::getSaveFileName(
        &dialog, tr("Export Taught Data"), WorkFolder::fileIn(presenter.suggestedFileName()));
    if (path.isEmpty()) return;
    WorkFolder::remember(path);
    if (exportTo(dialog, path)) dialog.accept();
  });
  emit dialogOpened(&dialog);
  dialog.exec();
}

bool ExportController::exportMultiTo(ExportDialog& dialog, const QString& path) {
  const RunOutcome& run = runner_->lastResult();
  auto result = pipeline::exportMulti(*run.project, *run.multi, dialog.presenter()->params(),
                                      path.toStdString());
  if (!result) {
    QMessageBox::warning(
        &dialog, tr("Export Taught Data"),
        tr("Export failed:\n%1").arg(QString::fromStdString(result.error().message)));
    return false;
  }
  QStringList files;
  for (const auto& f : result->files) {
    files << QFileInfo(QString::fromStdString(f.summary.file)).fileName();
  }
  const QString text = tr("Exported %1 axes to %2")
                           .arg(run.multi->axes.size())
                           .arg(files.join(QStringLiteral(", ")));
  emit message(text);
  emit exported(text);
  return true;
}

bool ExportController::exportTo(ExportDialog& dialog, const QString& path) {
  const bool custom = dialog.presenter()->hasCustomSource();
  if (!custom && runner_->lastResult().multi) return exportMultiTo(dialog, path);
  auto summary = dialog.presenter()->exportTo(path);
  if (!summary) {
    QMessageBox::warning(
        &dialog, tr("Export Taught Data"),
        tr("Nothing was written:\n%1").arg(QString::fromStdString(summary.error().message)));
    return false;
  }
  storage::ExportRecord record;
  record.what = std::string(ex::formatName(summary->format));
  record.destination = QFileInfo(path).absoluteFilePath().toStdString();
  record.settings = ex::summaryJson(*summary);
  record.settings["signal"] = std::string(ex::signalKindName(dialog.presenter()->params().signal));
  experiments_->recordExport(custom ? RunOutcome{} : runner_->lastResult(), record);
  QString text =
      tr("Exported %1 samples to %2").arg(summary->samples).arg(QDir::toNativeSeparators(path));
  if (summary->final_count) text += tr(" (final count %1)").arg(*summary->final_count);
  emit message(text);
  auto sv = [](std::string_view v) { return QString::fromUtf8(v.data(), qsizetype(v.size())); };
  QString description =
      tr("%1 (signal %2): %3 — %4 samples, cycle %5 s, scale %6 %7/rad, resampling %8")
          .arg(sv(ex::formatName(summary->format)),
               sv(ex::signalKindName(dialog.presenter()->params().signal)),
               QFileInfo(path).fileName())
          .arg(summary->samples)
          .arg(summary->cycle)
          .arg(summary->scale, 0, 'g', 12)
          .arg(QString::fromStdString(summary->unit), QString::fromStdString(summary->resampling));
  if (summary->final_count) description += tr(", final count %1").arg(*summary->final_count);
  emit exported(description);
  return true;
}

}  // namespace flexteach::ui
