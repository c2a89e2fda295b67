#include "flexteach/ui/app/frf_controller.hpp"

#include <QWidget>

#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/frf_presenter.hpp"
#include "flexteach/ui/views/frf_dialog.hpp"

namespace flexteach::ui {

FrfController::FrfController(QWidget* window, ProjectDocument* document,
                             ExperimentsPresenter* experiments)
    : QObject(window),
      window_(window),
      experiments_(experiments),
      presenter_(new FrfPresenter(document, this)) {
  connect(presenter_, &FrfPresenter::failed, this, &FrfController::message);
  connect(presenter_, &FrfPresenter::finished, this,
          [this] { emit message(tr("Frequency response estimated")); });
  connect(experiments_, &ExperimentsPresenter::runMeasurementLoaded, this,
          [this](std::shared_ptr<const storage::RunRecord> run,
                 std::shared_ptr<const storage::MeasurementRecord> m) {
            if (!run || run->id != wanted_) return;
            wanted_ = 0;
            if (run->kind != "excitation") {
              emit message(tr("Run #%1 is of kind “%2”: the frequency response needs an "
                              "excitation run (Run → Excitation…, Save to Log)")
                               .arg(run->id)
                               .arg(QString::fromStdString(run->kind)));
              return;
            }
            presenter_->setSource(std::move(run), std::move(m));
            showDialog();
          });
}

void FrfController::showRun(qint64 run_id) {
  wanted_ = run_id;
  experiments_->loadRunWithMeasurement(run_id);
}

FrfDialog* FrfController::showDialog() {
  if (!dialog_) {
    dialog_ = new FrfDialog(presenter_, window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
  }
  dialog_->show();
  dialog_->raise();
  dialog_->activateWindow();
  return dialog_;
}

}  // namespace flexteach::ui
