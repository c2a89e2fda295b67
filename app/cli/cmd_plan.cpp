#include <memory>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::cli {

namespace {
struct PlanOptions {
  std::string project;
  std::string csv;
};
}  // namespace

void registerPlan(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan the objective trajectory of a belt project's motion section: minimum time under "
      "v_max and a_max, sampled at T. Prints {move_time [s], samples, T [s], kind, "
      "peak_velocity [rad/s], peak_acceleration [rad/s²], switch_times [s], moves}.");
  cmd->add_option("project", opts->project, "project file (JSON)")->required();
  cmd->add_option("--csv", opts->csv,
                  "write the samples to this CSV file: t [s], r [rad], r_vel [rad/s], "
                  "r_acc [rad/s²], %.17g");
  cmd->callback([opts, &action] {
    action = [opts]() -> int {
      auto project = loadProjectOrReport(opts->project);
      if (!project) return kExitBadInput;
      if (project->kind != io::ProjectKind::kBelt) {
        return reportError(Error{ErrorCode::kInvalidArgument,
                                 "plan needs a belt project (kind \"belt\"); for an arm use "
                                 "`flexteach-cli arm`"});
      }
      auto tr = trajectory::planTrajectory(project->belt.motion);
      if (!tr) return reportError(tr.error());
      if (!opts->csv.empty()) {
        auto w = io::writeCsv(
            opts->csv, {{"t", &tr->t}, {"r", &tr->pos}, {"r_vel", &tr->vel}, {"r_acc", &tr->acc}});
        if (!w) return reportError(w.error());
      }
      printJson(pipeline::planReport(*tr));
      return kExitOk;
    };
  });
}

}  // namespace flexteach::cli
