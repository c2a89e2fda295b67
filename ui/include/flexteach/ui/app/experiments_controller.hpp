#pragma once
// The Experiments view wired to its presenter, with the dialogs around it (database chooser,
// import preview, delete confirmation, backup) and the Experiments menu. MainWindow creates one
// and draws the presenter's overlays over each run.

#include <QObject>
#include <QString>

class QAction;
class QMainWindow;
class QMenu;
class QDockWidget;

namespace flexteach::ui {

class ExperimentsPresenter;
class ExperimentsView;
class ProjectDocument;
class RunPresenter;

class ExperimentsController : public QObject {
  Q_OBJECT
 public:
  // Opens `database` (default: the remembered one, else the platform data location).
  ExperimentsController(QMainWindow* window, ProjectDocument* document, RunPresenter* runner,
                        const QString& database = QString());

  [[nodiscard]] ExperimentsPresenter* presenter() const { return presenter_; }
  [[nodiscard]] ExperimentsView* view() const { return view_; }
  [[nodiscard]] QDockWidget* dock() const { return dock_; }
  [[nodiscard]] QAction* autoSaveAction() const { return auto_save_; }
  void addMenu(QMenu* menu);

  // Interactive actions (menus, buttons).
  void saveCurrentRun();
  void chooseDatabase();
  void importMeasurement(qint64 run_id);  // asks for the file, shows the preview dialog
  bool importMeasurementFile(qint64 run_id, const QString& file);  // preview dialog only
  void confirmTrash();
  void confirmEmptyTrash();
  void backup();

  // The remembered database, else $XDG_DATA_HOME/FlexTeach/experiments.sqlite.
  [[nodiscard]] static QString defaultDatabase();

 signals:
  void message(const QString& text);  // for the status bar
  // Experiments → Frequency Response of Selected Run (MainWindow hands it to the FrfController).
  void frequencyResponseRequested(qint64 run_id);

 private:
  QMainWindow* window_;
  ProjectDocument* document_;
  RunPresenter* runner_;
  ExperimentsPresenter* presenter_;
  ExperimentsView* view_;
  QDockWidget* dock_;
  QAction* auto_save_;
  qint64 select_next_ = 0;  // a run just saved, selected once the table has it
};

}  // namespace flexteach::ui
