#include "flexteach/ui/presenters/bode_presenter.hpp"

#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

BodePresenter::BodePresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); },
            {},
            [this](const QString& message) {
              result_.reset();
              problem_ = message;
              emit failed(message);
            }}) {}

void BodePresenter::refresh() {
  job_.start<BodeData>(
      this,
      [project = document_->project()](const std::atomic<bool>*, quint64) {
        return modelBode(project);
      },
      [this](BodeData data) {
        result_ = std::move(data);
        problem_.clear();
        emit finished();
      });
}

}  // namespace flexteach::ui
