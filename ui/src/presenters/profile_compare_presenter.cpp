#include "flexteach/ui/presenters/profile_compare_presenter.hpp"

#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

ProfileComparePresenter::ProfileComparePresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); },
            {},
            [this](const QString& message) { emit failed(message); }}) {}

void ProfileComparePresenter::run(const pipeline::ProfileComparisonParams& params) {
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("Trapezoid and S-curve are compared on belt projects."));
    return;
  }
  job_.start<pipeline::ProfileComparison>(
      this,
      [project = document_->project(), params](const std::atomic<bool>* cancel, quint64) {
        return pipeline::compareProfiles(project, params, cancel);
      },
      [this, project = document_->project()](pipeline::ProfileComparison result) {
        project_ = project;
        result_ = std::move(result);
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
