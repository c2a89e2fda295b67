#pragma once
// File → Export Taught Data…: the Export dialog on the run on screen, the file chooser, the
// result message, and the record of each export in the experiment log.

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
  QWidget* window_;
  RunPresenter* runner_;
  ExperimentsPresenter* experiments_;
};

}  // namespace flexteach::ui
