#include "flexteach/ui/app/bode_controller.hpp"

#include <QWidget>

#include "flexteach/ui/presenters/bode_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/bode_dialog.hpp"

namespace flexteach::ui {

BodeController::BodeController(QWidget* window, ProjectDocument* document)
    : QObject(window), window_(window), presenter_(new BodePresenter(document, this)) {
  auto follow = [this] {
    if (dialog_ && dialog_->isVisible()) presenter_->refresh();
  };
  connect(document, &ProjectDocument::valuesChanged, this, follow);
  connect(document, &ProjectDocument::projectReset, this, follow);
}

BodeDialog* BodeController::showDialog() {
  if (!dialog_) {
    dialog_ = new BodeDialog(presenter_, window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
  }
  presenter_->refresh();
  dialog_->show();
  dialog_->raise();
  dialog_->activateWindow();
  return dialog_;
}

}  // namespace flexteach::ui
