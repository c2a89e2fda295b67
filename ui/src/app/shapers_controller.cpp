#include "flexteach/ui/app/shapers_controller.hpp"

#include <functional>

#include <QFuture>
#include <QMessageBox>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>

#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/presenters/shaper_comparison_view_model.hpp"
#include "flexteach/ui/views/comparison_dialog.hpp"

namespace flexteach::ui {

ShapersController::ShapersController(QWidget* window, ProjectDocument* document,
                                     ExperimentsPresenter* experiments)
    : QObject(window), window_(window), document_(document), experiments_(experiments) {}

void ShapersController::showDialog() {
  if (busy_) return;
  if (document_->kind() != io::ProjectKind::kBelt) {
    QMessageBox::information(window_, tr("Compare Input Shapers"),
                             tr("Input shaping is compared on belt projects."));
    return;
  }
  busy_ = true;
  emit message(tr("Comparing input shapers with the feed-forward…"));
  using Out = Result<pipeline::ShaperComparison>;
  QFuture<Out> future = QtConcurrent::run(
      [project = document_->project()] { return pipeline::compareShapers(project); });
  future.then(this, [this, project = document_->project()](Out result) {
    busy_ = false;
    emit finished(static_cast<bool>(result));
    if (!result) {
      QMessageBox::warning(window_, tr("Compare Input Shapers"),
                           QString::fromStdString(result.error().message));
      return;
    }
    emit message(tr("Input shaper comparison done"));
    std::function<void()> save;
    if (experiments_) {
      save = [this, record = pipeline::shaperComparisonRecord(project, *result)] {
        experiments_->saveRecord(record);
      };
    }
    auto* dialog =
        new ComparisonDialog(QStringLiteral("shaperDialog"), QStringLiteral("shaperPlot"), window_);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Input Shaping vs Feed-Forward"));
    dialog->showTable(shaperTable(*result));
    dialog->showPlot(shaperRobustnessPlot(*result));
    if (save) connect(dialog->addAction(tr("Save to Log")), &QPushButton::clicked, dialog, save);
    dialog->show();
  });
}

}  // namespace flexteach::ui
