#include "flexteach/ui/app/report_controller.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>

#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/presenters/bode_view_model.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/frf_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/report/report_writer.hpp"

namespace flexteach::ui {

namespace {

std::shared_ptr<const void> runKey(const RunOutcome& run) {
  if (run.belt) return run.belt;
  return run.arm;
}

}  // namespace

ReportController::ReportController(QWidget* window, ProjectDocument* document, RunPresenter* runner,
                                   ExperimentsPresenter* experiments, ExportController* exporter)
    : QObject(window),
      window_(window),
      document_(document),
      runner_(runner),
      experiments_(experiments) {
  if (exporter) {
    connect(exporter, &ExportController::exported, this, [this](const QString& description) {
      exports_.emplace_back(runKey(runner_->lastResult()), description);
    });
  }
}

ReportInput ReportController::input() const {
  ReportInput in;
  in.project = document_->project();
  in.run = runner_->lastResult();
  const auto key = runKey(in.run);
  for (const auto& [run, description] : exports_) {
    if (key && run == key) in.exports << description;
  }
  if (experiments_) {
    in.comparison = experiments_->comparisonText();
    in.overlays = &experiments_->overlays();
  }
  // The model's Bode plot (a few hundred LU solves: cheap enough on the GUI thread).
  if (auto page = modelBodePage(in.project)) in.bode.push_back(std::move(*page));
  if (frf_ && frf_->result()) {
    if (auto measured = frfBodeData(*frf_->result())) {
      in.bode.push_back({tr("Measured frequency response and fitted model"), measured->summary,
                         bodePlotSpec(*measured)});
    }
  }
  return in;
}

QString ReportController::suggestedFileName() const {
  const QString file = document_->filePath();
  const QString base = file.isEmpty()
                           ? QStringLiteral("report")
                           : QFileInfo(file).completeBaseName() + QStringLiteral("-report");
  return base + QStringLiteral(".pdf");
}

Result<int> ReportController::writeTo(const QString& path) {
  if (document_->kind() == io::ProjectKind::kMulti) {
    return fail(ErrorCode::kUnsupported,
                "the commissioning report covers single-axis projects; a multi-axis project's "
                "figures are in the Metrics dock and in `flexteach-cli belt FILE`");
  }
  return writeReport(reportContent(input()), path);
}

void ReportController::showDialog() {
  if (document_->kind() == io::ProjectKind::kMulti) {
    QMessageBox::information(window_, tr("Export Report"),
                             tr("The commissioning report covers single-axis projects. The "
                                "multi-axis figures are in the Metrics dock (Copy)."));
    return;
  }
  if (!runner_->lastResult().belt && !runner_->lastResult().arm) {
    QMessageBox::information(window_, tr("Export Report"),
                             tr("There is no valid run to report yet."));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(
      window_, tr("Export Report"), WorkFolder::fileIn(suggestedFileName(), document_->filePath()),
      tr("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  WorkFolder::remember(path);
  const auto pages = writeTo(path);
  if (!pages) {
    QMessageBox::warning(
        window_, tr("Export Report"),
        tr("The report was not written:\n%1").arg(QString::fromStdString(pages.error().message)));
    return;
  }
  emit message(
      tr("Report written to %1 (%n page(s))", nullptr, *pages).arg(QDir::toNativeSeparators(path)));
}

}  // namespace flexteach::ui
