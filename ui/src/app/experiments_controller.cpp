#include "flexteach/ui/app/experiments_controller.hpp"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"
#include "flexteach/ui/views/experiments_view.hpp"
#include "flexteach/ui/views/import_dialog.hpp"

namespace flexteach::ui {

namespace {

const QString kDatabaseKey = QStringLiteral("experiments/database");
const QString kAutoSaveKey = QStringLiteral("experiments/auto_save");

}  // namespace

QString ExperimentsController::defaultDatabase() {
  const QString remembered = QSettings().value(kDatabaseKey).toString();
  if (!remembered.isEmpty()) return remembered;
  auto path = storage::defaultDatabasePath();
  return path ? QString::fromStdString(path->string())
              : QDir::home().filePath(QStringLiteral("FlexTeach/experiments.sqlite"));
}

ExperimentsController::ExperimentsController(QMainWindow* window, ProjectDocument* document,
                                             RunPresenter* runner, const QString& database)
    : QObject(window),
      window_(window),
      document_(document),
      runner_(runner),
      presenter_(new ExperimentsPresenter(this)),
      view_(new ExperimentsView(window)),
      dock_(new QDockWidget(tr("Experiments"), window)) {
  dock_->setObjectName(QStringLiteral("experimentsDock"));
  dock_->setWidget(view_);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock_);

  auto_save_ = new QAction(tr("Save Every Run &Automatically"), this);
  auto_save_->setCheckable(true);
  auto_save_->setChecked(QSettings().value(kAutoSaveKey, false).toBool());
  auto_save_->setToolTip(tr("Store each finished run in the experiment log"));
  connect(auto_save_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue(kAutoSaveKey, on); });

  connect(presenter_, &ExperimentsPresenter::databaseChanged, view_, &ExperimentsView::setDatabase);
  connect(presenter_, &ExperimentsPresenter::runsChanged, this, [this] {
    view_->setRuns(presenter_->runs());
    if (select_next_ != 0) view_->selectId(select_next_);
    select_next_ = 0;
  });
  connect(presenter_, &ExperimentsPresenter::overlaysChanged, this,
          [this] { view_->setComparison(presenter_->comparisonText()); });
  connect(presenter_, &ExperimentsPresenter::info, this, &ExperimentsController::message);
  connect(presenter_, &ExperimentsPresenter::failed, this, [this](const QString& text) {
    emit message(text);
    QMessageBox* box =
        new QMessageBox(QMessageBox::Warning, tr("Experiment log"), text, QMessageBox::Ok, window_);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // non-blocking: tests and background refreshes never stall on it
  });
  // The table is refreshed after the save: select the new run then.
  connect(presenter_, &ExperimentsPresenter::runSaved, this,
          [this](qint64 id) { select_next_ = id; });
  connect(presenter_, &ExperimentsPresenter::projectRestored, this,
          [this](const io::Project& project, qint64 id) {
            document_->reset(project, QString());
            presenter_->overlayRuns({id});  // its measurement, if any, over the recomputed run
            emit message(tr("Run #%1 opened: its project is restored and recomputed").arg(id));
          });

  connect(view_, &ExperimentsView::filterChanged, this,
          [this] { presenter_->setFilter(view_->filter()); });
  connect(view_, &ExperimentsView::saveRequested, this, &ExperimentsController::saveCurrentRun);
  connect(view_, &ExperimentsView::openRequested, this,
          [this](qint64 id) { presenter_->openRun(id); });
  connect(view_, &ExperimentsView::overlayRequested, this,
          [this] { presenter_->overlayRuns(view_->selectedIds()); });
  connect(view_, &ExperimentsView::clearOverlayRequested, presenter_,
          &ExperimentsPresenter::clearOverlays);
  connect(view_, &ExperimentsView::importRequested, this,
          &ExperimentsController::importMeasurement);
  connect(view_, &ExperimentsView::trashRequested, this, &ExperimentsController::confirmTrash);
  connect(view_, &ExperimentsView::restoreRequested, this,
          [this] { presenter_->restoreRuns(view_->selectedIds()); });
  connect(view_, &ExperimentsView::emptyTrashRequested, this,
          &ExperimentsController::confirmEmptyTrash);
  connect(view_, &ExperimentsView::notesEdited, presenter_, &ExperimentsPresenter::setNotes);
  connect(view_, &ExperimentsView::tagsEdited, presenter_, &ExperimentsPresenter::setTags);

  auto save_finished = [this] {
    if (auto_save_->isChecked()) saveCurrentRun();
  };
  connect(runner_, &RunPresenter::beltRunReady, this, save_finished);
  connect(runner_, &RunPresenter::armRunReady, this, save_finished);

  presenter_->openDatabase(database.isEmpty() ? defaultDatabase() : database);
}

void ExperimentsController::addMenu(QMenu* menu) {
  menu->addAction(tr("&Save Run to Log"), QKeySequence(tr("Ctrl+L")), this,
                  &ExperimentsController::saveCurrentRun);
  menu->addAction(auto_save_);
  menu->addSeparator();
  menu->addAction(tr("&Import Measurement onto Selected Run…"), this, [this] {
    const auto ids = view_->selectedIds();
    if (ids.size() != 1) {
      emit message(tr("Select one run in the Experiments view first"));
      return;
    }
    importMeasurement(ids.front());
  });
  menu->addAction(tr("I&dentify Model from Selected Run's Measurement…"), this, [this] {
    const auto ids = view_->selectedIds();
    if (ids.size() != 1) {
      emit message(tr("Select one run with a measurement to identify the model from"));
      return;
    }
    presenter_->loadLatestMeasurement(ids.front());
  });
  menu->addAction(tr("&Frequency Response of Selected Run…"), this, [this] {
    const auto ids = view_->selectedIds();
    if (ids.size() != 1) {
      emit message(tr("Select one excitation run with an imported measurement"));
      return;
    }
    emit frequencyResponseRequested(ids.front());
  });
  menu->addAction(tr("&Clear Overlay"), presenter_, &ExperimentsPresenter::clearOverlays);
  menu->addSeparator();
  menu->addAction(tr("&Database…"), this, &ExperimentsController::chooseDatabase);
  menu->addAction(tr("Save a &Copy (Backup)…"), this, &ExperimentsController::backup);
  menu->addAction(tr("Check &Integrity"), presenter_, &ExperimentsPresenter::check);
  menu->addAction(tr("&Empty Trash…"), this, &ExperimentsController::confirmEmptyTrash);
  menu->addSeparator();
  menu->addAction(dock_->toggleViewAction());
}

void ExperimentsController::saveCurrentRun() { presenter_->saveRun(runner_->lastResult()); }

void ExperimentsController::chooseDatabase() {
  const QString path =
      QFileDialog::getSaveFileName(window_, tr("Experiment Database"), presenter_->databasePath(),
                                   tr("Experiment logs (*.sqlite *.db);;All files (*)"), nullptr,
                                   QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return;
  QSettings().setValue(kDatabaseKey, path);
  presenter_->openDatabase(path);
}

void ExperimentsController::importMeasurement(qint64 run_id) {
  const QString file = QFileDialog::getOpenFileName(
      window_, tr("Import Measured Log onto Run #%1").arg(run_id), WorkFolder::get(),
      tr("Measured logs (*.csv *.txt *.tsv *.dat);;All files (*)"));
  if (file.isEmpty()) return;
  WorkFolder::remember(file);
  importMeasurementFile(run_id, file);
}

bool ExperimentsController::importMeasurementFile(qint64 run_id, const QString& file) {
  auto table = ExperimentsPresenter::previewLog(file);
  if (!table) {
    QMessageBox::warning(
        window_, tr("Import Measurement"),
        tr("%1 cannot be imported:\n%2")
            .arg(QDir::toNativeSeparators(file), QString::fromStdString(table.error().message)));
    return false;
  }
  ImportDialog dialog(file, *table, storage::guessChannelMap(*table), window_);
  dialog.setMappingCheck([&table = *table](const storage::ChannelMap& map) {
    return ExperimentsPresenter::importFindings(table, map);
  });
  while (dialog.exec() == QDialog::Accepted) {
    const storage::ChannelMap map = dialog.channelMap();
    if (auto ok = map.validate(); !ok) {
      QMessageBox::warning(&dialog, tr("Import Measurement"),
                           QString::fromStdString(ok.error().message));
      continue;
    }
    presenter_->importMeasurement(run_id, file, map);
    return true;
  }
  return false;
}

void ExperimentsController::confirmTrash() {
  const auto ids = view_->selectedIds();
  if (ids.empty()) return;
  const auto answer = QMessageBox::question(
      window_, tr("Delete Runs"),
      tr("Move %n run(s) to the trash? They can be restored until the trash is emptied.", nullptr,
         static_cast<int>(ids.size())));
  if (answer == QMessageBox::Yes) presenter_->trashRuns(ids);
}

void ExperimentsController::confirmEmptyTrash() {
  const auto answer = QMessageBox::question(
      window_, tr("Empty Trash"),
      tr("Delete the runs in the trash with their series and measurements for good?"),
      QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
  if (answer == QMessageBox::Yes) presenter_->emptyTrash();
}

void ExperimentsController::backup() {
  const QString dest =
      QFileDialog::getSaveFileName(window_, tr("Save a Copy of the Experiment Log"),
                                   WorkFolder::fileIn(QStringLiteral("experiments-backup.sqlite")),
                                   tr("Experiment logs (*.sqlite *.db)"));
  if (!dest.isEmpty()) presenter_->backup(dest);
}

}  // namespace flexteach::ui
