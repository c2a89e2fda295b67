#include "flexteach/ui/app/identify_controller.hpp"

#include <QWidget>

#include "flexteach/ui/presenters/identify_presenter.hpp"
#include "flexteach/ui/views/identify_dialog.hpp"

namespace flexteach::ui {

IdentifyController::IdentifyController(QWidget* window, ProjectDocument* document)
    : QObject(window), window_(window), presenter_(new IdentifyPresenter(document, this)) {
  connect(presenter_, &IdentifyPresenter::failed, this, &IdentifyController::message);
  connect(presenter_, &IdentifyPresenter::finished, this,
          [this] { emit message(tr("Model identification done")); });
}

IdentifyDialog* IdentifyController::showDialog() {
  if (!dialog_) {
    dialog_ = new IdentifyDialog(presenter_, window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
  }
  dialog_->show();
  dialog_->raise();
  dialog_->activateWindow();
  return dialog_;
}

IdentifyDialog* IdentifyController::showMeasurement(const storage::MeasurementRecord& measurement) {
  IdentifyDialog* dialog = showDialog();
  presenter_->loadMeasurement(measurement);
  return dialog;
}

}  // namespace flexteach::ui
