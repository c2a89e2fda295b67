// `flexteach-cli log …`: the experiment log (SQLite) from the command line. JSON on stdout.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/pipeline/compare_measurement.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_records.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/storage/measurement_import.hpp"
#include "log_access.hpp"
#include "log_cli.hpp"

namespace flexteach::cli {

Result<storage::ExperimentLog> openLog(const LogOptions& o, bool create) {
  return openLogAt(o.db, create);
}

namespace {

int runAdd(const LogOptions& o) {
  auto project = loadProjectOrReport(o.project);
  if (!project) return kExitBadInput;
  storage::RunRecord record;
  if (project->kind == io::ProjectKind::kMulti) {
    auto run = pipeline::runMulti(*project);
    if (!run) return reportError(run.error());
    record = pipeline::multiRunRecord(*project, *run);
  } else if (project->kind == io::ProjectKind::kArm) {
    auto run = pipeline::runArm(*project);
    if (!run) return reportError(run.error());
    record = pipeline::armRunRecord(*project, *run);
  } else {
    auto run = pipeline::runBelt(*project);
    if (!run) return reportError(run.error());
    record = pipeline::beltRunRecord(*project, *run);
  }
  if (!o.name.empty()) record.name = o.name;
  if (!o.notes.empty()) record.notes = o.notes;
  record.tags = o.tags;
  auto log = openLog(o, true);
  if (!log) return reportError(log.error());
  auto id = log->addRun(record);
  if (!id) return reportError(id.error());
  printJson({{"id", *id}, {"series", record.series.size()}, {"db", log->path().string()}});
  return kExitOk;
}

int runSeries(const LogOptions& o) {
  auto log = openLog(o);
  if (!log) return reportError(log.error());
  auto s = log->loadSeries(o.id, o.series);
  if (!s) return reportError(s.error());
  const auto n = static_cast<Eigen::Index>(s->values.size());
  Eigen::VectorXd t(n), v = Eigen::Map<const Eigen::VectorXd>(s->values.data(), n);
  for (Eigen::Index k = 0; k < n; ++k) t[k] = s->t0 + static_cast<double>(k) * s->dt;
  auto w = io::writeCsv(o.csv, {{"t", &t}, {s->name, &v}},
                        {"run=" + std::to_string(o.id), "unit=" + s->unit});
  if (!w) return reportError(w.error());
  printJson(
      {{"run_id", o.id}, {"series", s->name}, {"unit", s->unit}, {"samples", n}, {"csv", o.csv}});
  return kExitOk;
}

int runCompare(const LogOptions& o) {
  analysis::CompareParams params;
  params.max_offset_s = o.max_offset;
  if (auto v = params.validate(); !v) return reportError(v.error());
  auto log = openLog(o);
  if (!log) return reportError(log.error());
  auto run = log->loadRun(o.id, true);
  if (!run) return reportError(run.error());
  std::optional<storage::MeasurementRecord> m;
  if (o.measurement == 0) {
    auto latest = log->loadLatestMeasurement(o.id);
    if (!latest) return reportError(latest.error());
    if (!*latest) {
      return reportError(Error{ErrorCode::kInvalidArgument,
                               "run " + std::to_string(o.id) +
                                   " has no measurements; import one with `log import " +
                                   std::to_string(o.id) + " FILE`"});
    }
    m = std::move(*latest);
  } else {
    auto loaded = log->loadMeasurement(o.measurement);
    if (!loaded) return reportError(loaded.error());
    m = std::move(*loaded);
  }
  auto c = pipeline::compareMeasurement(*run, *m, params);
  if (!c) return reportError(c.error());
  printJson(pipeline::toJson(*c));
  return kExitOk;
}

int runList(storage::ExperimentLog& lg, const LogOptions& opts) {
  storage::RunFilter f;
  f.text = opts.text;
  if (!opts.tag.empty()) f.tag = opts.tag;
  if (!opts.kind.empty()) f.kind = opts.kind;
  if (!opts.from.empty()) f.from = opts.from;
  if (!opts.to.empty()) f.to = opts.to;
  f.trash = opts.trash ? storage::TrashFilter::kOnly : storage::TrashFilter::kExclude;
  f.limit = opts.limit;
  auto runs = lg.listRuns(f);
  if (!runs) return reportError(runs.error());
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : *runs) out.push_back(storage::toJson(r));
  printJson(out);
  return kExitOk;
}

int runShow(storage::ExperimentLog& lg, const LogOptions& opts) {
  auto run = lg.loadRun(opts.id, true);
  if (!run) return reportError(run.error());
  nlohmann::json j = storage::toJson(*run);
  nlohmann::json ms = nlohmann::json::array();
  auto measured = lg.listMeasurements(opts.id);
  if (!measured) return reportError(measured.error());
  for (const auto& m : *measured) ms.push_back(storage::toJson(m));
  j["measurements"] = ms;
  // The series checks of `log check` on this run and its measurements: a damaged series or
  // an unusable time axis fails the command (exit 1) as it fails check.
  auto verified = lg.checkRun(opts.id);
  if (!verified) return reportError(verified.error());
  if (!verified->ok) {
    std::string what;
    for (const auto& c : verified->corrupt) what += (what.empty() ? "" : "; ") + c.message;
    return reportError(Error{ErrorCode::kCorrupt, what});
  }
  printJson(j);
  return kExitOk;
}

int runCheck(storage::ExperimentLog& lg, const LogOptions&) {
  auto r = lg.check();
  if (!r) return reportError(r.error());
  printJson(storage::toJson(*r));
  return r->ok ? kExitOk : kExitFailed;
}

int runBackup(storage::ExperimentLog& lg, const LogOptions& opts) {
  auto r = lg.backup(opts.file);
  if (!r) return reportError(r.error());
  printJson({{"backup", opts.file}, {"from", lg.path().string()}});
  return kExitOk;
}

int runTrash(storage::ExperimentLog& lg, const LogOptions& opts) {
  auto r = lg.trashRun(opts.id);
  if (!r) return reportError(r.error());
  printJson({{"trashed", opts.id}});
  return kExitOk;
}

int runRestore(storage::ExperimentLog& lg, const LogOptions& opts) {
  auto r = lg.restoreRun(opts.id);
  if (!r) return reportError(r.error());
  printJson({{"restored", opts.id}});
  return kExitOk;
}

int runEmptyTrash(storage::ExperimentLog& lg, const LogOptions&) {
  auto n = lg.emptyTrash();
  if (!n) return reportError(n.error());
  printJson({{"deleted", *n}});
  return kExitOk;
}

// What a subcommand's callback sets: the action run after parsing, with or without the log open.
struct LogCallbacks {
  Action& action;
  std::shared_ptr<LogOptions> o;
  [[nodiscard]] std::function<void()> plain(std::function<int(const LogOptions&)> f) const {
    return [&a = action, o = o, f] { a = [o, f] { return f(*o); }; };
  }
  [[nodiscard]] std::function<void()> withDb(
      std::function<int(storage::ExperimentLog&, const LogOptions&)> f) const {
    return plain([f](const LogOptions& opts) -> int {
      auto lg = openLog(opts);
      if (!lg) return reportError(lg.error());
      return f(*lg, opts);
    });
  }
};

void registerLogMaintenance(CLI::App* log, const LogCallbacks& cb) {
  const std::shared_ptr<LogOptions>& o = cb.o;
  CLI::App* check = log->add_subcommand(
      "check",
      "Integrity check: SQLite integrity_check, foreign keys, every series' checksum and time "
      "axis (dt, t0, a measurement's sample times). Exit 1 when anything is wrong.");
  check->callback(cb.withDb(runCheck));

  CLI::App* backup = log->add_subcommand(
      "backup", "Write a consistent copy (SQLite online backup; safe while others write).");
  backup->add_option("file", o->file, "destination file")->required();
  backup->callback(cb.withDb(runBackup));

  CLI::App* trash = log->add_subcommand("trash", "Move a run to the trash (see list --trash).");
  trash->add_option("id", o->id, "run id")->required();
  trash->callback(cb.withDb(runTrash));
  CLI::App* restore = log->add_subcommand("restore", "Take a run out of the trash.");
  restore->add_option("id", o->id, "run id")->required();
  restore->callback(cb.withDb(runRestore));
  CLI::App* empty = log->add_subcommand("empty-trash", "Delete the trashed runs for good.");
  empty->callback(cb.withDb(runEmptyTrash));
}

}  // namespace

void registerLog(CLI::App& app, Action& action) {
  auto o = std::make_shared<LogOptions>();
  CLI::App* log = app.add_subcommand(
      "log",
      "Experiment log (SQLite, default $XDG_DATA_HOME/FlexTeach/experiments.sqlite): add "
      "runs, list, show, export series, import measured logs and compare them with the run, "
      "check and back up.");
  log->add_option("--db", o->db,
                  "database file (`log add` creates it when missing or empty; every other "
                  "command needs an existing log)");
  log->require_subcommand(1);
  const LogCallbacks cb{action, o};

  CLI::App* add = log->add_subcommand(
      "add",
      "Run a belt or arm project and store the run (project, parameters, metrics, all "
      "series). "
      "Prints {id, series, db}.");
  add->alias("record");
  add->add_option("project", o->project, "project file (JSON)")->required();
  add->add_option("--name", o->name, "run name (default: the project's)");
  add->add_option("--notes", o->notes, "notes");
  add->add_option("--tag", o->tags, "tag (repeatable)");
  add->callback(cb.plain(runAdd));

  CLI::App* list = log->add_subcommand("list", "List runs, newest first (JSON array).");
  list->add_option("--text", o->text, "substring of name, notes or a tag (case-insensitive)");
  list->add_option("--tag", o->tag, "exact tag");
  list->add_option("--kind", o->kind, "belt or arm");
  list->add_option("--from", o->from, "created at or after (ISO 8601 UTC, e.g. 2026-12-14)");
  list->add_option("--to", o->to, "created before (ISO 8601 UTC)");
  list->add_flag("--trash", o->trash, "list the trash instead");
  list->add_option("--limit", o->limit, "at most N runs")->check(CLI::NonNegativeNumber);
  list->add_flag("--json", o->json, "JSON output (the default)");
  list->callback(cb.withDb(runList));

  CLI::App* show = log->add_subcommand(
      "show",
      "Show a run: parameters, metrics, series (name, unit, dt, count, checksum) and "
      "measurements; every series, the measurements' too, is read and verified as by `check` "
      "(exit 1 when one fails).");
  show->add_option("id", o->id, "run id")->required();
  show->add_flag("--json", o->json, "JSON output (the default)");
  show->callback(cb.withDb(runShow));

  CLI::App* series = log->add_subcommand("series", "Write one series of a run as CSV (t, value).");
  series->add_option("id", o->id, "run id")->required();
  series->add_option("name", o->series, "series name (see `log show`)")->required();
  series->add_option("--csv", o->csv, "output file, %.17g")->required();
  series->callback(cb.plain(runSeries));

  registerLogImport(log, action, o);

  CLI::App* compare = log->add_subcommand(
      "compare",
      "Compare a measurement with its run's simulation: time offset (cross-correlation of the "
      "velocities), RMS and max error before and after aligning, peak velocities and spikes "
      "(JSON).");
  compare->add_option("id", o->id, "run id")->required();
  compare->add_option("--measurement", o->measurement,
                      "measurement id (default: the run's latest; see `log show`)");
  compare->add_option("--max-offset", o->max_offset, "bound of the offset search, s (0 … 10)")
      ->capture_default_str();
  compare->add_flag("--json", o->json, "JSON output (the default)");
  compare->callback(cb.plain(runCompare));

  registerLogMaintenance(log, cb);
}

}  // namespace flexteach::cli
