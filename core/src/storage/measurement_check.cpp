// checkMappedColumns: the measured-series rule of `log compare` applied at import
// (measurement_import.hpp).
#include <algorithm>
#include <cmath>
#include <map>

#include "flexteach/common/sampled_series.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/storage/measurement_import.hpp"

namespace flexteach::storage {

namespace {

struct ScaledColumn {
  std::size_t index = 0;
  double scale = 1.0;
  std::vector<double> values;  // scaled to SI
};

Result<ScaledColumn> scaled(const io::LogTable& t, std::size_t index,
                            const std::optional<double>& given, bool is_time) {
  const io::LogColumn& col = t.columns[index];
  double scale = 1.0;
  if (given) {
    scale = *given;
  } else {
    auto s = unitScale(col.unit, is_time);
    if (!s) return fail(s.error().withContext("column \"" + col.name + "\""));
    scale = *s;
  }
  ScaledColumn out{index, scale, col.values};
  for (double& x : out.values) x *= scale;
  return out;
}

std::string cellText(const io::LogColumn& col, double raw) {
  return formatNumber(raw) + (col.unit.empty() ? "" : " " + col.unit);
}

ImportFinding finding(const io::LogTable& t, const ScaledColumn& time,
                      const std::vector<ScaledColumn>& channels, const common::SampleIssue& e) {
  const ScaledColumn& c =
      e.kind == common::SampleIssueKind::kValueNotFinite ? channels[e.channel] : time;
  const io::LogColumn& col = t.columns[c.index];
  const double raw = col.values[e.index];
  ImportFinding f{t.lineOfRow(e.index), col.name, raw, ""};
  std::string what;
  if (e.kind == common::SampleIssueKind::kTimeNotIncreasing) {
    const double before = e.previous / c.scale;  // the previous finite time, as read
    what = cellText(col, raw) + " is not after the previous time " + cellText(col, before) +
           (e.value == e.previous ? " (a duplicate time)" : " (the time goes backwards)");
  } else if (std::isfinite(raw)) {
    what = cellText(col, raw) + " times the scale " + formatNumber(c.scale) + " is not finite";
  } else {
    what = formatNumber(raw) + " is not finite";
  }
  f.message = "line " + std::to_string(f.line) + ", column \"" + col.name + "\": " + what;
  return f;
}

}  // namespace

Result<ImportCheck> checkMappedColumns(const io::LogTable& t, const ChannelMap& map,
                                       std::size_t max_findings) {
  if (auto r = map.validate(); !r) return fail(r.error());
  auto time_index = findColumn(t, map.time.column);
  if (!time_index) return fail(time_index.error());
  // Channels grouped by the time column they are sampled on.
  std::map<std::size_t, std::vector<ScaledColumn>> by_base;
  std::map<std::size_t, std::optional<double>> base_scale{{*time_index, map.time.scale}};
  for (const auto* spec : {&map.motor, &map.load}) {
    if (!*spec) continue;
    auto index = findColumn(t, (*spec)->column);
    if (!index) return fail(index.error());
    auto v = scaled(t, *index, (*spec)->scale, false);
    if (!v) return fail(v.error());
    const std::size_t base = t.columns[*index].time_column.value_or(*time_index);
    base_scale.emplace(base, std::nullopt);  // another base: its own unit
    by_base[base].push_back(std::move(*v));
  }
  by_base.try_emplace(*time_index);
  ImportCheck out;
  for (const auto& [base, channels] : by_base) {
    auto time = scaled(t, base, base_scale[base], true);
    if (!time) return fail(time.error());
    std::vector<std::span<const double>> spans;
    for (const auto& c : channels) spans.emplace_back(c.values);
    const std::size_t room = max_findings - std::min(max_findings, out.findings.size());
    const common::SampleCheck check = common::checkSampledSeries(time->values, spans, room);
    out.total += check.total;
    for (const auto& e : check.issues) out.findings.push_back(finding(t, *time, channels, e));
  }
  return out;
}

}  // namespace flexteach::storage
