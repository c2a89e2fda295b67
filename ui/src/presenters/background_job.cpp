#include "flexteach/ui/presenters/background_job.hpp"

#include "flexteach/common/demand.hpp"

namespace flexteach::ui {

BackgroundJob::BackgroundJob(Handlers handlers, JobOptions options)
    : handlers_(std::move(handlers)), options_(options) {
  FLEXTEACH_DEMAND(options_.threads >= 0, "BackgroundJob: threads must be >= 0");
  if (options_.threads > 0) {
    own_pool_ = std::make_unique<QThreadPool>();
    own_pool_->setMaxThreadCount(options_.threads);
    own_pool_->setExpiryTimeout(-1);  // keep the thread: a log query should not pay a start
  }
}

BackgroundJob::~BackgroundJob() {
  cancel();
  if (own_pool_) own_pool_->waitForDone();
}

bool BackgroundJob::keeps(quint64 generation, bool ok) {
  bool keep = true;
  switch (options_.policy) {
    case JobPolicy::kLatest:
      keep = generation == generation_;
      break;
    case JobPolicy::kNewer:
      keep = generation > delivered_ && (ok || generation == generation_);
      break;
    case JobPolicy::kQueue:
      break;
  }
  if (!keep) ++dropped_;
  return keep;
}

void BackgroundJob::updateBusy() {
  const bool busy = options_.policy == JobPolicy::kQueue ? pending_ > 0 : delivered_ != generation_;
  if (busy == busy_) return;
  busy_ = busy;
  if (handlers_.busy_changed) handlers_.busy_changed(busy);
}

}  // namespace flexteach::ui
