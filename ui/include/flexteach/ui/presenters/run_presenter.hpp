#pragma once
// Runs the pipeline for the current project off the GUI thread (BackgroundJob). Requests are
// throttled, every run has a generation number, and a result is stale, and dropped, when one of a
// newer generation is already on screen (a failed or cancelled run of an older generation is
// dropped too): so during a drag the curves follow the edits, at most one run behind, and never
// go back to an older one. A superseded run is asked to stop through its std::atomic<bool> when
// the next run starts. The run function is injected, so tests drive the presenter with a fake.

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <QObject>
#include <QTimer>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/ui/presenters/arm_support.hpp"
#include "flexteach/ui/presenters/background_job.hpp"

namespace flexteach::ui {

// What one run produced: a belt run, an arm run, or an error.
struct RunOutcome {
  std::shared_ptr<const pipeline::BeltRun> belt;
  std::shared_ptr<const ArmRunResult> arm;
  std::shared_ptr<const pipeline::MultiRun> multi;
  // The project exactly as run (every kind): what Save Run stores, what exports and the report
  // hash, so the controller file, the log and the report carry one project hash.
  std::shared_ptr<const io::Project> project;
  std::optional<Error> error;
  double seconds = 0.0;  // wall time of the run function
};

// Shared by the presenter and one run: the run checks `cancel` and may report its progress as a
// fraction in [0, 1] (negative: unknown).
struct RunControl {
  std::atomic<bool> cancel{false};
  std::atomic<double> progress{-1.0};
  // Also the costly searches an edit's re-run leaves out (multi: the safe γ of the load-inertia
  // axes, ~0.2 s a run, issue 22): Run → Search Safe γ and the report ask for them.
  bool full = false;
};

using RunFunction = std::function<RunOutcome(const io::Project&, RunControl& control)>;

// The real pipeline: runBelt or runArm by the project's kind.
RunFunction pipelineRunFunction();

class RunPresenter : public QObject {
  Q_OBJECT
 public:
  explicit RunPresenter(RunFunction run, QObject* parent = nullptr);
  ~RunPresenter() override;  // cancels and waits for the runs still in flight

  // The interval that throttles a stream of edits: an edit after a quiet spell runs at once, the
  // edits within the interval after a run started are coalesced into one run when it ends (the
  // last one winning), so a slider drag gets a run per interval, not only when it stops. By
  // default it adapts to the runs: the last run's wall time, clamped to [kMinDebounceMs,
  // kMaxDebounceMs] (0 for the belt's sub-millisecond runs: the GUI thread's frame already
  // coalesces the edits that arrive while it draws; longer for the arm's); setDebounce fixes it.
  static constexpr int kMinDebounceMs = 0;
  static constexpr int kMaxDebounceMs = 120;
  void setDebounce(int milliseconds) {
    adaptive_debounce_ = false;
    debounce_.setInterval(milliseconds);
  }
  [[nodiscard]] int debounce() const { return debounce_.interval(); }

  // Asks for a run of `project`: at once after a quiet spell, else when the interval ends; a newer
  // request replaces it.
  // Invalid parameters are reported through fieldErrorsChanged and nothing runs (the last valid
  // result stays on screen).
  void request(const io::Project& project);
  // The same without the debounce delay; `full`: with the costly searches (RunControl::full).
  void runNow(const io::Project& project, bool full = false);
  // Stops the run in flight (its result is dropped).
  void cancel();

  // The latest request is not answered yet (waiting for the debounce or running).
  [[nodiscard]] bool isBusy() const { return accepted_generation_ != generation_; }
  [[nodiscard]] int runsInFlight() const { return job_.pending(); }
  [[nodiscard]] bool isRunning() const { return running_generation_ != 0; }
  [[nodiscard]] quint64 generation() const { return generation_; }
  [[nodiscard]] quint64 acceptedGeneration() const { return accepted_generation_; }
  [[nodiscard]] const RunOutcome& lastResult() const { return last_; }
  [[nodiscard]] const std::map<std::string, std::string>& fieldErrors() const { return errors_; }
  [[nodiscard]] int droppedResults() const { return dropped_ + job_.dropped(); }
  // Progress of the current run in [0, 1], or negative when it is unknown or nothing runs.
  [[nodiscard]] double progress() const;

 signals:
  void runStarted(quint64 generation);
  void beltRunReady(std::shared_ptr<const flexteach::pipeline::BeltRun> run);
  void armRunReady(std::shared_ptr<const flexteach::ui::ArmRunResult> run);
  void multiRunReady(std::shared_ptr<const flexteach::pipeline::MultiRun> run);
  // The run failed (not for invalid fields, which go to fieldErrorsChanged). `field` is the
  // parameter the message names, or empty.
  void runFailed(const QString& message, const QString& field);
  void fieldErrorsChanged();
  void busyChanged(bool busy);
  // Nothing is pending or running and the latest request has been answered (a result, an error
  // or invalid fields). The screenshot mode waits for this.
  void settled();

 private:
  void startPending();
  void finish(quint64 generation, io::ProjectKind kind, RunOutcome outcome);
  void setErrors(std::map<std::string, std::string> errors);
  void updateBusy();

  RunFunction run_;
  QTimer debounce_;
  bool adaptive_debounce_ = true;
  std::optional<io::Project> pending_;
  bool pending_full_ = false;
  std::shared_ptr<RunControl> control_;
  quint64 generation_ = 0;
  quint64 running_generation_ = 0;
  quint64 accepted_generation_ = 0;
  int dropped_ = 0;
  bool busy_ = false;
  RunOutcome last_;
  std::map<std::string, std::string> errors_;
  BackgroundJob
      job_;  // last: destroyed first, so no result arrives into a half-destroyed presenter
};

}  // namespace flexteach::ui
