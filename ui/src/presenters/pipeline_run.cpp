// The real run function: the core's pipeline by project kind.
#include <QThread>
#include <algorithm>

#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::ui {

RunFunction pipelineRunFunction() {
  return [](const io::Project& project, RunControl& control) {
    RunOutcome outcome;
    if (project.kind == io::ProjectKind::kMulti) {
      outcome.error =
          Error{ErrorCode::kUnsupported,
                "multi-axis projects (kind \"multi\") are not shown in the GUI yet; run them with "
                "`flexteach-cli belt FILE` and export them with `flexteach-cli export FILE ...`"};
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
