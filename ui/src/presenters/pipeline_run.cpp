// The real run function: the core's pipeline by project kind.
#include <QThread>
#include <algorithm>

#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::ui {

RunFunction pipelineRunFunction() {
  return [](const io::Project& project, RunControl& control) {
    RunOutcome outcome;
    outcome.project = std::make_shared<const io::Project>(project);
    if (project.kind == io::ProjectKind::kMulti) {
      pipeline::MultiRunOptions options;
      options.cancel = &control.cancel;
      options.threads = std::clamp(QThread::idealThreadCount(), 1, 8);
      options.safe_gamma = control.full;  // on demand: Run → Search Safe γ, the report
      auto run = pipeline::runMulti(project, options);
      if (run) {
        outcome.multi = std::make_shared<const pipeline::MultiRun>(std::move(*run));
      } else {
        outcome.error = run.error();
      }
      return outcome;
    }
    if (project.kind == io::ProjectKind::kArm) {
      pipeline::ArmRunOptions options;
      options.cancel = &control.cancel;
      options.progress = [&control](double fraction, std::string_view) {
        control.progress.store(fraction);
      };
      options.threads = std::clamp(QThread::idealThreadCount(), 1, 8);
      auto run = pipeline::runArm(project, options);
      if (run) {
        outcome.arm = std::make_shared<const ArmRunResult>(std::move(*run));
      } else {
        outcome.error = run.error();
      }
      return outcome;
    }
    pipeline::BeltRunOptions options;
    options.cancel = &control.cancel;
    auto run = pipeline::runBelt(project, options);
    if (run) {
      outcome.belt = std::make_shared<const pipeline::BeltRun>(std::move(*run));
    } else {
      outcome.error = run.error();
    }
    return outcome;
  };
}

}  // namespace flexteach::ui
