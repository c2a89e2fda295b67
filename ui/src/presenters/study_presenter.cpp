#include "flexteach/ui/presenters/study_presenter.hpp"

#include <QMetaObject>
#include <QPointer>

#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/params/param_table.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

StudyPresenter::StudyPresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); }, [this] { emit cancelled(); },
            [this](const QString& message) { emit failed(message); }}) {
  connect(document_, &ProjectDocument::parameterChanged, this, [this](const QString& key) {
    if (key.toStdString() == study_gamma_key_) emit projectGammaChanged();
  });
  connect(document_, &ProjectDocument::projectReset, this, &StudyPresenter::projectGammaChanged);
}

bool StudyPresenter::hasField(const std::string& key) const {
  return !key.empty() && findProjectParam(document_->project(), key) != nullptr;
}

std::optional<double> StudyPresenter::projectGamma() const {
  if (!hasField(study_gamma_key_)) return std::nullopt;
  return document_->value(study_gamma_key_);
}

Result<io::Project> StudyPresenter::studyProject() const {
  const io::Project& p = document_->project();
  if (p.kind == io::ProjectKind::kBelt) return p;
  if (p.kind == io::ProjectKind::kMulti && document_->editKind() == io::ProjectKind::kBelt) {
    return pipeline::synchronisedAxisProject(p, document_->activeAxis());
  }
  return fail(ErrorCode::kInvalidArgument,
              tr("The tuning and robustness studies work on belt projects and on the belt axes "
                 "of multi-axis projects.")
                  .toStdString());
}

template <typename T, typename Work, typename Done>
void StudyPresenter::start(Work work, Done done) {
  auto study = studyProject();
  if (!study) {
    emit failed(QString::fromStdString(study.error().message));
    return;
  }
  // The γ field this study belongs to: "compensation.gamma", or "axes[i].compensation.gamma".
  // A newer start cancels this one, so the pending key is always the running job's.
  pending_gamma_key_ = document_->keyPrefix() + "compensation.gamma";
  // Progress arrives on a worker thread: forwarded through the event loop, dropped when stale.
  QPointer<StudyPresenter> self(this);
  job_.start<T>(
      this,
      [work = std::move(work), project = *study, self](const std::atomic<bool>* cancel,
                                                       quint64 generation) {
        pipeline::StudyProgress report = [self, generation](int d, int total) {
          QMetaObject::invokeMethod(
              self.data(),
              [self, generation, d, total] {
                if (self && self->job_.generation() == generation) emit self->progress(d, total);
              },
              Qt::QueuedConnection);
        };
        return work(project, report, cancel);
      },
      [project = *study, done = std::move(done)](auto result) mutable {
        done(std::move(project), std::move(result));
      });
}

void StudyPresenter::runTune(const pipeline::TuneParams& params) {
  struct Outcome {
    pipeline::TuneResult tune;
    std::optional<pipeline::MaxLimitsResult> max;
  };
  start<Outcome>(
      [params](const io::Project& p, const pipeline::StudyProgress& report,
               const std::atomic<bool>* cancel) -> Result<Outcome> {
        auto r = pipeline::tuneGamma(p, params, report, cancel);
        if (!r) return fail(r.error());
        Outcome out{std::move(*r), std::nullopt};
        if (out.tune.recommended) {
          auto m = pipeline::maxLimits(p, out.tune.recommended->gamma, params, cancel);
          if (!m) return fail(m.error());
          out.max = *m;
        }
        return out;
      },
      [this](io::Project project, Outcome result) {
        tune_project_ = std::move(project);
        study_gamma_key_ = pending_gamma_key_;
        tune_ = std::move(result.tune);
        max_limits_ = result.max;
        emit tuneFinished();
      });
}

void StudyPresenter::runRobustness(const pipeline::RobustnessParams& params) {
  start<pipeline::RobustnessResult>(
      [params](const io::Project& p, const pipeline::StudyProgress& report,
               const std::atomic<bool>* cancel) {
        return pipeline::robustness(p, params, report, cancel);
      },
      [this](io::Project project, pipeline::RobustnessResult result) {
        robustness_project_ = std::move(project);
        robustness_ = std::move(result);
        emit robustnessFinished();
      });
}

void StudyPresenter::cancel() { job_.cancel(); }

bool StudyPresenter::applyRecommendedGamma() {
  // The axis the study ran on, even if another axis is selected now; false when the project
  // has changed so that the field is gone.
  if (!tune_ || !tune_->recommended || !hasField(study_gamma_key_)) return false;
  // Session −1: its own undo step, never merged with a typed edit.
  document_->setParameter(study_gamma_key_, *gammaToApply(), -1);
  return true;
}

std::optional<double> StudyPresenter::gammaToApply() const {
  if (!tune_ || !tune_->recommended) return std::nullopt;
  // Towards zero: the recommendation is the largest γ within the limits, so the value shown
  // and set must not exceed it.
  return roundSignificant(tune_->recommended->gamma, kShownGammaDigits, Rounding::kTowardZero);
}

std::optional<storage::RunRecord> StudyPresenter::tuneRecord() const {
  if (!tune_) return std::nullopt;
  return pipeline::tuneRecord(tune_project_, *tune_);
}

std::optional<storage::RunRecord> StudyPresenter::robustnessRecord() const {
  if (!robustness_) return std::nullopt;
  return pipeline::robustnessRecord(robustness_project_, *robustness_);
}

}  // namespace flexteach::ui
