#include "flexteach/ui/presenters/profile_compare_presenter.hpp"

#include <QFuture>
#include <QtConcurrent/QtConcurrentRun>

#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

ProfileComparePresenter::ProfileComparePresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent), document_(document) {}

ProfileComparePresenter::~ProfileComparePresenter() {
  if (cancel_) cancel_->store(true);  // the worker stops at its next stage; the result is dropped
}

void ProfileComparePresenter::run(const pipeline::ProfileComparisonParams& params) {
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("Trapezoid and S-curve are compared on belt projects."));
    return;
  }
  if (cancel_) cancel_->store(true);
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const quint64 generation = ++generation_;
  if (!busy_) {
    busy_ = true;
    emit busyChanged(true);
  }
  using Out = Result<pipeline::ProfileComparison>;
  QFuture<Out> future =
      QtConcurrent::run([project = document_->project(), params, cancel = cancel_] {
        return pipeline::compareProfiles(project, params, cancel.get());
      });
  future.then(this, [this, generation, project = document_->project()](Out result) {
    if (generation != generation_) return;  // a newer request replaced this one
    busy_ = false;
    emit busyChanged(false);
    if (!result) {
      if (result.error().code != ErrorCode::kCancelled) {
        emit failed(QString::fromStdString(result.error().message));
      }
      return;
    }
    project_ = project;
    result_ = std::move(*result);
    emit finished();
  });
}

bool ProfileComparePresenter::applySCurve() {
  if (!result_ || !result_->params.j_max || document_->kind() != io::ProjectKind::kBelt) {
    return false;
  }
  // Session −1: its own undo step, never merged with a typed edit.
  document_->setParameter("motion.j_max", *result_->params.j_max, -1);
  return true;
}

std::optional<storage::RunRecord> ProfileComparePresenter::record() const {
  if (!result_) return std::nullopt;
  return pipeline::profileComparisonRecord(project_, *result_);
}

}  // namespace flexteach::ui
