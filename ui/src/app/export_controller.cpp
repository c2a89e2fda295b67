#include "flexteach/ui/app/export_controller.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/views/export_dialog.hpp"

namespace flexteach::ui {

namespace ex = io::exporting;

ExportController::ExportController(QWidget* window, RunPresenter* runner,
                                   ExperimentsPresenter* experiments)
    : QObject(window), window_(window), runner_(runner), experiments_(experiments) {}

void ExportController::showDialog() {
  const RunOutcome& run = runner_->lastResult();
  if (!run.belt && !run.arm) {
    QMessageBox::information(window_, tr("Export Taught Data"),
                             tr("There is no valid run to export yet."));
    return;
  }
  ExportPresenter presenter(run);
  ExportDialog dialog(&presenter, window_);
  connect(&dialog, &ExportDialog::exportRequested, this, [this, &dialog, &presenter] {
    QSettings settings;
    const QString folder =
        settings.value(QStringLiteral("export/folder"), QDir::homePath()).toString();
    const QString path = QFileDialog::getSaveFileName(
        &dialog, tr("Export Taught Data"), QDir(folder).filePath(presenter.suggestedFileName()));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("export/folder"), QFileInfo(path).absolutePath());
    if (exportTo(dialog, path)) dialog.accept();
  });
  emit dialogOpened(&dialog);
  dialog.exec();
}

bool ExportController::exportTo(ExportDialog& dialog, const QString& path) {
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
  experiments_->recordExport(runner_->lastResult(), record);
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
