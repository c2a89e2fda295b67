// MainWindow: menus and their actions.
#include <qcustomplot.h>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>

#include "flexteach/common/version.hpp"
#include "flexteach/ui/app/bode_controller.hpp"
#include "flexteach/ui/app/excitation_controller.hpp"
#include "flexteach/ui/app/experiments_controller.hpp"
#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/app/file_controller.hpp"
#include "flexteach/ui/app/identify_controller.hpp"
#include "flexteach/ui/app/profile_compare_controller.hpp"
#include "flexteach/ui/app/report_controller.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/app/shapers_controller.hpp"
#include "flexteach/ui/app/study_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

namespace {

QString exampleTitle(const io::ExampleProject& e) {
  auto p = io::parseProject(e.json);
  const QString file = QString::fromUtf8(e.file_name.data(), qsizetype(e.file_name.size()));
  return p ? QString::fromStdString(p->name) + QStringLiteral("  (") + file + QLatin1Char(')')
           : file;
}

}  // namespace

void MainWindow::createMenus() {
  createFileMenu();
  createEditMenu();
  createViewMenu();
  createRunMenu();
  experiments_->addMenu(menuBar()->addMenu(tr("E&xperiments")));
  createHelpMenu();
}

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("New &Belt Project"), QKeySequence::New, this,
                  [this] { files_->newProject(io::ProjectKind::kBelt); });
  file->addAction(tr("New &Arm Project"), QKeySequence(tr("Ctrl+Shift+N")), this,
                  [this] { files_->newProject(io::ProjectKind::kArm); });
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] { files_->open(); });
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  QMenu* examples = file->addMenu(tr("E&xamples"));
  for (const io::ExampleProject& e : io::embeddedExamples()) {
    const QString name = QString::fromUtf8(e.file_name.data(), qsizetype(e.file_name.size()));
    examples->addAction(exampleTitle(e), this, [this, name] {
      if (files_->maybeSave()) files_->openExample(name);
    });
  }
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { files_->save(); });
  // Explicit: QKeySequence::SaveAs is empty on platforms without a desktop theme (plain X11).
  file->addAction(tr("Save &As…"), QKeySequence(tr("Ctrl+Shift+S")), this,
                  [this] { files_->saveAs(); });
  file->addSeparator();
  file->addAction(tr("&Export Taught Data…"), QKeySequence(tr("Ctrl+E")), exporter_,
                  &ExportController::showDialog);
  file->addAction(tr("Export Repor&t…"), QKeySequence(tr("Ctrl+Shift+R")), reporter_,
                  &ReportController::showDialog);
  file->addAction(tr("Export Plots as &PNG…"), this,
                  [this] { exportPlots(QStringLiteral("png")); });
  file->addAction(tr("Export Plots as P&DF…"), this,
                  [this] { exportPlots(QStringLiteral("pdf")); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  connect(files_, &FileController::recentFilesChanged, this, &MainWindow::rebuildRecentMenu);
  rebuildRecentMenu();
}

void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("&Copy Metrics"), QKeySequence(tr("Ctrl+Shift+C")), this,
                  &MainWindow::copyMetrics);
}

void MainWindow::createViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QMenu* panels = view->addMenu(tr("&Plot Panels"));
  // Built from the panels on screen, so belt and arm projects each list their own.
  connect(panels, &QMenu::aboutToShow, this, [this, panels] {
    panels->clear();
    for (const PlotPanelSpec& p : plot_->spec().panels) {
      QAction* a = panels->addAction(p.y_label);
      a->setCheckable(true);
      a->setChecked(plot_->isPanelVisible(p.id));
      connect(a, &QAction::toggled, this,
              [this, id = p.id](bool on) { plot_->setPanelVisible(id, on); });
    }
    if (panels->isEmpty()) panels->addAction(tr("(no run yet)"))->setEnabled(false);
  });
  view->addAction(tr("&Reset Plot View"), QKeySequence(tr("Ctrl+0")), plot_, &PlotPanel::resetView);
  view->addAction(tr("&Bode Plot of the Model…"), QKeySequence(tr("Ctrl+B")), bode_,
                  &BodeController::showDialog);
  view->addSeparator();
  for (auto* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  QMenu* theme = view->addMenu(tr("&Theme"));
  auto* group = new QActionGroup(this);
  const std::pair<Theme, QString> kThemes[] = {{Theme::kLight, tr("&Light")},
                                               {Theme::kDark, tr("&Dark")}};
  for (const auto& [t, label] : kThemes) {
    QAction* a = theme->addAction(label);
    a->setCheckable(true);
    a->setChecked(savedTheme() == t);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [t = t] {
      applyTheme(t);
      saveTheme(t);
    });
  }
}

void MainWindow::createRunMenu() {
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("Run &Now"), QKeySequence(Qt::Key_F5), this,
                 [this] { runner_->runNow(document_->project()); });
  run->addAction(tr("&Cancel Run"), QKeySequence(Qt::Key_Escape), runner_, &RunPresenter::cancel);
  multi_only_ = {run->addAction(tr("Search &Safe γ (Load-Inertia Axes)"), QKeySequence(Qt::Key_F6),
                                this, [this] { runner_->runNow(document_->project(), true); })};
  multi_only_.front()->setToolTip(
      tr("Multi-axis projects: the largest γ that keeps every J_L of a load_inertia_table axis "
         "within the threshold (a scan of full runs, left out of an edit's re-run)"));
  run->addSeparator();
  per_belt_axis_ = {run->addAction(tr("&Tune γ…"), studies_, &StudyController::showTune),
                    run->addAction(tr("&Robustness…"), studies_, &StudyController::showRobustness)};
  belt_only_ = {
      run->addAction(tr("&Identify Model…"), identify_, &IdentifyController::showDialog),
      run->addAction(tr("&Excitation…"), excitation_, &ExcitationController::showDialog),
      run->addAction(tr("Compare Input &Shapers…"), shapers_, &ShapersController::showDialog),
      run->addAction(tr("Compare Trapezoid / S-&curve…"), profiles_,
                     &ProfileCompareController::showDialog)};
  run->setToolTipsVisible(true);
  connect(document_, &ProjectDocument::projectReset, this, &MainWindow::updateKindActions);
  connect(document_, &ProjectDocument::activeAxisChanged, this, &MainWindow::updateKindActions);
  updateKindActions();
}

void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About FlexTeach"), this, [this] {
    QMessageBox::about(
        this, tr("About FlexTeach"),
        tr("<h3>FlexTeach %1</h3><p>Feed-forward commissioning of servo axes with flexible "
           "transmissions: belt drives and flexible arms.</p><p>Taught data u = F·r with "
           "F = H/G<sub>L</sub>, H = γ⁴/(s+γ)⁴, so that the load arrives without vibration."
           "</p><p>SI units throughout: rad, s, N·m, kg·m², N·m/rad.</p>")
            .arg(QString::fromLatin1(kVersionString)));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::updateKindActions() {
  const io::ProjectKind kind = document_->kind();
  const bool belt = kind == io::ProjectKind::kBelt;
  const QString why = kind == io::ProjectKind::kArm
                          ? tr("Belt projects only: this is a flexible-arm project")
                          : tr("Belt projects only: for a multi-axis project, open the axis "
                               "as a belt project");
  for (QAction* a : belt_only_) {
    a->setEnabled(belt);
    a->setToolTip(belt ? QString() : why);
    a->setStatusTip(belt ? QString() : why);
  }
  for (QAction* a : multi_only_) a->setEnabled(kind == io::ProjectKind::kMulti);
  // Tune and Robustness also study the selected belt axis of a multi-axis project, as the
  // multi run runs it (pipeline::synchronisedAxisProject).
  const bool belt_axis = document_->editKind() == io::ProjectKind::kBelt;
  const QString axis_why =
      kind == io::ProjectKind::kMulti
          ? tr("The selected axis is a flexible arm: select a belt axis in the Parameters dock")
          : why;
  for (QAction* a : per_belt_axis_) {
    a->setEnabled(belt_axis);
    a->setToolTip(belt_axis ? QString() : axis_why);
    a->setStatusTip(belt_axis ? QString() : axis_why);
  }
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = RecentFiles::list();
  for (const QString& path : files) {
    recent_menu_
        ->addAction(QFileInfo(path).fileName(), this, [this, path] { files_->openRecent(path); })
        ->setToolTip(path);
  }
  if (files.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("Clear List"), this, [this] {
    RecentFiles::clear();
    rebuildRecentMenu();
  });
}

void MainWindow::exportPlots(const QString& format) {
  const QString base = document_->filePath().isEmpty()
                           ? QStringLiteral("plots")
                           : QFileInfo(document_->filePath()).completeBaseName();
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export plots"),
      WorkFolder::fileIn(base + QLatin1Char('.') + format, document_->filePath()),
      format == QStringLiteral("pdf") ? tr("PDF (*.pdf)") : tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  WorkFolder::remember(path);
  const QSize size = plot_->plot()->size();
  const bool ok = format == QStringLiteral("pdf")
                      ? plot_->exportPdf(path, size.width(), size.height())
                      : plot_->exportPng(path, size.width(), size.height());
  if (!ok) {
    QMessageBox::critical(this, tr("Export failed"), tr("Cannot write %1.").arg(path));
    return;
  }
  statusBar()->showMessage(tr("Plots written to %1").arg(path), 4000);
}

}  // namespace flexteach::ui
