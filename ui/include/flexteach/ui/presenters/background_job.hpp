#pragma once
// The presenters' one way to run work off the GUI thread (a run, a study, a comparison, a fit, a
// query of the experiment log). Work runs on a worker thread with QtConcurrent (the global pool,
// or a pool of the job's own), busy is reported when it changes, and the result is dispatched on
// the context object's thread, always through its event queue (dropped with it). What happens to
// older jobs is the policy's:
// - kLatest: a newer start cancels the older job and drops its result (the dialogs' studies);
// - kNewer: a newer start cancels the older job, but an older job's value that is still newer
//   than what was delivered is delivered (a drag's curves keep moving while the latest edit
//   runs); an older job's error is dropped (RunPresenter, under its throttle);
// - kQueue: every job runs, in order when the pool has one thread, and every result is delivered
//   (the experiment log: one connection, every write kept).

#include <QFuture>
#include <QMetaObject>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <functional>
#include <memory>
#include <utility>

#include "flexteach/common/error.hpp"

namespace flexteach::ui {

enum class JobPolicy { kLatest, kNewer, kQueue };

struct JobOptions {
  JobPolicy policy = JobPolicy::kLatest;
  // 0: QThreadPool::globalInstance(); n > 0: a pool of the job's own with n threads (1: the jobs
  // run one at a time, in the order started). The destructor waits for the own pool's jobs.
  int threads = 0;
};

class BackgroundJob {
 public:
  struct Handlers {
    std::function<void(bool)> busy_changed;      // may be empty
    std::function<void()> cancelled;             // may be empty: a cancellation then says nothing
    std::function<void(const QString&)> failed;  // may be empty for submit()-only jobs
  };
  using CancelFlag = std::shared_ptr<std::atomic<bool>>;

  explicit BackgroundJob(Handlers handlers, JobOptions options = {});
  ~BackgroundJob();  // cancels; the workers stop at their next check, their results are dropped
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Runs work(cancel, generation) -> Result<T> on a worker thread and, when the policy keeps it,
  // done(T) on `context`'s thread; an error goes to `failed`, a cancellation to `cancelled`.
  // `generation` identifies this job for progress reports (see generation()). `cancel`: the flag
  // the work reads (e.g. one inside the caller's control block, by shared_ptr aliasing); by
  // default a new one.
  template <typename T, typename Work, typename Done>
  void start(QObject* context, Work work, Done done, CancelFlag cancel = nullptr) {
    submit<T>(
        context, std::move(work),
        [this, done = std::move(done)](Result<T> r) mutable {
          if (r) {
            done(std::move(*r));
          } else if (r.error().code != ErrorCode::kCancelled) {
            if (handlers_.failed) handlers_.failed(QString::fromStdString(r.error().message));
          } else if (handlers_.cancelled) {
            handlers_.cancelled();
          }
        },
        std::move(cancel));
  }

  // The same, but done(Result<T>) receives the error too (a caller with its own messages).
  template <typename T, typename Work, typename Done>
  void submit(QObject* context, Work work, Done done, CancelFlag cancel = nullptr) {
    if (options_.policy != JobPolicy::kQueue) this->cancel();  // a newer job supersedes
    cancel_ = cancel ? std::move(cancel) : std::make_shared<std::atomic<bool>>(false);
    const quint64 generation = ++generation_;
    ++pending_;
    updateBusy();
    auto task = [work = std::move(work), flag = cancel_, generation]() mutable -> Result<T> {
      return work(flag.get(), generation);
    };
    QFuture<Result<T>> future = QtConcurrent::run(pool(), std::move(task));
    auto deliver = [this, generation, done = std::move(done)](Result<T>& r) mutable {
      --pending_;
      const bool keep = keeps(generation, r.has_value());
      if (keep) delivered_ = generation;
      updateBusy();  // before done(), which may start the next job
      if (keep) done(std::move(r));
    };
    // A job that finished before then() attached runs its continuation at once, inside this
    // call: the result is posted instead, so done() never runs inside start() (the caller may
    // connect to its signals after starting, and done() may start the next job).
    future.then(context, [context, deliver = std::move(deliver)](Result<T> r) mutable {
      auto shared = std::make_shared<Result<T>>(std::move(r));
      QMetaObject::invokeMethod(
          context, [deliver = std::move(deliver), shared]() mutable { deliver(*shared); },
          Qt::QueuedConnection);
    });
  }

  // Asks the latest job to stop (its work sees the flag; its result is still dispatched).
  void cancel() {
    if (cancel_) cancel_->store(true);
  }
  // kLatest, kNewer: the latest job's result is not delivered yet; kQueue: any job is.
  [[nodiscard]] bool isBusy() const { return busy_; }
  // The latest job's number: a progress report of an older one is stale.
  [[nodiscard]] quint64 generation() const { return generation_; }
  // Jobs started whose result is not back on the context's thread yet (delivered or dropped).
  [[nodiscard]] int pending() const { return pending_; }
  // Results the policy dropped so far.
  [[nodiscard]] int dropped() const { return dropped_; }

 private:
  QThreadPool* pool() { return own_pool_ ? own_pool_.get() : QThreadPool::globalInstance(); }
  bool keeps(quint64 generation, bool ok);
  void updateBusy();

  Handlers handlers_;
  JobOptions options_;
  std::unique_ptr<QThreadPool> own_pool_;
  CancelFlag cancel_;
  quint64 generation_ = 0;
  quint64 delivered_ = 0;
  int pending_ = 0;
  int dropped_ = 0;
  bool busy_ = false;
};

}  // namespace flexteach::ui
