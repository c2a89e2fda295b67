#include <memory>

#include "commands.hpp"
#include "flexteach/pipeline/belt_csv.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::cli {

namespace {
struct BeltOptions {
  std::string project;
  std::string csv;
  std::string method;
  double j_max = 0.0;
  bool j_max_set = false;
  double memory_budget = 0.0;  // bytes, 0: the default
  MultiCliOptions multi;
};
}  // namespace

void registerBelt(CLI::App& app, Action& action) {
  auto opts = std::make_shared<BeltOptions>();
  CLI::App* cmd = app.add_subcommand(
      "belt",
      "Run the belt-drive pipeline: objective trajectory, 4th-order model, modified taught data "
      "u = F·r (F = H/G_L), numeric and analytic simulation, spikes and vibration metrics. "
      "Prints one JSON report (SI units).");
  cmd->add_option("project", opts->project,
                  "belt project file (JSON), or a multi-axis project (kind \"multi\")")
      ->required();
  cmd->add_option("--csv", opts->csv,
                  "write the series: t,r,r_vel,r_acc,u,motor_pos,motor_vel,motor_acc,load_pos,"
                  "load_vel,load_acc,load_ideal (s, rad, rad/s, rad/s²; load_ideal = H·r)");
  cmd->add_option("--compensation", opts->method,
                  "override compensation.method: exact (closed form), zoh, foh, tustin "
                  "(F discretised on the samples) or none (u = r)")
      ->check(CLI::IsMember({"exact", "zoh", "foh", "tustin", "none"}));
  cmd->add_option_function<double>(
      "--j-max",
      [opts](const double& v) {
        opts->j_max = v;
        opts->j_max_set = true;
      },
      "override motion.j_max [rad/s³]: the jerk-limited S-curve objective");
  cmd->add_option("--memory-budget", opts->memory_budget,
                  "refuse a run whose memory estimate exceeds this many bytes (suffixes k, M, G "
                  "as 1024-based units, e.g. 2G); default: half the physical memory. Without "
                  "the run streams in O(1) memory, also with --csv (written as it streams)")
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::PositiveNumber);
  addMultiOptions(cmd, opts->multi);
  cmd->callback([opts, &action] {
    action = [opts]() -> int {
      auto project = loadProjectOrReport(opts->project);
      if (!project) return kExitBadInput;
      if (project->kind == io::ProjectKind::kMulti) {
        if (opts->j_max_set) {
          return reportError(Error{ErrorCode::kInvalidArgument,
                                   "--j-max is for single-axis projects; set motion.j_max per "
                                   "axis in a multi-axis project"});
        }
        MultiCliOptions m = opts->multi;
        m.csv = opts->csv;
        m.method = opts->method;
        return runMultiBelt(*project, m);
      }
      if (opts->j_max_set) project->belt.motion.j_max = opts->j_max;
      pipeline::BeltRunOptions ro;
      if (!opts->method.empty()) ro.method = *compensation::parseMethod(opts->method);
      ro.series = false;  // the report needs the metrics; --csv is written while the run streams
      ro.memory_budget_bytes = opts->memory_budget;
      auto run = opts->csv.empty() ? pipeline::runBelt(*project, ro)
                                   : pipeline::runBeltWritingCsv(*project, ro, opts->csv);
      if (!run) {
        if (run.error().code == ErrorCode::kIo) return reportError(run.error());
        return reportRunError(run.error(), *project);
      }
      return printReport(pipeline::beltReport(*run), *project);
    };
  });
}

}  // namespace flexteach::cli
