#include "flexteach/storage/measurement_import.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "flexteach/storage/series_codec.hpp"

namespace flexteach::storage {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool isTimeUnit(std::string_view unit) {
  const std::string u = lower(unit);
  return u == "s" || u == "ms" || u == "us" || u == "µs" || u == "ns" || u == "sec";
}

template <class Skip>
std::optional<std::size_t> findByName(const io::LogTable& t,
                                      std::initializer_list<std::string_view> keys, Skip skip) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (skip(i)) continue;
    const std::string n = lower(t.columns[i].name);
    for (auto k : keys) {
      if (n.find(k) != std::string::npos) return i;
    }
  }
  return std::nullopt;
}

}  // namespace

Result<void> ChannelMap::validate() const {
  if (time.column.empty()) {
    return fail(ErrorCode::kInvalidArgument, "the channel map needs a time column");
  }
  if (!motor && !load) {
    return fail(ErrorCode::kInvalidArgument,
                "the channel map needs a motor or a load position column");
  }
  for (const auto* c : {&time, motor ? &*motor : nullptr, load ? &*load : nullptr}) {
    if (c != nullptr && c->scale && !(std::isfinite(*c->scale) && *c->scale > 0.0)) {
      return fail(ErrorCode::kInvalidArgument,
                  "scale of column \"" + c->column + "\" must be finite and > 0");
    }
  }
  return {};
}

Result<std::size_t> findColumn(const io::LogTable& t, std::string_view key) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i].name == key) return i;
  }
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (lower(t.columns[i].name) == lower(key)) return i;
  }
  std::string_view num = (!key.empty() && key.front() == '#') ? key.substr(1) : key;
  std::size_t n = 0;
  const auto r = std::from_chars(num.data(), num.data() + num.size(), n);
  if (r.ec == std::errc() && r.ptr == num.data() + num.size() && n >= 1 && n <= t.columns.size()) {
    return n - 1;
  }
  std::string list;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    list += (i ? ", #" : "#") + std::to_string(i + 1) + " \"" + t.columns[i].name + "\"";
  }
  return fail(ErrorCode::kInvalidArgument,
              "no column \"" + std::string(key) + "\"; the log has " + list);
}

Result<double> unitScale(std::string_view unit, bool is_time) {
  const std::string u = lower(unit);
  if (u.empty()) return 1.0;
  if (is_time) {
    if (u == "s" || u == "sec") return 1.0;
    if (u == "ms") return 1e-3;
    if (u == "us" || u == "µs") return 1e-6;
    if (u == "ns") return 1e-9;
    return fail(ErrorCode::kInvalidArgument, "unknown time unit \"" + std::string(unit) +
                                                 "\" (known: s, ms, us, µs, ns); "
                                                 "give the scale to seconds explicitly");
  }
  if (u == "rad") return 1.0;
  if (u == "mrad") return 1e-3;
  if (u == "deg" || u == "°") return std::numbers::pi / 180.0;
  if (u == "rev" || u == "turn" || u == "r") return 2.0 * std::numbers::pi;
  return fail(ErrorCode::kInvalidArgument,
              "unknown position unit \"" + std::string(unit) +
                  "\" (known: rad, mrad, deg, °, rev); give the scale to rad explicitly, e.g. "
                  "2π/counts per revolution for encoder counts");
}

ChannelMap guessChannelMap(const io::LogTable& t) {
  ChannelMap m;
  auto is_time_column = [&](std::size_t i) { return t.columns[i].time_column == i; };
  std::optional<std::size_t> time;
  for (std::size_t i = 0; i < t.columns.size() && !time; ++i) {
    const std::string n = lower(t.columns[i].name);
    if (n == "t" || n.starts_with("time") || n.starts_with("zeit") ||
        isTimeUnit(t.columns[i].unit)) {
      time = i;
    }
  }
  const std::size_t ti = time.value_or(0);
  auto motor = findByName(t, {"motor", "mot"}, is_time_column);
  auto load = findByName(t, {"load", "last"}, is_time_column);
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (i != ti && i != motor.value_or(ti) && i != load.value_or(ti) && !is_time_column(i)) {
      rest.push_back(i);
    }
  }
  if (!motor && !rest.empty()) motor = rest.front(), rest.erase(rest.begin());
  if (!load && !rest.empty()) load = rest.front();
  // Several time bases: the time column is the motor's (else the load's).
  const auto first = motor ? motor : load;
  const std::size_t tc = first ? t.columns[*first].time_column.value_or(ti) : ti;
  m.time.column = "#" + std::to_string(tc + 1);
  if (motor) m.motor = ChannelSpec{"#" + std::to_string(*motor + 1), std::nullopt};
  if (load) m.load = ChannelSpec{"#" + std::to_string(*load + 1), std::nullopt};
  return m;
}

namespace {

std::string sampleTimeText(const io::LogColumn& c) {
  if (!(c.sample_time_s > 0.0)) return "";
  std::ostringstream o;
  o.precision(6);
  o << " (" << c.sample_time_s * 1e3 << " ms)";
  return o.str();
}

struct MappedColumn {
  std::size_t index = 0;
  std::vector<double> values;  // scaled to SI
  std::size_t first = 0;       // first instant of the time column it covers
};

// The channel v on the time column's base: as it is, or resampled when map.resample allows.
Result<void> ontoTimeBase(const io::LogTable& t, const ChannelMap& map, std::size_t time_index,
                          const std::vector<double>& tv, const std::string& role, MappedColumn& v,
                          nlohmann::json& channel) {
  const io::LogColumn& col = t.columns[v.index];
  const io::LogColumn& tcol = t.columns[time_index];
  if (col.time_column && *col.time_column != time_index) {
    const io::LogColumn& own = t.columns[*col.time_column];
    if (!map.resample) {
      return fail(ErrorCode::kInvalidArgument,
                  "channel \"" + col.name + "\" (" + role + ") is sampled on \"" + own.name + "\"" +
                      sampleTimeText(own) + ", not on the chosen time column \"" + tcol.name +
                      "\"" + sampleTimeText(tcol) + ": map time to \"" + own.name +
                      "\" or allow resampling");
    }
    auto own_scale = unitScale(own.unit, true);
    if (!own_scale) return fail(own_scale.error().withContext("column \"" + own.name + "\""));
    std::vector<double> own_t = own.values;
    for (double& x : own_t) x *= *own_scale;
    auto r = resampleChannel(own_t, v.values, tv);
    if (!r) {
      return fail(
          r.error().withContext("resampling \"" + col.name + "\" onto \"" + tcol.name + "\""));
    }
    v.first = r->first;
    v.values = std::move(r->values);
    channel["resampled_from"] = own.name;
  } else if (v.values.size() != tv.size()) {
    return fail(ErrorCode::kInvalidArgument,
                "column \"" + col.name + "\" has " + std::to_string(v.values.size()) +
                    " values, its time column " + std::to_string(tv.size()));
  }
  return {};
}

// One mapped column scaled to SI (the spec's scale, else its unit's), recorded in `channels`
// under `role`.
Result<MappedColumn> mappedColumn(const io::LogTable& t, const ChannelSpec& spec,
                                  const std::string& role, bool is_time, nlohmann::json& channels) {
  auto index = findColumn(t, spec.column);
  if (!index) return fail(index.error());
  const io::LogColumn& col = t.columns[*index];
  if (is_time && col.time_column && *col.time_column != *index) {
    return fail(ErrorCode::kInvalidArgument,
                "column \"" + col.name +
                    "\" is a channel, not a time column; its time column is \"" +
                    t.columns[*col.time_column].name + "\"");
  }
  double scale = 1.0;
  if (spec.scale) {
    scale = *spec.scale;
  } else {
    auto s = unitScale(col.unit, is_time);
    if (!s) return fail(s.error().withContext("column \"" + col.name + "\""));
    scale = *s;
  }
  channels[role] = {
      {"column", col.name}, {"index", *index + 1}, {"unit", col.unit}, {"scale", scale}};
  MappedColumn out{*index, col.values, 0};
  for (double& x : out.values) x *= scale;
  return out;
}

// What `log compare` would refuse is not stored (the one rule: common/sampled_series.hpp).
Result<void> refuseWhatCompareRefuses(const io::LogTable& t, const ChannelMap& map) {
  auto check = checkMappedColumns(t, map, 1);
  if (!check) return fail(check.error());
  if (check->ok()) return {};
  const std::string more =
      check->total > 1 ? "; " + std::to_string(check->total) + " such cells (--preview lists them)"
                       : "";
  return fail(ErrorCode::kInvalidArgument,
              check->findings.front().message +
                  ": a measurement needs finite values and strictly increasing times" + more);
}

// The sample period when every step is within 1e-6 of the mean step, else 0 (non-uniform).
double uniformStep(const std::vector<double>& tv) {
  const double dt = (tv.back() - tv.front()) / static_cast<double>(tv.size() - 1);
  for (std::size_t i = 1; i < tv.size(); ++i) {
    if (!(std::abs((tv[i] - tv[i - 1]) - dt) <= 1e-6 * dt)) return 0.0;
  }
  return dt;
}

}  // namespace

Result<MeasurementRecord> makeMeasurement(std::int64_t run_id, const io::LogTable& t,
                                          const ChannelMap& map, const std::string& source_name,
                                          std::string_view source_bytes) {
  if (auto r = map.validate(); !r) return fail(r.error());
  if (t.rows() < 2) return fail(ErrorCode::kInvalidArgument, "the log has fewer than 2 rows");
  MeasurementRecord m;
  m.run_id = run_id;
  m.source_name = source_name;
  m.source_hash = checksumString(fnv1a64(source_bytes));
  m.format = std::string(io::logFormatName(t.format));
  nlohmann::json channels = nlohmann::json::object();
  auto time = mappedColumn(t, map.time, "time", true, channels);
  if (!time) return fail(time.error());
  std::vector<double> tv = std::move(time->values);
  if (tv.size() < 2) return fail(ErrorCode::kInvalidArgument, "the log has fewer than 2 rows");
  if (auto ok = refuseWhatCompareRefuses(t, map); !ok) return fail(ok.error());
  // The position channels, on the time column's base (resampled when allowed).
  std::vector<std::pair<const char*, MappedColumn>> mapped;
  std::size_t lo = 0, hi = tv.size();
  for (auto [spec, role] : {std::pair{&map.motor, "motor_pos"}, std::pair{&map.load, "load_pos"}}) {
    if (!*spec) continue;
    auto v = mappedColumn(t, **spec, role, false, channels);
    if (!v) return fail(v.error());
    if (auto r = ontoTimeBase(t, map, time->index, tv, role, *v, channels[role]); !r) {
      return fail(r.error());
    }
    lo = std::max(lo, v->first);
    hi = std::min(hi, v->first + v->values.size());
    mapped.emplace_back(role, std::move(*v));
  }
  if (hi < lo + 2) {
    return fail(ErrorCode::kInvalidArgument,
                "the mapped channels overlap in fewer than 2 instants");
  }
  tv = std::vector<double>(tv.begin() + static_cast<std::ptrdiff_t>(lo),
                           tv.begin() + static_cast<std::ptrdiff_t>(hi));
  const double series_dt = uniformStep(tv);
  const bool uniform = series_dt != 0.0;
  m.series.push_back({"t", "s", series_dt, tv.front(), tv});
  for (auto& [role, v] : mapped) {
    const auto from = static_cast<std::ptrdiff_t>(lo - v.first);
    std::vector<double> vals(v.values.begin() + from,
                             v.values.begin() + from + static_cast<std::ptrdiff_t>(tv.size()));
    m.series.push_back({role, "rad", series_dt, tv.front(), std::move(vals)});
  }
  m.channel_map = {{"channels", channels},
                   {"uniform", uniform},
                   {"rows", tv.size()},
                   {"first_row", lo + 1},
                   {"delimiter", std::string(1, t.delimiter)},
                   {"decimal_comma", t.decimal_comma},
                   {"encoding", t.encoding}};
  return m;
}

Result<MeasuredLog> readMeasuredLog(const std::filesystem::path& file,
                                    const io::LogParseOptions& parse) {
  MeasuredLog log;
  auto table = io::readLog(file, parse, &log.bytes);
  if (!table) return tl::unexpected(table.error());
  log.table = std::move(*table);
  log.name = file.filename().string();
  return log;
}

Result<MeasurementRecord> measurementOf(std::int64_t run_id, const MeasuredLog& log,
                                        const ChannelMap& map) {
  auto m = makeMeasurement(run_id, log.table, map, log.name, log.bytes);
  if (!m) return tl::unexpected(m.error().withContext(log.name));
  return m;
}

}  // namespace flexteach::storage
