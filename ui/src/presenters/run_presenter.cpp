#include "flexteach/ui/presenters/run_presenter.hpp"

#include <QThread>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {

RunPresenter::RunPresenter(RunFunction run, QObject* parent)
    : QObject(parent),
      run_(std::move(run)),
      job_({}, {JobPolicy::kNewer, std::max(2, QThread::idealThreadCount())}) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kMaxDebounceMs);  // until the first run says how long runs take
  // The interval ends: the coalesced edit runs, and the next interval starts with it.
  connect(&debounce_, &QTimer::timeout, this, [this] {
    if (!pending_) return;
    startPending();
    debounce_.start();
  });
}

// The job cancels and waits for its runs (the run function may refer to its owner's state).
RunPresenter::~RunPresenter() = default;

void RunPresenter::request(const io::Project& project) {
  pending_ = project;
  pending_full_ = false;
  ++generation_;  // any result still running is stale from now on
  // Leading edge: an edit after a quiet spell runs at once, so the frame follows the edit
  // (issue 8: edit-to-frame). Edits within the interval are coalesced into one run when it ends;
  // the timer is not restarted by them (a throttle, not a debounce), so a continuous drag still
  // gets a run per interval.
  if (!debounce_.isActive()) {
    if (job_.pending() == 0) startPending();
    debounce_.start();
  }
  updateBusy();
}

void RunPresenter::runNow(const io::Project& project, bool full) {
  pending_ = project;
  pending_full_ = full;
  ++generation_;
  debounce_.stop();
  startPending();
}

void RunPresenter::cancel() {
  debounce_.stop();
  pending_.reset();
  job_.cancel();
  ++generation_;
  accepted_generation_ = generation_;
  running_generation_ = 0;
  updateBusy();
  emit settled();
}

void RunPresenter::startPending() {
  if (!pending_) return;
  io::Project project = std::move(*pending_);
  pending_.reset();
  const quint64 generation = generation_;

  auto errors = validationErrors(project);
  if (!errors.empty()) {
    job_.cancel();  // the previous run is superseded
    setErrors(std::move(errors));
    accepted_generation_ = generation;
    updateBusy();
    emit settled();
    return;
  }
  setErrors({});

  auto control = std::make_shared<RunControl>();
  control->full = pending_full_;
  pending_full_ = false;
  control_ = control;
  running_generation_ = generation;
  const io::ProjectKind kind = project.kind;
  // The worker owns copies of everything it reads: it never touches `this`. The job supersedes
  // (cancels) the previous run through its control block's flag.
  job_.start<RunOutcome>(
      this,
      [run = run_, project = std::move(project), control](const std::atomic<bool>*,
                                                          quint64) -> Result<RunOutcome> {
        const auto t0 = std::chrono::steady_clock::now();
        RunOutcome outcome = run(project, *control);
        if (!outcome.project) outcome.project = std::make_shared<const io::Project>(project);
        outcome.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return outcome;
      },
      [this, generation, kind](RunOutcome outcome) {
        finish(generation, kind, std::move(outcome));
      },
      BackgroundJob::CancelFlag(control, &control->cancel));
  updateBusy();
  emit runStarted(generation);
}

void RunPresenter::finish(quint64 generation, io::ProjectKind kind, RunOutcome outcome) {
  const bool latest = generation == generation_;
  // Stale: a newer result is on screen, or an older run failed (only the latest edit's error is
  // worth showing). An older run's result is still newer than what is shown: it is shown while
  // the latest request waits or runs, which keeps a drag's curves moving.
  if (generation <= accepted_generation_ || (!latest && outcome.error)) {
    ++dropped_;
    return;
  }
  if (latest) running_generation_ = 0;
  accepted_generation_ = generation;
  if (adaptive_debounce_) {
    debounce_.setInterval(std::clamp(static_cast<int>(std::lround(outcome.seconds * 1e3)),
                                     kMinDebounceMs, kMaxDebounceMs));
  }
  last_ = outcome;
  if (outcome.error) {
    const std::string field = markedField(kind, *outcome.error);
    if (outcome.error->code != ErrorCode::kCancelled) {
      emit runFailed(QString::fromStdString(outcome.error->message), QString::fromStdString(field));
    }
  } else if (outcome.belt) {
    emit beltRunReady(outcome.belt);
  } else if (outcome.arm) {
    emit armRunReady(outcome.arm);
  } else if (outcome.multi) {
    emit multiRunReady(outcome.multi);
  }
  updateBusy();
  if (latest) emit settled();
}

double RunPresenter::progress() const {
  return (control_ && isRunning()) ? control_->progress.load() : -1.0;
}

void RunPresenter::setErrors(std::map<std::string, std::string> errors) {
  if (errors == errors_) return;
  errors_ = std::move(errors);
  emit fieldErrorsChanged();
}

void RunPresenter::updateBusy() {
  const bool busy = isBusy();
  if (busy == busy_) return;
  busy_ = busy;
  emit busyChanged(busy);
}

}  // namespace flexteach::ui
