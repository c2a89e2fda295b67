// `flexteach-cli log import`: a measured log onto a run, with the same rules as `log compare`.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flexteach/storage/measurement_import.hpp"
#include "log_cli.hpp"

namespace flexteach::cli {

namespace {

constexpr std::size_t kPreviewFindings = 20;  // the preview lists this many, and counts all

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
                           const Result<storage::MeasurementRecord>& check,
                           const Result<storage::ImportCheck>& findings) {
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
  nlohmann::json found = nlohmann::json::array();
  if (findings) {
    for (const auto& f : findings->findings) {
      found.push_back(
          {{"line", f.line}, {"column", f.column}, {"value", f.value}, {"message", f.message}});
    }
  }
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
          // The cells that `log compare` would refuse (so the import refuses them too).
          {"findings", found},
          {"findings_total", findings ? findings->total : 0},
          {"warnings", warnings}};
}

int runImport(const LogOptions& o) {
  io::LogParseOptions parse;
  parse.max_file_bytes = o.max_bytes;
  parse.max_rows = o.max_rows;
  auto read = storage::readMeasuredLog(o.file, parse);
  if (!read) return reportError(read.error());
  const io::LogTable& table = read->table;
  auto map = channelMap(table, o);
  if (!map) return reportError(map.error());
  if (o.preview) {
    auto findings = storage::checkMappedColumns(table, *map, kPreviewFindings);
    printJson(
        previewJson(table, *map, storage::makeMeasurement(o.id, table, *map, "", ""), findings));
    return kExitOk;
  }
  auto m = storage::measurementOf(o.id, *read, *map);
  if (!m) return reportError(m.error());
  read->bytes = std::string();  // the measurement holds what it needs: free the file's copy
  // The database is opened only now: a log that cannot be imported leaves no new database.
  auto log = openLog(o);
  if (!log) return reportError(log.error());
  auto id = log->addMeasurement(*m);
  if (!id) return reportError(id.error());
  printJson({{"measurement_id", *id},
             {"run_id", o.id},
             {"rows", m->series.front().values.size()},
             {"channel_map", m->channel_map}});
  return kExitOk;
}

}  // namespace

void registerLogImport(CLI::App* log, Action& action, const std::shared_ptr<LogOptions>& o) {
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
                "time, the map, map_error when the import would fail, findings: the cells "
                "`log compare` would refuse, by line and column)");
  imp->add_option("--max-bytes", o->max_bytes,
                  "refuse a larger file (default 2 GiB); binary content is refused anyway")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  imp->add_option("--max-rows", o->max_rows, "refuse more data rows (default 1e8)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  imp->callback([&action, o] { action = [o] { return runImport(*o); }; });
}

}  // namespace flexteach::cli
