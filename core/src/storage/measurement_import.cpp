#include "flexteach/storage/measurement_import.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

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

std::optional<std::size_t> findByName(const io::LogTable& t,
                                      std::initializer_list<std::string_view> keys) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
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
  std::optional<std::size_t> time;
  for (std::size_t i = 0; i < t.columns.size() && !time; ++i) {
    const std::string n = lower(t.columns[i].name);
    if (n == "t" || n.starts_with("time") || n.starts_with("zeit") ||
        isTimeUnit(t.columns[i].unit)) {
      time = i;
    }
  }
  const std::size_t ti = time.value_or(0);
  m.time.column = "#" + std::to_string(ti + 1);
  auto motor = findByName(t, {"motor", "mot"});
  auto load = findByName(t, {"load", "last"});
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (i != ti && i != motor.value_or(ti) && i != load.value_or(ti)) rest.push_back(i);
  }
  if (!motor && !rest.empty()) motor = rest.front(), rest.erase(rest.begin());
  if (!load && !rest.empty()) load = rest.front();
  if (motor) m.motor = ChannelSpec{"#" + std::to_string(*motor + 1), std::nullopt};
  if (load) m.load = ChannelSpec{"#" + std::to_string(*load + 1), std::nullopt};
  return m;
}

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
  auto channel = [&](const ChannelSpec& spec, const std::string& role,
                     bool is_time) -> Result<std::vector<double>> {
    auto index = findColumn(t, spec.column);
    if (!index) return fail(index.error());
    const io::LogColumn& col = t.columns[*index];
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
    std::vector<double> v(col.values);
    for (double& x : v) x *= scale;
    return v;
  };
  auto time = channel(map.time, "time", true);
  if (!time) return fail(time.error());
  const std::vector<double>& tv = *time;
  for (std::size_t i = 1; i < tv.size(); ++i) {
    if (!(tv[i] > tv[i - 1])) {
      return fail(ErrorCode::kInvalidArgument,
                  "time is not strictly increasing at data row " + std::to_string(i + 1) +
                      " (line " + std::to_string(t.first_data_line + i) + " if no blank lines)");
    }
  }
  const double dt = (tv.back() - tv.front()) / static_cast<double>(tv.size() - 1);
  bool uniform = true;
  for (std::size_t i = 1; i < tv.size() && uniform; ++i) {
    uniform = std::abs((tv[i] - tv[i - 1]) - dt) <= 1e-6 * dt;
  }
  const double series_dt = uniform ? dt : 0.0;
  m.series.push_back({"t", "s", series_dt, tv.front(), tv});
  for (auto [spec, role] : {std::pair{&map.motor, "motor_pos"}, std::pair{&map.load, "load_pos"}}) {
    if (!*spec) continue;
    auto v = channel(**spec, role, false);
    if (!v) return fail(v.error());
    m.series.push_back({role, "rad", series_dt, tv.front(), std::move(*v)});
  }
  m.channel_map = {{"channels", channels},
                   {"uniform", uniform},
                   {"rows", t.rows()},
                   {"delimiter", std::string(1, t.delimiter)},
                   {"decimal_comma", t.decimal_comma},
                   {"encoding", t.encoding}};
  return m;
}

}  // namespace flexteach::storage
