// flexteach-cli tune and robustness (issue 9): the filter pole γ chosen under the drive's limits,
// and the feed-forward's sensitivity to model errors. Both can store the study in the
// experiment log (--save / --db).
#include <atomic>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/pipeline/study_records.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::cli {

namespace {

std::string orDash(const std::optional<double>& x) { return x ? formatNumber(*x) : "—"; }

// What a study runs on: a belt project, or the belt axis `axis` of a multi-axis project as the
// multi run runs it (synchronised). Prints the error and returns nullopt otherwise.
std::optional<io::Project> studyProject(const io::Project& p, const std::string& axis,
                                        std::string_view command) {
  if (p.kind != io::ProjectKind::kMulti) {
    if (axis.empty()) return p;
    reportError(Error{ErrorCode::kInvalidArgument,
                      "--axis applies to multi-axis projects; this one is of kind \"" +
                          std::string(io::projectKindName(p.kind)) + "\""});
    return std::nullopt;
  }
  std::string names;
  for (std::size_t i = 0; i < p.multi.axes.size(); ++i) {
    const io::AxisProject& a = p.multi.axes[i];
    if (a.kind == io::AxisKind::kBelt) names += (names.empty() ? "" : ", ") + a.name;
    if (a.name != axis) continue;
    if (a.kind != io::AxisKind::kBelt) {
      reportError(
          Error{ErrorCode::kInvalidArgument, "--axis " + axis + ": " + std::string(command) +
                                                 " studies belt axes; this one is a flexible arm"});
      return std::nullopt;
    }
    auto synced = pipeline::synchronisedAxisProject(p, i);
    if (!synced) {
      reportError(synced.error());
      return std::nullopt;
    }
    return *synced;
  }
  reportError(Error{ErrorCode::kInvalidArgument,
                    std::string(command) + " on a multi-axis project studies one belt axis: " +
                        (axis.empty() ? std::string("give --axis NAME")
                                      : "there is no belt axis \"" + axis + "\"") +
                        " (belt axes: " + names + ")"});
  return std::nullopt;
}

void printTuneText(const pipeline::TuneResult& r) {
  std::printf("γ scan %s … %s rad/s, %zu + %zu runs, settling tolerance %s rad\n",
              formatNumber(r.params.gamma_min).c_str(), formatNumber(r.params.gamma_max).c_str(),
              r.scan.size(), r.refinement.size(), formatNumber(r.params.tolerance).c_str());
  std::printf(
      "limits: velocity %s rad/s, acceleration %s rad/s², torque %s N·m, torque rate %s "
      "N·m/s, spike %s rad/s\n",
      orDash(r.limits.velocity).c_str(), orDash(r.limits.acceleration).c_str(),
      orDash(r.limits.torque).c_str(), orDash(r.limits.torque_rate).c_str(),
      orDash(r.limits.spike).c_str());
  auto line = [](const char* label, const pipeline::TunePoint& p) {
    std::printf(
        "%-12s γ %-10s settles %-10s s  torque %-10s N·m  taught v %-9s rad/s  a %-9s "
        "rad/s²  spike %-9s rad/s%s\n",
        label, formatNumber(p.gamma).c_str(), orDash(p.settling_time).c_str(),
        formatNumber(p.peak_torque).c_str(), formatNumber(p.taught_peak_velocity).c_str(),
        formatNumber(p.taught_peak_acceleration).c_str(), formatNumber(p.spike_height).c_str(),
        p.feasible() ? "" : "  (breaks a limit)");
  };
  if (r.project_point) line("project", *r.project_point);
  if (r.recommended) line("recommended", *r.recommended);
  std::printf("%s\n", r.reason.c_str());
}

// "tune: 12/51" on stderr, at most every 5 % (the callback runs on worker threads).
pipeline::StudyProgress progressReporter(const char* what) {
  auto last = std::make_shared<std::atomic<int>>(-1);
  return [what, last](int done, int total) {
    const int pct = total > 0 ? 100 * done / total : 0;
    int prev = last->load();
    if (pct / 5 == prev / 5 && done != total) return;
    if (!last->compare_exchange_strong(prev, pct)) return;
    std::fprintf(stderr, "%s: %d/%d\n", what, done, total);
  };
}

Result<std::vector<pipeline::PlantParam>> parsePlantParams(const std::vector<std::string>& names) {
  std::vector<pipeline::PlantParam> out;
  for (const auto& name : names) {
    auto p = pipeline::parsePlantParam(name);
    if (!p) return fail(p.error());
    out.push_back(*p);
  }
  return out;
}

// "-20:20" (percent) → {-0.2, 0.2}.
Result<std::pair<double, double>> parseRange(const std::string& text) {
  const auto colon = text.find(':');
  auto bad = [&] {
    return fail(ErrorCode::kInvalidArgument,
                "--range must be LOW:HIGH in percent (e.g. -20:20), got \"" + text + "\"");
  };
  if (colon == std::string::npos) return bad();
  try {
    std::size_t a = 0, b = 0;
    const std::string lo = text.substr(0, colon), hi = text.substr(colon + 1);
    const double l = std::stod(lo, &a), h = std::stod(hi, &b);
    if (a != lo.size() || b != hi.size()) return bad();
    return std::pair{l / 100.0, h / 100.0};
  } catch (const std::exception&) {
    return bad();
  }
}

}  // namespace

void StudyStore::addOptions(CLI::App* cmd) {
  cmd->add_flag("--save", save, "store the study in the experiment log");
  cmd->add_option("--db", db, "experiment log database (implies --save; default: the user's)");
}

int StudyStore::store(const storage::RunRecord& record, nlohmann::json& report) const {
  if (!save && db.empty()) return kExitOk;
  std::filesystem::path path = db;
  if (path.empty()) {
    auto def = storage::defaultDatabasePath();
    if (!def) return reportError(def.error());
    path = *def;
  }
  auto log = storage::ExperimentLog::open(path);
  if (!log) return reportError(log.error());
  auto id = log->addRun(record);
  if (!id) return reportError(id.error());
  report["log"] = {{"id", *id}, {"db", log->path().string()}};
  return kExitOk;
}

void registerTune(CLI::App& app, Action& action) {
  struct Options {
    std::string project;
    pipeline::TuneParams params;
    std::optional<double> v, a, torque, rate, spike;
    std::string axis;
    bool json = false, max_limits = false, progress = false;
    StudyStore store;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Choose the filter pole γ of H = γ⁴/(s+γ)⁴: the γ whose compensated load settles first "
      "while the taught data and the simulated motor stay within every limit (the project's "
      "motion.motor_limits unless given here). Every figure comes from a full simulated run. "
      "Prints a summary, or the whole study with --json (SI units).");
  cmd->add_option("project", o->project, "belt or multi-axis project file (JSON)")->required();
  cmd->add_option("--axis", o->axis,
                  "multi-axis project: the belt axis to tune, synchronised as the multi run "
                  "runs it (set its compensation.gamma)");
  cmd->add_option("--tolerance", o->params.tolerance, "load settling tolerance [rad]")
      ->capture_default_str();
  cmd->add_option("--gamma-min", o->params.gamma_min, "scan start [rad/s] (2 / move time)");
  cmd->add_option("--gamma-max", o->params.gamma_max, "scan end [rad/s] (min(0.2π/T, 10 ω_belt))");
  cmd->add_option("--points", o->params.scan_points, "log-spaced scan points")
      ->capture_default_str();
  cmd->add_option("--margin", o->params.margin, "lower every limit by this fraction")
      ->capture_default_str();
  cmd->add_option("--max-velocity", o->v, "motor velocity limit [rad/s]");
  cmd->add_option("--max-acceleration", o->a, "motor acceleration limit [rad/s²]");
  cmd->add_option("--max-torque", o->torque, "motor torque limit [N·m]");
  cmd->add_option("--max-torque-rate", o->rate, "motor torque-rate limit [N·m/s]");
  cmd->add_option("--max-spike", o->spike, "motor velocity spike limit [rad/s]");
  cmd->add_option("--threads", o->params.threads, "worker threads (0: all cores)");
  cmd->add_flag("--max-limits", o->max_limits,
                "also find the largest a_max and v_max that fit at the recommended γ");
  cmd->add_flag("--json", o->json, "print the whole study as JSON");
  cmd->add_flag("--progress", o->progress, "report the runs done on stderr");
  o->store.addOptions(cmd);
  cmd->callback([o, &action] {
    action = [o]() -> int {
      auto file = loadProjectOrReport(o->project);
      if (!file) return kExitBadInput;
      auto p = studyProject(*file, o->axis, "tune");
      if (!p) return kExitBadInput;
      const pipeline::TuneLimits given{o->v, o->a, o->torque, o->rate, o->spike};
      if (given.any()) o->params.limits = pipeline::limitsOverProject(*p, given);
      auto r = pipeline::tuneGamma(*p, o->params, o->progress ? progressReporter("tune") : nullptr);
      if (!r) return reportError(r.error());
      nlohmann::json report = pipeline::toJson(*r);
      if (o->max_limits && r->recommended) {
        auto ml = pipeline::maxLimits(*p, r->recommended->gamma, o->params);
        if (!ml) return reportError(ml.error());
        report["max_limits"] = pipeline::toJson(*ml);
      }
      if (int rc = o->store.store(pipeline::tuneRecord(*p, *r), report); rc != kExitOk) return rc;
      if (o->json) {
        printJson(report);
      } else {
        printTuneText(*r);
        if (report.contains("max_limits")) {
          const auto& ml = report["max_limits"];
          auto num = [](const nlohmann::json& x) {
            return x.is_number() ? formatNumber(x.get<double>()) : std::string("none");
          };
          std::printf("at this γ: a_max up to %s rad/s²%s, v_max up to %s rad/s%s\n",
                      num(ml["max_a_max_rad_s2"]).c_str(),
                      ml["a_max_unbounded"].get<bool>() ? " (or more)" : "",
                      num(ml["max_v_max_rad_s"]).c_str(),
                      ml["v_max_unbounded"].get<bool>() ? " (or more)" : "");
        }
        if (report.contains("log")) {
          std::printf("stored as run %s in %s\n", report["log"]["id"].dump().c_str(),
                      report["log"]["db"].get<std::string>().c_str());
        }
      }
      return r->recommended ? kExitOk : kExitFailed;
    };
  });
}

void registerRobustness(CLI::App& app, Action& action) {
  struct Options {
    std::string project, range = "-20:20";
    std::vector<std::string> params = {"K_L"}, mc_params;
    pipeline::RobustnessParams rp;
    double spread_percent = 10.0;
    std::string axis;
    bool progress = false;
    StudyStore store;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "robustness",
      "Apply the taught data designed on the project's model to plants whose parameters differ "
      "by a relative error: residual vibration, final error, spike height and peak torque over a "
      "grid of one or two parameters, the error band that keeps the residual vibration below "
      "a fraction of the uncompensated one, and optionally Monte Carlo over several parameters. "
      "Prints JSON (SI units; errors relative).");
  cmd->add_option("project", o->project, "belt or multi-axis project file (JSON)")->required();
  cmd->add_option("--axis", o->axis,
                  "multi-axis project: the belt axis to study, synchronised as the multi run "
                  "runs it");
  cmd->add_option("--param", o->params, "K_L, J_L, D_L, J_M, Kp or Kv; once or twice (K_L)");
  cmd->add_option("--range", o->range, "error range LOW:HIGH in percent (-20:20)");
  cmd->add_option("--points", o->rp.points, "grid points per parameter")->capture_default_str();
  cmd->add_option("--threshold", o->rp.threshold_ratio,
                  "band threshold, fraction of the uncompensated residual")
      ->capture_default_str();
  cmd->add_option("--monte-carlo", o->rp.monte_carlo, "Monte Carlo samples")->capture_default_str();
  cmd->add_option("--mc-param", o->mc_params, "parameters varied by Monte Carlo (K_L J_L D_L J_M)");
  cmd->add_option("--spread", o->spread_percent, "Monte Carlo uniform error ± percent")
      ->capture_default_str();
  cmd->add_option("--seed", o->rp.seed, "Monte Carlo seed")->capture_default_str();
  cmd->add_flag(
      "--no-grid", [o](std::int64_t) { o->params.clear(); }, "Monte Carlo only");
  cmd->add_option("--threads", o->rp.threads, "worker threads (0: all cores)");
  cmd->add_flag("--progress", o->progress, "report the plants done on stderr");
  o->store.addOptions(cmd);
  cmd->callback([o, &action] {
    action = [o]() -> int {
      auto range = parseRange(o->range);
      if (!range) return reportError(range.error());
      o->rp.range_low = range->first;
      o->rp.range_high = range->second;
      o->rp.spread = o->spread_percent / 100.0;
      auto grid = parsePlantParams(o->params);
      if (!grid) return reportError(grid.error());
      o->rp.grid = std::move(*grid);
      if (!o->mc_params.empty()) {
        auto mc = parsePlantParams(o->mc_params);
        if (!mc) return reportError(mc.error());
        o->rp.monte_carlo_params = std::move(*mc);
      }
      auto file = loadProjectOrReport(o->project);
      if (!file) return kExitBadInput;
      auto project = studyProject(*file, o->axis, "robustness");
      if (!project) return kExitBadInput;
      auto r = pipeline::robustness(*project, o->rp,
                                    o->progress ? progressReporter("robustness") : nullptr);
      if (!r) return reportError(r.error());
      nlohmann::json report = pipeline::toJson(*r);
      if (int rc = o->store.store(pipeline::robustnessRecord(*project, *r), report);
          rc != kExitOk) {
        return rc;
      }
      printJson(report);
      return kExitOk;
    };
  });
}

}  // namespace flexteach::cli
