// `flexteach-cli log …`: the experiment log (SQLite) from the command line. JSON on stdout.
#include <fstream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/pipeline/compare_measurement.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_records.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "flexteach/storage/measurement_import.hpp"

namespace flexteach::cli {

namespace {

struct LogOptions {
  std::string db;
  std::string project, file, name, notes, csv, series, map, scale;
  std::vector<std::string> tags;
  std::int64_t id = 0, limit = 0, measurement = 0;
  double max_offset = analysis::CompareParams{}.max_offset_s;
  storage::RunFilter filter;
  std::string text, tag, kind, from, to;
  bool trash = false, preview = false, json = true, resample = false;
};

Result<storage::ExperimentLog> openLog(const LogOptions& o) {
  std::filesystem::path path = o.db;
  if (path.empty()) {
    auto def = storage::defaultDatabasePath();
    if (!def) return fail(def.error());
    path = *def;
  }
  return storage::ExperimentLog::open(path);
}

// A database that cannot be opened or created where --db (or the default) points is bad input
// (exit 2), like a project file that cannot be read; other failures keep reportError's code.
int reportOpenError(const Error& error) {
  const int code = reportError(error);
  return error.code == ErrorCode::kIo ? kExitBadInput : code;
}

// "time=COL,motor=COL" → pairs. Errors name the bad item.
Result<std::vector<std::pair<std::string, std::string>>> parsePairs(const std::string& text,
                                                                    const std::string& option) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      return fail(
          ErrorCode::kInvalidArgument,
          option + " expects role=value items (roles time, motor, load), got \"" + item + "\"");
    }
    const std::string role = item.substr(0, eq);
    if (role != "time" && role != "motor" && role != "load") {
      return fail(ErrorCode::kInvalidArgument,
                  option + ": unknown role \"" + role + "\" (time, motor or load)");
    }
    out.emplace_back(role, item.substr(eq + 1));
  }
  return out;
}

Result<storage::ChannelMap> channelMap(const io::LogTable& table, const LogOptions& o) {
  storage::ChannelMap map = storage::guessChannelMap(table);
  if (!o.map.empty()) {
    auto pairs = parsePairs(o.map, "--map");
    if (!pairs) return fail(pairs.error());
    map.motor.reset();
    map.load.reset();
    for (const auto& [role, col] : *pairs) {
      storage::ChannelSpec spec{col, std::nullopt};
      if (role == "time") map.time = spec;
      if (role == "motor") map.motor = spec;
      if (role == "load") map.load = spec;
    }
  }
  if (!o.scale.empty()) {
    auto pairs = parsePairs(o.scale, "--scale");
    if (!pairs) return fail(pairs.error());
    for (const auto& [role, text] : *pairs) {
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
      } catch (const std::exception&) {
        return fail(ErrorCode::kInvalidArgument,
                    "--scale " + role + " must be a number, got \"" + text + "\"");
      }
      auto* spec = role == "time"    ? &map.time
                   : role == "motor" ? (map.motor ? &*map.motor : nullptr)
                                     : (map.load ? &*map.load : nullptr);
      if (spec == nullptr) {
        return fail(ErrorCode::kInvalidArgument,
                    "--scale " + role + ": that channel is not mapped");
      }
      spec->scale = v;
    }
  }
  map.resample = o.resample;
  if (auto r = map.validate(); !r) return fail(r.error());
  return map;
}

nlohmann::json previewJson(const io::LogTable& t, const storage::ChannelMap& map,
                           const Result<storage::MeasurementRecord>& check) {
  nlohmann::json cols = nlohmann::json::array();
  for (const auto& c : t.columns) {
    nlohmann::json first = nlohmann::json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(3, c.values.size()); ++i) {
      first.push_back(c.values[i]);
    }
    nlohmann::json col = {{"name", c.name}, {"unit", c.unit}, {"first", first}};
    if (c.time_column) {  // several time bases (TwinCAT Scope): each column's own
      col["time_column"] = t.columns[*c.time_column].name;
      col["sample_time_s"] = c.sample_time_s;
      col["samples"] = c.values.size();
      for (const auto& [k, v] : c.attributes) col["attributes"][k] = v;
    }
    cols.push_back(col);
  }
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : t.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  auto spec = [](const std::optional<storage::ChannelSpec>& s) {
    return s ? nlohmann::json(s->column) : nlohmann::json();
  };
  return {{"format", io::logFormatName(t.format)},
          {"encoding", t.encoding},
          {"delimiter", std::string(1, t.delimiter)},
          {"decimal_comma", t.decimal_comma},
          {"rows", t.rows()},
          {"first_data_line", t.first_data_line},
          {"columns", cols},
          {"map",
           {{"time", map.time.column},
            {"motor", spec(map.motor)},
            {"load", spec(map.load)},
            {"resample", map.resample}}},
          // Whether the import would succeed with this map (e.g. channels of other time bases).
          {"map_error", check ? nlohmann::json() : nlohmann::json(check.error().message)},
          {"warnings", warnings}};
}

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
  auto log = openLog(o);
  if (!log) return reportOpenError(log.error());
  auto id = log->addRun(record);
  if (!id) return reportError(id.error());
  printJson({{"id", *id}, {"series", record.series.size()}, {"db", log->path().string()}});
  return kExitOk;
}

int runImport(const LogOptions& o) {
  auto table = io::readLog(o.file);
  if (!table) return reportError(table.error());
  auto map = channelMap(*table, o);
  if (!map) return reportError(map.error());
  if (o.preview) {
    printJson(previewJson(*table, *map, storage::makeMeasurement(o.id, *table, *map, "", "")));
    return kExitOk;
  }
  std::ifstream in(o.file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  auto m = storage::makeMeasurement(o.id, *table, *map,
                                    std::filesystem::path(o.file).filename().string(), bytes);
  if (!m) return reportError(m.error());
  auto log = openLog(o);
  if (!log) return reportOpenError(log.error());
  auto id = log->addMeasurement(*m);
  if (!id) return reportError(id.error());
  printJson({{"measurement_id", *id},
             {"run_id", o.id},
             {"rows", m->series.front().values.size()},
             {"channel_map", m->channel_map}});
  return kExitOk;
}

int runSeries(const LogOptions& o) {
  auto log = openLog(o);
  if (!log) return reportOpenError(log.error());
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
  if (!log) return reportOpenError(log.error());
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

}  // namespace

void registerLog(CLI::App& app, Action& action) {
  auto o = std::make_shared<LogOptions>();
  CLI::App* log = app.add_subcommand(
      "log",
      "Experiment log (SQLite, default $XDG_DATA_HOME/FlexTeach/experiments.sqlite): add "
      "runs, list, show, export series, import measured logs and compare them with the run, "
      "check and back up.");
  log->add_option("--db", o->db, "database file (created when missing)");
  log->require_subcommand(1);
  auto set = [&action, o](std::function<int(const LogOptions&)> f) {
    return [&action, o, f] { action = [o, f] { return f(*o); }; };
  };
  auto with_db = [o, set](std::function<int(storage::ExperimentLog&, const LogOptions&)> f) {
    return set([f](const LogOptions& opts) -> int {
      auto lg = openLog(opts);
      if (!lg) return reportOpenError(lg.error());
      return f(*lg, opts);
    });
  };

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
  add->callback(set(runAdd));

  CLI::App* list = log->add_subcommand("list", "List runs, newest first (JSON array).");
  list->add_option("--text", o->text, "substring of name, notes or a tag (case-insensitive)");
  list->add_option("--tag", o->tag, "exact tag");
  list->add_option("--kind", o->kind, "belt or arm");
  list->add_option("--from", o->from, "created at or after (ISO 8601 UTC, e.g. 2026-12-14)");
  list->add_option("--to", o->to, "created before (ISO 8601 UTC)");
  list->add_flag("--trash", o->trash, "list the trash instead");
  list->add_option("--limit", o->limit, "at most N runs")->check(CLI::NonNegativeNumber);
  list->add_flag("--json", o->json, "JSON output (the default)");
  list->callback(with_db([](storage::ExperimentLog& lg, const LogOptions& opts) -> int {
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
  }));

  CLI::App* show = log->add_subcommand(
      "show",
      "Show a run: parameters, metrics, series (name, unit, dt, count, checksum) and "
      "measurements; every series is read and verified.");
  show->add_option("id", o->id, "run id")->required();
  show->add_flag("--json", o->json, "JSON output (the default)");
  show->callback(with_db([](storage::ExperimentLog& lg, const LogOptions& opts) -> int {
    auto run = lg.loadRun(opts.id, true);
    if (!run) return reportError(run.error());
    nlohmann::json j = storage::toJson(*run);
    nlohmann::json ms = nlohmann::json::array();
    auto measured = lg.listMeasurements(opts.id);
    if (!measured) return reportError(measured.error());
    for (const auto& m : *measured) ms.push_back(storage::toJson(m));
    j["measurements"] = ms;
    printJson(j);
    return kExitOk;
  }));

  CLI::App* series = log->add_subcommand("series", "Write one series of a run as CSV (t, value).");
  series->add_option("id", o->id, "run id")->required();
  series->add_option("name", o->series, "series name (see `log show`)")->required();
  series->add_option("--csv", o->csv, "output file, %.17g")->required();
  series->callback(set(runSeries));

  CLI::App* imp = log->add_subcommand(
      "import",
      "Import a measured CSV log (drive, scope, TwinCAT Scope) onto a run. Delimiter, "
      "decimal comma, encoding and units are detected; --preview shows the result "
      "and the column map without storing.");
  imp->add_option("id", o->id, "run id")->required();
  imp->add_option("file", o->file, "measured log (CSV)")->required()->check(CLI::ExistingFile);
  imp->add_option("--map", o->map, "time=COL,motor=COL,load=COL (name or #number)");
  imp->add_option("--scale", o->scale,
                  "factor to SI per role, e.g. time=0.001,motor=1.5708e-4 (default: from units)");
  imp->add_flag("--resample", o->resample,
                "TwinCAT Scope logs of several time bases: resample the mapped channels onto the "
                "time column's base (only where the sample times are integer multiples; "
                "default: refuse channels of another base)");
  imp->add_flag("--preview", o->preview,
                "parse and print the preview only (columns with their time column and sample "
                "time, the map, map_error when the import would fail)");
  imp->callback(set(runImport));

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
  compare->callback(set(runCompare));

  CLI::App* check = log->add_subcommand(
      "check",
      "Integrity check: SQLite integrity_check, foreign keys, every series' checksum. "
      "Exit 1 when anything is wrong.");
  check->callback(with_db([](storage::ExperimentLog& lg, const LogOptions&) -> int {
    auto r = lg.check();
    if (!r) return reportError(r.error());
    printJson(storage::toJson(*r));
    return r->ok ? kExitOk : kExitFailed;
  }));

  CLI::App* backup = log->add_subcommand(
      "backup", "Write a consistent copy (SQLite online backup; safe while others write).");
  backup->add_option("file", o->file, "destination file")->required();
  backup->callback(with_db([](storage::ExperimentLog& lg, const LogOptions& opts) -> int {
    auto r = lg.backup(opts.file);
    if (!r) return reportError(r.error());
    printJson({{"backup", opts.file}, {"from", lg.path().string()}});
    return kExitOk;
  }));

  CLI::App* trash = log->add_subcommand("trash", "Move a run to the trash (see list --trash).");
  trash->add_option("id", o->id, "run id")->required();
  trash->callback(with_db([](storage::ExperimentLog& lg, const LogOptions& opts) -> int {
    auto r = lg.trashRun(opts.id);
    if (!r) return reportError(r.error());
    printJson({{"trashed", opts.id}});
    return kExitOk;
  }));
  CLI::App* restore = log->add_subcommand("restore", "Take a run out of the trash.");
  restore->add_option("id", o->id, "run id")->required();
  restore->callback(with_db([](storage::ExperimentLog& lg, const LogOptions& opts) -> int {
    auto r = lg.restoreRun(opts.id);
    if (!r) return reportError(r.error());
    printJson({{"restored", opts.id}});
    return kExitOk;
  }));
  CLI::App* empty = log->add_subcommand("empty-trash", "Delete the trashed runs for good.");
  empty->callback(with_db([](storage::ExperimentLog& lg, const LogOptions&) -> int {
    auto n = lg.emptyTrash();
    if (!n) return reportError(n.error());
    printJson({{"deleted", *n}});
    return kExitOk;
  }));
}

}  // namespace flexteach::cli
