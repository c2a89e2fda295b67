#pragma once
// File → Export Taught Data…: the Export dialog on the run on screen, the file chooser, the
// result message, and the record of each export in the experiment log. A multi-axis run is
// exported for all axes with the dialog's settings (pipeline/export_multi.hpp: csv and json as
// one table with a column per axis, the other formats one file per axis); the dialog previews
// the first axis.

#include <QObject>
#include <QString>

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

  QWidget* window_;
  RunPresenter* runner_;
  ExperimentsPresenter* experiments_;
};

}  // namespace flexteach::ui
