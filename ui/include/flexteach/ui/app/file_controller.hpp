#pragma once
// File handling for the main window: New, Open, Save, Save As, recent files and the examples,
// with the dialogs (file choosers, "save changes?", error messages). The document does the work.

#include <QObject>
#include <QString>

#include "flexteach/io/project.hpp"

class QWidget;

namespace flexteach::ui {

class ProjectDocument;

class FileController : public QObject {
  Q_OBJECT
 public:
  FileController(ProjectDocument* document, QWidget* window);

  // Non-interactive entry points (tests, the command line). They report failures with a
  // (non-blocking) error dialog and return false; the current project stays.
  bool openPath(const QString& path);
  bool saveAsPath(const QString& path);
  bool openExample(const QString& file_name);

  // Menu actions: ask before discarding changes, show file choosers.
  void newProject(io::ProjectKind kind);
  void open();
  bool save();
  bool saveAs();
  void openRecent(const QString& path);
  // True when the window may close (nothing unsaved, saved, or discarded).
  bool maybeSave();

  [[nodiscard]] QString lastError() const { return last_error_; }

 signals:
  void recentFilesChanged();

 private:
  void showError(const QString& title, const QString& message);

  ProjectDocument* document_;
  QWidget* window_;
  QString last_error_;
};

}  // namespace flexteach::ui
