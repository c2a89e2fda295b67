#include "flexteach/ui/app/excitation_controller.hpp"

#include <QWidget>

#include "flexteach/ui/app/export_controller.hpp"
#include "flexteach/ui/presenters/excitation_presenter.hpp"
#include "flexteach/ui/views/excitation_dialog.hpp"

namespace flexteach::ui {

ExcitationController::ExcitationController(QWidget* window, ProjectDocument* document,
                                           ExperimentsPresenter* experiments,
                                           ExportController* exporter)
    : QObject(window),
      window_(window),
      exporter_(exporter),
      presenter_(new ExcitationPresenter(document, experiments, this)) {
  connect(presenter_, &ExcitationPresenter::failed, this, &ExcitationController::message);
}

ExcitationDialog* ExcitationController::showDialog() {
  if (!dialog_) {
    dialog_ = new ExcitationDialog(presenter_, window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog_, &ExcitationDialog::exportRequested, this, [this] {
      if (auto source = presenter_->exportSource()) {
        exporter_->showDialogFor(source, presenter_->exportName());
      }
    });
  }
  dialog_->show();
  dialog_->raise();
  dialog_->activateWindow();
  return dialog_;
}

}  // namespace flexteach::ui
