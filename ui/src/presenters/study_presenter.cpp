#include "flexteach/ui/presenters/study_presenter.hpp"

#include <QMetaObject>
#include <QPointer>

#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {

StudyPresenter::StudyPresenter(ProjectDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      job_({[this](bool busy) { emit busyChanged(busy); }, [this] { emit cancelled(); },
            [this](const QString& message) { emit failed(message); }}) {
  connect(document_, &ProjectDocument::parameterChanged, this, [this](const QString& key) {
    if (key == QStringLiteral("compensation.gamma")) emit projectGammaChanged();
  });
  connect(document_, &ProjectDocument::projectReset, this, &StudyPresenter::projectGammaChanged);
}

std::optional<double> StudyPresenter::projectGamma() const {
  if (document_->kind() != io::ProjectKind::kBelt) return std::nullopt;
  return document_->project().belt.compensation.gamma;
}

template <typename T, typename Work, typename Done>
void StudyPresenter::start(Work work, Done done) {
  if (document_->kind() != io::ProjectKind::kBelt) {
    emit failed(tr("The tuning and robustness studies work on belt projects."));
    return;
  }
  // Progress arrives on a worker thread: forwarded through the event loop, dropped when stale.
  QPointer<StudyPresenter> self(this);
  job_.start<T>(
      this,
      [work = std::move(work), project = document_->project(), self](
          const std::atomic<bool>* cancel, quint64 generation) {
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
      [project = document_->project(), done = std::move(done)](auto result) mutable {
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
  if (!tune_ || !tune_->recommended || document_->kind() != io::ProjectKind::kBelt) return false;
  // Session −1: its own undo step, never merged with a typed edit.
  document_->setParameter("compensation.gamma", *gammaToApply(), -1);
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
