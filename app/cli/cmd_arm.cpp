#include <memory>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/pipeline/arm_report.hpp"
#include "flexteach/pipeline/run_arm.hpp"

namespace flexteach::cli {

namespace {
struct ArmOptions {
  std::string project;
  std::string csv;
  std::string method = "fast";
  bool check_every_sample = false;
};
}  // namespace

void registerArm(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ArmOptions>();
  CLI::App* cmd = app.add_subcommand(
      "arm",
      "Flexible arm: the hub angle that moves the tip along the project's tip_motion (inverse "
      "dynamics by Hosono's numerical inverse Laplace transform with the right-half-plane poles "
      "removed), checked on the modal model. Prints {natural_frequencies_hz, zeros [1/s], hub "
      "{min, max [rad], min_velocity, max_velocity [rad/s]}, pre_actuation_s, post_actuation_s, "
      "forward_check_max_error, rigid_input_residual_vibration, method {name, fallback_reason, "
      "regions [{from, to, method, samples}], series_terms, series_tail_bound, error_estimate}, "
      "hub_fast_vs_ilt [rad], ilt {a, k, m, removed_poles, error_estimate}, warnings, …}. The "
      "hub angle comes from the residue expansion (fast, c = 0) and is cross-checked by "
      "Hosono's FT on a coarse grid.");
  cmd->add_option("project", opts->project, "arm project file (JSON, kind \"arm\")")->required();
  cmd->add_option("--csv", opts->csv,
                  "write the series to this CSV file: t [s], tip_target, hub [rad], hub_vel "
                  "[rad/s], hub_acc [rad/s²], motor [rad], tip_forward (tip values are W_s/l), "
                  "%.17g");
  cmd->add_option("--method", opts->method,
                  "fast: the residue expansion where it applies (c = 0), else Hosono's FT; ilt: "
                  "Hosono's FT at every sample")
      ->check(CLI::IsMember({"fast", "ilt"}));
  cmd->add_flag("--check-every-sample", opts->check_every_sample,
                "compute hub_fast_vs_ilt at every sample (slow) instead of a coarse grid");
  cmd->callback([opts, &action] {
    action = [opts]() -> int {
      auto project = loadProjectOrReport(opts->project);
      if (!project) return kExitBadInput;
      if (project->kind == io::ProjectKind::kMulti) return multiUnsupported("arm");
      if (project->kind != io::ProjectKind::kArm) {
        return reportError(Error{ErrorCode::kInvalidArgument,
                                 "arm needs an arm project (kind \"arm\"); for a belt drive use "
                                 "`flexteach-cli belt`"});
      }
      pipeline::ArmRunOptions ro;
      ro.method = opts->method == "ilt" ? pipeline::ArmRunOptions::Method::kIlt
                                        : pipeline::ArmRunOptions::Method::kFast;
      ro.check_every_sample = opts->check_every_sample;
      auto run = pipeline::runArm(*project, ro);
      if (!run) return reportRunError(run.error(), *project);
      if (!opts->csv.empty()) {
        auto w = io::writeCsv(opts->csv, {{"t", &run->t},
                                          {"tip_target", &run->tip_target},
                                          {"hub", &run->hub},
                                          {"hub_vel", &run->hub_vel},
                                          {"hub_acc", &run->hub_acc},
                                          {"motor", &run->motor},
                                          {"tip_forward", &run->tip_forward}});
        if (!w) return reportError(w.error());
      }
      return printReport(pipeline::armReport(*run), *project);
    };
  });
}

}  // namespace flexteach::cli
