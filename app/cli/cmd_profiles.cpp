// flexteach-cli compare-profiles: the project's move as the minimum-time trapezoid and as the
// jerk-limited S-curve, each with the feed-forward and without compensation (issue 10).
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/pipeline/compare_profiles.hpp"
#include "flexteach/pipeline/study_records.hpp"

namespace flexteach::cli {

void registerCompareProfiles(CLI::App& app, Action& action) {
  auto opts = std::make_shared<pipeline::ProfileComparisonParams>();
  auto j_max = std::make_shared<double>(0.0);
  auto project = std::make_shared<std::string>();
  auto store = std::make_shared<StudyStore>();
  CLI::App* cmd = app.add_subcommand(
      "compare-profiles",
      "Compare the minimum-time trapezoid with the jerk-limited S-curve on the same belt drive, "
      "each with the feed-forward u = F·r and with no compensation: move time, load settling "
      "time, residual vibration, motor velocity spike, peak motor torque, taught-data peaks. "
      "Prints JSON (SI).");
  cmd->add_option("project", *project, "belt project file (JSON)")->required();
  auto* j_opt = cmd->add_option("--j-max", *j_max,
                                "jerk limit of the S-curve [rad/s³] (default: the project's "
                                "motion.j_max, else a_max · belt-mode frequency)");
  cmd->add_option("--tolerance", opts->tolerance, "load settling tolerance [rad] (default 1e-4)");
  store->addOptions(cmd);
  cmd->callback([opts, j_max, j_opt, project, store, &action] {
    if (j_opt->count() > 0) opts->j_max = *j_max;
    action = [opts, project, store]() -> int {
      auto p = loadProjectOrReport(*project);
      if (!p) return kExitBadInput;
      if (p->kind == io::ProjectKind::kMulti) return multiUnsupported("compare-profiles");
      auto c = pipeline::compareProfiles(*p, *opts);
      if (!c) return reportError(c.error());
      nlohmann::json report = pipeline::toJson(*c);
      if (int rc = store->store(pipeline::profileComparisonRecord(*p, *c), report); rc != kExitOk) {
        return rc;
      }
      printJson(report);
      return kExitOk;
    };
  });
}

}  // namespace flexteach::cli
