#pragma once
// File → Export Taught Data…: the Export dialog on the run on screen, the file chooser, the
// result message, and the record of each export in the experiment log. A multi-axis run is
// exported for all axes with the dialog's settings (pipeline/export_multi.hpp: csv and json as
// one table with a column per axis, the other formats one file per axis); the dialog previews
// the first axis.

#include <functional>

#include <QObject>
#include <QString>

#include "flexteach/io/export/export_data.hpp"
#include "flexteach/io/export/export_params.hpp"

class QWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ExportDialog;
class RunPresenter;

class ExportController : public QObject {
  Q_OBJECT
 public:
  ExportController(QWidget* window, RunPresenter* runner, ExperimentsPresenter* experiments);

  void showDialog();  // modal; nothing to export: a message instead
  // The same dialog on other taught data (Run → Excitation…'s design): its file is recorded in
  // the experiment log without a link to a run.
  void showDialogFor(
      const std::function<Result<io::exporting::ExportData>(io::exporting::SignalKind)>& source,
      const QString& name);
  // Writes with the dialog's settings to `path` (no file chooser; tests and the dialog's
  // Export… button after the chooser). Returns whether the file was written.
  bool exportTo(ExportDialog& dialog, const QString& path);

 signals:
  void message(const QString& text);
  // A file was written: format, file, samples, cycle, unit and scale, final count (the report).
  void exported(const QString& description);
  void dialogOpened(flexteach::ui::ExportDialog* dialog);  // for tests

 private:
  bool exportMultiTo(ExportDialog& dialog, const QString& path);
  void runDialog(ExportDialog& dialog);

  QWidget* window_;
  RunPresenter* runner_;
  ExperimentsPresenter* experiments_;
};

}  // namespace flexteach::ui
