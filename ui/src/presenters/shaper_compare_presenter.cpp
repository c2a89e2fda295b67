#include "flexteach/ui/presenters/shaper_compare_presenter.hpp"

#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

ShaperComparePresenter::ShaperComparePresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); },
            {},
            [this](const QString& message) { emit failed(message); }}) {}

void ShaperComparePresenter::run() {
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("Input shaping is compared on belt projects."));
    return;
  }
  // compareShapers has no cancellation point: a replaced comparison runs to its end and its
  // result is dropped (BackgroundJob's generation check).
  job_.start<pipeline::ShaperComparison>(
      this,
      [project = document_->project()](const std::atomic<bool>*, quint64) {
        return pipeline::compareShapers(project);
      },
      [this, project = document_->project()](pipeline::ShaperComparison result) {
        project_ = project;
        result_ = std::move(result);
        emit finished();
      });
}

std::optional<storage::RunRecord> ShaperComparePresenter::record() const {
  if (!result_) return std::nullopt;
  return pipeline::shaperComparisonRecord(project_, *result_);
}

}  // namespace flexteach::ui
