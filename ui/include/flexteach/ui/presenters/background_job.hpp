#pragma once
// A presenter's one background job (a study, a comparison, a fit): run on a worker thread with
// QtConcurrent, a newer start cancels the older one and drops its result, busy is reported when
// it changes, and the result is dispatched on the presenter's thread: the value to `done`, a
// cancellation to `cancelled`, any other error's message to `failed`.

#include <QFuture>
#include <QObject>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <functional>
#include <memory>
#include <utility>

#include "flexteach/common/error.hpp"

namespace flexteach::ui {

class BackgroundJob {
 public:
  struct Handlers {
    std::function<void(bool)> busy_changed;
    std::function<void()> cancelled;  // may be empty: a cancellation then says nothing
    std::function<void(const QString&)> failed;
  };
  explicit BackgroundJob(Handlers handlers) : handlers_(std::move(handlers)) {}
  ~BackgroundJob() { cancel(); }  // the worker stops at its next check; its result is dropped
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Runs work(cancel, generation) -> Result<T> on a worker thread and, if no newer job started
  // meanwhile, done(T) on `context`'s thread (the owner of this job: the continuation is dropped
  // with it). `generation` identifies this job for progress reports (see generation()).
  template <typename T, typename Work, typename Done>
  void start(QObject* context, Work work, Done done) {
    cancel();
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const quint64 generation = ++generation_;
    setBusy(true);
    QFuture<Result<T>> future =
        QtConcurrent::run([work = std::move(work), cancel = cancel_, generation]() mutable {
          return work(cancel.get(), generation);
        });
    future.then(context, [this, generation, done = std::move(done)](Result<T> r) mutable {
      if (generation != generation_) return;  // a newer job replaced this one
      setBusy(false);
      if (r) {
        done(std::move(*r));
      } else if (r.error().code != ErrorCode::kCancelled) {
        handlers_.failed(QString::fromStdString(r.error().message));
      } else if (handlers_.cancelled) {
        handlers_.cancelled();
      }
    });
  }

  void cancel() {
    if (cancel_) cancel_->store(true);
  }
  [[nodiscard]] bool isBusy() const { return busy_; }
  // The latest job's number: a progress report of an older one is stale.
  [[nodiscard]] quint64 generation() const { return generation_; }

 private:
  void setBusy(bool busy) {
    if (busy_ == busy) return;
    busy_ = busy;
    handlers_.busy_changed(busy);
  }

  Handlers handlers_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  quint64 generation_ = 0;
  bool busy_ = false;
};

}  // namespace flexteach::ui
