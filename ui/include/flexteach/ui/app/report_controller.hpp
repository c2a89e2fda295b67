#pragma once
// File → Export Report…: the commissioning report (PDF) of the run on screen — the file chooser,
// the result message — and `flexteach --report`. It collects what the report documents: the
// project, the last run, the experiment log's overlay and comparison, and the exports made from
// this run.

#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include "flexteach/common/error.hpp"

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class FrfPresenter;
class ExportController;
class ProjectDocument;
class RunPresenter;
struct ReportInput;

class ReportController : public QObject {
  Q_OBJECT
 public:
  ReportController(QWidget* window, ProjectDocument* document, RunPresenter* runner,
                   ExperimentsPresenter* experiments, ExportController* exporter);

  void showDialog();  // asks for the file; nothing to report: a message instead
  // Writes the report of the run on screen to `path` (no dialogs); returns the page count.
  Result<int> writeTo(const QString& path);
  // What writeTo documents.
  [[nodiscard]] ReportInput input() const;
  // The report's Bode pages: the model's always, the measured FRF with its fit when `frf` holds
  // one (Experiments → Frequency Response of Selected Run).
  void setFrequencyResponse(FrfPresenter* frf) { frf_ = frf; }
  [[nodiscard]] QString suggestedFileName() const;

 signals:
  void message(const QString& text);

 private:
  QWidget* window_;
  ProjectDocument* document_;
  RunPresenter* runner_;
  ExperimentsPresenter* experiments_;
  FrfPresenter* frf_ = nullptr;
  // Exports made in this window: the run exported (kept to compare) and its description.
  std::vector<std::pair<std::shared_ptr<const void>, QString>> exports_;
};

}  // namespace flexteach::ui
