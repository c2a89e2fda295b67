#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::cli {

namespace {
struct PlanOptions {
  std::string project;
  std::string csv;
  double j_max = 0.0;
  bool j_max_set = false;
};
}  // namespace

void registerPlan(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan the objective trajectory of a belt project's motion section: minimum time under "
      "v_max and a_max (and j_max: the jerk-limited S-curve), sampled at T. Prints {move_time "
      "[s], samples, T [s], kind, peak_velocity [rad/s], peak_acceleration [rad/s²], peak_jerk "
      "[rad/s³], j_max [rad/s³ or null], switch_times [s], moves}.");
  cmd->add_option("project", opts->project, "project file (JSON)")->required();
  cmd->add_option("--csv", opts->csv,
                  "write the samples to this CSV file: t [s], r [rad], r_vel [rad/s], "
                  "r_acc [rad/s²] (and r_jerk [rad/s³] for an S-curve), %.17g");
  cmd->add_option_function<double>(
      "--j-max",
      [opts](const double& v) {
        opts->j_max = v;
        opts->j_max_set = true;
      },
      "override motion.j_max [rad/s³]: plan the jerk-limited S-curve");
  cmd->callback([opts, &action] {
    action = [opts]() -> int {
      auto project = loadProjectOrReport(opts->project);
      if (!project) return kExitBadInput;
      if (project->kind == io::ProjectKind::kMulti) return multiUnsupported("plan");
      if (project->kind != io::ProjectKind::kBelt) {
        return reportError(Error{ErrorCode::kInvalidArgument,
                                 "plan needs a belt project (kind \"belt\"); for an arm use "
                                 "`flexteach-cli arm`"});
      }
      trajectory::MotionParams& motion = project->belt.motion;
      if (opts->j_max_set) motion.j_max = opts->j_max;
      auto tr = trajectory::planTrajectory(motion);
      if (!tr) return reportError(tr.error());
      if (!opts->csv.empty()) {
        std::vector<io::CsvColumn> columns = {
            {"t", &tr->t}, {"r", &tr->pos}, {"r_vel", &tr->vel}, {"r_acc", &tr->acc}};
        Eigen::VectorXd jerk;
        if (tr->exact.hasJerk()) {
          jerk.resize(tr->t.size());
          const auto n = static_cast<Eigen::Index>(tr->motion_samples);
          for (Eigen::Index k = 0; k < jerk.size(); ++k) {
            jerk[k] = k < n ? tr->exact.evaluate(tr->t[k]).jerk : 0.0;
          }
          columns.push_back({"r_jerk", &jerk});
        }
        auto w = io::writeCsv(opts->csv, columns);
        if (!w) return reportError(w.error());
      }
      nlohmann::json report = pipeline::planReport(*tr);
      report["j_max"] = motion.j_max ? nlohmann::json(*motion.j_max) : nlohmann::json(nullptr);
      printJson(report);
      return kExitOk;
    };
  });
}

}  // namespace flexteach::cli
