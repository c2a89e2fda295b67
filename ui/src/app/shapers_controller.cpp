#include "flexteach/ui/app/shapers_controller.hpp"

#include <QMessageBox>
#include <QPushButton>

#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/shaper_compare_presenter.hpp"
#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"
#include "flexteach/ui/views/comparison_dialog.hpp"

namespace flexteach::ui {

ShapersController::ShapersController(QWidget* window, ProjectDocument* document,
                                     ExperimentsPresenter* experiments)
    : QObject(window),
      window_(window),
      document_(document),
      experiments_(experiments),
      presenter_(new ShaperComparePresenter(document, this)) {
  connect(presenter_, &ShaperComparePresenter::failed, this, [this](const QString& text) {
    emit finished(false);
    QMessageBox::warning(window_, tr("Compare Input Shapers"), text);
  });
  connect(presenter_, &ShaperComparePresenter::finished, this, &ShapersController::showResult);
}

bool ShapersController::isBusy() const { return presenter_->isBusy(); }

void ShapersController::showDialog() {
  if (presenter_->isBusy()) return;
  if (document_->kind() != io::ProjectKind::kBelt) {
    QMessageBox::information(window_, tr("Compare Input Shapers"),
                             tr("Input shaping is compared on belt projects."));
    return;
  }
  emit message(tr("Comparing input shapers with the feed-forward…"));
  presenter_->run();
}

void ShapersController::showResult() {
  emit finished(true);
  emit message(tr("Input shaper comparison done"));
  const pipeline::ShaperComparison& result = *presenter_->result();
  auto* dialog =
      new ComparisonDialog(QStringLiteral("shaperDialog"), QStringLiteral("shaperPlot"), window_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(tr("Input Shaping vs Feed-Forward"));
  dialog->showTable(shaperTable(result));
  dialog->showPlot(shaperRobustnessPlot(result));
  if (experiments_) {
    // The record of this comparison, even if another one finishes while the dialog is open.
    connect(dialog->addAction(tr("Save to Log")), &QPushButton::clicked, dialog,
            [this, record = presenter_->record()] {
              if (record) experiments_->saveRecord(*record);
            });
  }
  dialog->show();
}

}  // namespace flexteach::ui
