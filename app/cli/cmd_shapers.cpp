// flexteach-cli compare-shapers: ZV, ZVD, EI and MZV input shapers on the belt mode against the
// feed-forward and no compensation, on the same plant (issue 9).
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/pipeline/study_records.hpp"

namespace flexteach::cli {

void registerCompareShapers(CLI::App& app, Action& action) {
  auto opts = std::make_shared<pipeline::ShaperComparisonParams>();
  auto project = std::make_shared<std::string>();
  auto store = std::make_shared<StudyStore>();
  CLI::App* cmd = app.add_subcommand(
      "compare-shapers",
      "Compare input shaping (ZV, ZVD, EI, MZV designed on the model's belt mode) with the "
      "feed-forward u = F·r and with no compensation on the same belt drive: reference end, load "
      "settling time, residual vibration, peak motor torque and the K_L-error band over which the "
      "residual vibration stays below a fraction of the uncompensated one. Prints JSON (SI).");
  cmd->add_option("project", *project, "belt project file (JSON)")->required();
  cmd->add_option("--tolerance", opts->tolerance, "load settling tolerance [rad] (default 1e-4)");
  cmd->add_option("--range", opts->robustness_range,
                  "± relative K_L error scanned for the band (default 0.3)");
  cmd->add_option("--points", opts->robustness_points, "odd number of grid points (default 31)");
  cmd->add_option("--threshold", opts->threshold_ratio,
                  "band threshold, fraction of the uncompensated residual (default 0.05)");
  cmd->add_option("--ei-tolerance", opts->vibration_tolerance, "EI shaper's V (default 0.05)");
  store->addOptions(cmd);
  cmd->callback([opts, project, store, &action] {
    action = [opts, project, store]() -> int {
      auto p = loadProjectOrReport(*project);
      if (!p) return kExitBadInput;
      if (p->kind == io::ProjectKind::kMulti) return multiUnsupported("compare-shapers");
      auto c = pipeline::compareShapers(*p, *opts);
      if (!c) return reportError(c.error());
      nlohmann::json report = pipeline::toJson(*c);
      if (int rc = store->store(pipeline::shaperComparisonRecord(*p, *c), report); rc != kExitOk) {
        return rc;
      }
      printJson(report);
      return kExitOk;
    };
  });
}

}  // namespace flexteach::cli
