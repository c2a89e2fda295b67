#include "flexteach/ui/app/study_controller.hpp"

#include <QWidget>

#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/study_presenter.hpp"
#include "flexteach/ui/views/study_dialog.hpp"

namespace flexteach::ui {

StudyController::StudyController(QWidget* window, ProjectDocument* document,
                                 ExperimentsPresenter* experiments)
    : QObject(window),
      window_(window),
      document_(document),
      experiments_(experiments),
      presenter_(new StudyPresenter(document, this)) {
  connect(presenter_, &StudyPresenter::failed, this, &StudyController::message);
  connect(presenter_, &StudyPresenter::tuneFinished, this,
          [this] { emit message(tr("Tuning study done")); });
  connect(presenter_, &StudyPresenter::robustnessFinished, this,
          [this] { emit message(tr("Robustness study done")); });
}

StudyDialog* StudyController::showTune() { return show(tune_, true); }
StudyDialog* StudyController::showRobustness() { return show(robustness_, false); }

StudyDialog* StudyController::show(QPointer<StudyDialog>& slot, bool tune) {
  if (!slot) {
    slot = new StudyDialog(tune ? StudyDialog::Mode::kTune : StudyDialog::Mode::kRobustness,
                           presenter_, window_);
    slot->setAttribute(Qt::WA_DeleteOnClose);
    // The limits of what the study runs on: the belt project, or the multi's selected belt axis.
    if (auto study = presenter_->studyProject(); tune && study) {
      slot->setLimits(study->belt.motion.motor_limits);
    }
    connect(slot, &StudyDialog::saveRequested, this, [this, tune] {
      auto record = tune ? presenter_->tuneRecord() : presenter_->robustnessRecord();
      if (record) experiments_->saveRecord(std::move(*record));
    });
  }
  slot->show();
  slot->raise();
  slot->activateWindow();
  return slot;
}

}  // namespace flexteach::ui
