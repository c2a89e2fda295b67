#include "flexteach/ui/app/profile_compare_controller.hpp"

#include <QWidget>

#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/profile_compare_presenter.hpp"
#include "flexteach/ui/views/profile_compare_dialog.hpp"

namespace flexteach::ui {

ProfileCompareController::ProfileCompareController(QWidget* window, ProjectDocument* document,
                                                   ExperimentsPresenter* experiments)
    : QObject(window),
      window_(window),
      experiments_(experiments),
      presenter_(new ProfileComparePresenter(document, this)) {
  connect(presenter_, &ProfileComparePresenter::failed, this, &ProfileCompareController::message);
  connect(presenter_, &ProfileComparePresenter::finished, this,
          [this] { emit message(tr("Trapezoid vs S-curve comparison done")); });
}

ProfileCompareDialog* ProfileCompareController::showDialog() {
  if (!dialog_) {
    dialog_ = new ProfileCompareDialog(presenter_, window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog_, &ProfileCompareDialog::saveRequested, this, [this] {
      if (auto record = presenter_->record(); record && experiments_) {
        experiments_->saveRecord(std::move(*record));
      }
    });
    presenter_->run(dialog_->params());
  }
  dialog_->show();
  dialog_->raise();
  dialog_->activateWindow();
  return dialog_;
}

}  // namespace flexteach::ui
