#include "flexteach/ui/presenters/frf_presenter.hpp"

#include "flexteach/pipeline/fit_frf_run.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "identified_edits.hpp"

namespace flexteach::ui {

namespace {

// Estimate, then fit; a failed fit still returns the estimate (with the reason).
Result<std::shared_ptr<const FrfAnalysis>> analyse(const storage::RunRecord& run,
                                                   const storage::MeasurementRecord& m,
                                                   const io::BeltProject& project,
                                                   identification::FitFrfParams params) {
  auto frf = pipeline::frfOfMeasurement(run, m);
  if (!frf) return tl::unexpected(frf.error());
  auto a = std::make_shared<FrfAnalysis>();
  a->measurement = std::move(*frf);
  a->project = project;
  pipeline::FrfChannelRoles roles;
  roles.ratio = false;  // motor and load fitted; the estimator's ratio is biased by motor noise
  auto data = pipeline::frfDataFromEstimate(a->measurement.frf, a->measurement.T, roles);
  if (!data) {
    a->fit_error = data.error().message;
    return std::shared_ptr<const FrfAnalysis>(std::move(a));
  }
  params.initial = project.drive;
  auto fit = identification::fitFrf(*data, params);
  if (!fit && fit.error().code == ErrorCode::kCancelled) return tl::unexpected(fit.error());
  if (fit) {
    a->fit = std::move(*fit);
  } else {
    a->fit_error = fit.error().message;
  }
  return std::shared_ptr<const FrfAnalysis>(std::move(a));
}

}  // namespace

FrfPresenter::FrfPresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); }, [this] { emit cancelled(); },
            [this](const QString& message) { emit failed(message); }}) {}

void FrfPresenter::setSource(std::shared_ptr<const storage::RunRecord> run,
                             std::shared_ptr<const storage::MeasurementRecord> measurement) {
  run_ = std::move(run);
  measurement_ = std::move(measurement);
  result_.reset();
  this->run(identification::defaultFreeParams());
}

QString FrfPresenter::sourceText() const {
  if (!hasSource()) return tr("(no run)");
  return tr("run #%1 “%2”, measurement #%3 (%4)")
      .arg(run_->id)
      .arg(QString::fromStdString(run_->name))
      .arg(measurement_->id)
      .arg(QString::fromStdString(measurement_->source_name));
}

void FrfPresenter::run(const std::vector<identification::BeltParam>& free) {
  if (!hasSource()) {
    emit failed(tr("Select an excitation run with an imported measurement first."));
    return;
  }
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("The frequency-response fit works on belt projects."));
    return;
  }
  identification::FitFrfParams params;
  params.free = free;
  job_.start<std::shared_ptr<const FrfAnalysis>>(
      this,
      [run = run_, m = measurement_, project = document_->project().belt, params](
          const std::atomic<bool>* cancel, quint64) mutable {
        params.cancel = cancel;
        return analyse(*run, *m, project, params);
      },
      [this](std::shared_ptr<const FrfAnalysis> a) {
        result_ = std::move(a);
        emit finished();
      });
}

void FrfPresenter::cancel() { job_.cancel(); }

bool FrfPresenter::applyFitted() {
  if (!result_ || !result_->fit || document_->kind() != io::ProjectKind::kBelt) return false;
  document_->setParameters(
      identifiedEdits(result_->fit->identified),
      tr("Use Fitted Model (measurement #%1)").arg(result_->measurement.measurement_id));
  return true;
}

}  // namespace flexteach::ui
