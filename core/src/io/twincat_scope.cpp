#include "flexteach/io/twincat_scope.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>

#include "log_text.hpp"

namespace flexteach::io {

namespace {

using ScopeRow = std::vector<detail::Field>;

constexpr std::size_t kScopeDecimalProbeRows = 4000;
constexpr double kScopeFiletimeMin = 1e15;  // larger times are filetime ticks (Full Timestamp)

bool scopeBlank(std::string_view line) { return detail::trim(line).empty(); }

// Either decimal mark: Scope 3.4 writes the header's sample times with ',' whatever the data use.
bool scopeHeaderNumber(std::string_view s, double& v) {
  return detail::parseNumber(s, false, v) || detail::parseNumber(s, true, v);
}

// "V (Voltage)" → "V", "(None)" → "": the unit's symbol, then its quantity in parentheses.
std::string scopeUnit(std::string_view text) {
  std::string_view t = detail::trim(text);
  if (t.size() >= 2 && t.back() == ')') {
    const std::size_t p = t.rfind('(');
    if (p != std::string_view::npos) t = detail::trim(t.substr(0, p));
  }
  return std::string(t);
}

std::string scopeNumberText(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

std::string scopeQuote(std::string_view s) { return "\"" + std::string(s.substr(0, 40)) + "\""; }

struct ScopeLayout {
  std::vector<std::size_t> starts;  // 0-based field of each group's key / time column
  std::size_t width = 0;            // fields of the Name row
};

// Channels and groups from the Name row.
Result<ScopeLayout> scopeChannels(const ScopeRow& row, std::size_t line, ScopeExport& x) {
  ScopeLayout l;
  l.width = row.size();
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (detail::equalsNoCase(row[k].text, "Name")) l.starts.push_back(k);
  }
  for (std::size_t g = 0; g < l.starts.size(); ++g) {
    const std::size_t end = g + 1 < l.starts.size() ? l.starts[g + 1] : l.width;
    if (l.starts[g] + 1 >= end) {
      return fail(detail::parseError(line, row[l.starts[g]].column,
                                     "\"Name\" (field " + std::to_string(l.starts[g] + 1) +
                                         ") starts a time group without channels"));
    }
    for (std::size_t k = l.starts[g] + 1; k < end; ++k) {
      ScopeChannel c;
      c.name = std::string(row[k].text);
      if (c.name.empty()) c.name = "channel " + std::to_string(x.channels.size() + 1);
      c.group = g;
      c.time_field = l.starts[g] + 1;
      c.value_field = k + 1;
      x.channels.push_back(std::move(c));
    }
  }
  x.groups = l.starts.size();
  return l;
}

Result<void> scopeNumberAttribute(std::string_view key, const detail::Field& f, std::size_t line,
                                  double& out) {
  if (f.text.empty()) return {};
  if (!scopeHeaderNumber(f.text, out)) {
    return fail(detail::parseError(
        line, f.column, std::string(key) + " " + scopeQuote(f.text) + " is not a number"));
  }
  return {};
}

// One attribute row (SampleTime[ms], Unit, …): its key must stand where the Name row starts
// each group, else the columns would be read for the wrong channels.
Result<void> scopeAttribute(const ScopeRow& row, std::size_t line, const ScopeLayout& l,
                            ScopeExport& x) {
  const std::string_view key = row[0].text;
  for (std::size_t g = 0; g < l.starts.size(); ++g) {
    const std::size_t k = l.starts[g];
    if (k >= row.size() || !detail::equalsNoCase(row[k].text, key)) {
      const std::size_t col = k < row.size() ? row[k].column : 0;
      return fail(detail::parseError(
          line, col,
          "attribute row " + scopeQuote(key) + ": field " + std::to_string(k + 1) + " is " +
              (k < row.size() ? scopeQuote(row[k].text) : std::string("missing")) + ", expected " +
              scopeQuote(key) + " where the Name row starts time group " + std::to_string(g + 1)));
    }
  }
  const detail::Field none{};
  for (ScopeChannel& c : x.channels) {
    const detail::Field& f = c.value_field - 1 < row.size() ? row[c.value_field - 1] : none;
    Result<void> r;
    double ms = 0.0;
    if (detail::equalsNoCase(key, "SymbolComment")) c.comment = std::string(f.text);
    if (detail::equalsNoCase(key, "Data-Type")) c.data_type = std::string(f.text);
    if (detail::equalsNoCase(key, "Unit")) c.unit = scopeUnit(f.text);
    if (detail::equalsNoCase(key, "SampleTime[ms]") || detail::equalsNoCase(key, "SampleTime")) {
      r = scopeNumberAttribute(key, f, line, ms);
      c.sample_time_s = ms * 1e-3;
    }
    if (detail::equalsNoCase(key, "ScaleFactor"))
      r = scopeNumberAttribute(key, f, line, c.scale_factor);
    if (detail::equalsNoCase(key, "Offset")) r = scopeNumberAttribute(key, f, line, c.offset);
    if (detail::equalsNoCase(key, "Unit ScaleFactor"))
      r = scopeNumberAttribute(key, f, line, c.unit_scale_factor);
    if (detail::equalsNoCase(key, "Unit Offset"))
      r = scopeNumberAttribute(key, f, line, c.unit_offset);
    if (!r) return r;
  }
  return {};
}

bool scopeDecimalComma(const std::vector<std::string_view>& lines, std::size_t from, char d) {
  if (d == ',') return false;
  const std::size_t end = std::min(lines.size(), from + kScopeDecimalProbeRows);
  for (std::size_t i = from; i < end; ++i) {
    if (lines[i].find(',') != std::string_view::npos) return true;
  }
  return false;
}

// The time of a group in ms; Full Timestamp ticks (100 ns) relative to the first one seen.
bool scopeTime(std::string_view s, ScopeExport& x, std::optional<std::int64_t>& first_tick,
               double& ms) {
  std::int64_t tick = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), tick);
  const bool integral = r.ec == std::errc() && r.ptr == s.data() + s.size();
  if (integral && static_cast<double>(tick) > kScopeFiletimeMin) {
    if (!first_tick) first_tick = tick;
    x.full_timestamp = true;
    ms = static_cast<double>(tick - *first_tick) * 1e-4;
    return true;
  }
  return detail::parseNumber(s, x.decimal_comma, ms);
}

// One data row: each group's time, then its channels' values; ended groups stay blank.
Result<void> scopeDataRow(const ScopeRow& f, std::size_t line, const ScopeLayout& l, ScopeExport& x,
                          std::vector<std::size_t>& ended,
                          std::optional<std::int64_t>& first_tick) {
  if (f.size() > l.width) {
    return fail(detail::parseError(line, f[l.width].column,
                                   std::to_string(f.size()) + " fields, expected at most " +
                                       std::to_string(l.width) + " (a ragged row)"));
  }
  auto text = [&](std::size_t field) {
    return field - 1 < f.size() ? f[field - 1].text : std::string_view{};
  };
  std::size_t ci = 0;
  for (std::size_t g = 0; g < l.starts.size(); ++g) {
    const std::size_t tf = l.starts[g] + 1;
    const std::size_t first = ci;
    while (ci < x.channels.size() && x.channels[ci].group == g) ++ci;
    const std::string& head = x.channels[first].name;
    if (text(tf).empty()) {
      if (ended[g] == 0) ended[g] = line;
      for (std::size_t c = first; c < ci; ++c) {
        if (!text(x.channels[c].value_field).empty()) {
          return fail(detail::parseError(line, f[x.channels[c].value_field - 1].column,
                                         "a value of " + scopeQuote(x.channels[c].name) +
                                             " without a time (field " + std::to_string(tf) +
                                             " is empty)"));
        }
      }
      continue;
    }
    if (ended[g] != 0) {
      return fail(detail::parseError(line, f[tf - 1].column,
                                     "the time column of " + scopeQuote(head) + " (field " +
                                         std::to_string(tf) + ") resumes after it ended at line " +
                                         std::to_string(ended[g]) + " (interrupted rows)"));
    }
    double t = 0.0;
    if (!scopeTime(text(tf), x, first_tick, t)) {
      return fail(detail::parseError(
          line, f[tf - 1].column,
          "time of " + scopeQuote(head) + " " + scopeQuote(text(tf)) + " is not a number"));
    }
    for (std::size_t c = first; c < ci; ++c) {
      ScopeChannel& ch = x.channels[c];
      double v = 0.0;
      const std::string_view s = text(ch.value_field);
      if (!detail::parseNumber(s, x.decimal_comma, v)) {
        const std::size_t col = ch.value_field - 1 < f.size() ? f[ch.value_field - 1].column : 0;
        return fail(detail::parseError(
            line, col,
            "field " + std::to_string(ch.value_field) + " (" + scopeQuote(ch.name) + ") " +
                (s.empty() ? std::string("is empty") : scopeQuote(s) + " is not a number")));
      }
      ch.time_ms.push_back(t);
      ch.values.push_back(v);
    }
  }
  return {};
}

}  // namespace

std::optional<char> twinCatSeparator(const std::vector<std::string_view>& lines,
                                     std::optional<char> forced) {
  std::size_t i = 0;
  while (i < lines.size() && scopeBlank(lines[i])) ++i;
  if (i == lines.size() || lines[i].size() < 5 ||
      !detail::equalsNoCase(lines[i].substr(0, 4), "Name")) {
    return std::nullopt;
  }
  const char d = lines[i][4];
  const bool sep = !std::isalnum(static_cast<unsigned char>(d)) && d != '.' && d != '-' &&
                   d != '+' && d != ' ' && d != '"';
  if (!sep || (forced && *forced != d)) return std::nullopt;
  // A Scope export, not a table whose first column is headed "Name": a key of the header or
  // channel block, or a Name row of several time groups, above the first numeric row.
  static constexpr std::array<std::string_view, 7> kKeys = {
      "File",          "SampleTime[ms]", "SampleTime",         "Data-Type",
      "SymbolComment", "StartRecord",    "Starttime of export"};
  for (; i < lines.size(); ++i) {
    if (scopeBlank(lines[i])) continue;
    const auto f = detail::splitFields(lines[i], d);
    double v = 0.0;
    if (scopeHeaderNumber(f[0].text, v)) break;
    const bool key = std::any_of(kKeys.begin(), kKeys.end(), [&](std::string_view k) {
      return detail::equalsNoCase(f[0].text, k);
    });
    const auto names = std::count_if(f.begin(), f.end(), [](const detail::Field& x) {
      return detail::equalsNoCase(x.text, "Name");
    });
    if (key || names >= 2) return d;
  }
  return std::nullopt;
}

Result<ScopeExport> parseTwinCatScope(const std::vector<std::string_view>& lines, char d,
                                      std::optional<bool> decimal_comma) {
  ScopeExport x;
  x.delimiter = d;
  // The channels' Name row is the last "Name" row above the first row starting with a number.
  std::optional<std::size_t> name_line, data_line;
  for (std::size_t i = 0; i < lines.size() && !data_line; ++i) {
    if (scopeBlank(lines[i])) continue;
    const auto f = detail::splitFields(lines[i], d);
    double v = 0.0;
    if (detail::equalsNoCase(f[0].text, "Name"))
      name_line = i;
    else if (name_line && scopeHeaderNumber(f[0].text, v))
      data_line = i;
  }
  if (!name_line) return fail(ErrorCode::kParse, "TwinCAT Scope: no \"Name\" row of channels");
  if (!data_line) {
    return fail(detail::parseError(*name_line + 1, 0, "TwinCAT Scope: no data rows below"));
  }
  for (std::size_t i = 0; i < *name_line; ++i) {
    if (scopeBlank(lines[i])) continue;
    const auto f = detail::splitFields(lines[i], d);
    std::string value;
    for (std::size_t k = 1; k < f.size(); ++k) value += (k > 1 ? " " : "") + std::string(f[k].text);
    x.header.emplace_back(std::string(f[0].text), value);
  }
  x.channel_line = *name_line + 1;
  auto layout = scopeChannels(detail::splitFields(lines[*name_line], d), x.channel_line, x);
  if (!layout) return fail(layout.error());
  for (std::size_t i = *name_line + 1; i < *data_line; ++i) {
    if (scopeBlank(lines[i])) continue;
    if (auto r = scopeAttribute(detail::splitFields(lines[i], d), i + 1, *layout, x); !r) {
      return fail(r.error());
    }
  }
  x.decimal_comma = decimal_comma.value_or(scopeDecimalComma(lines, *data_line, d));
  std::size_t last = lines.size();
  while (last > *data_line && scopeBlank(lines[last - 1])) --last;
  if (last > *data_line + 1 && detail::trim(lines[last - 1]) == "EOF") x.eof_tag = true, --last;
  std::vector<std::size_t> ended(x.groups, 0);  // 1-based line where a group's time ended
  std::optional<std::int64_t> first_tick;
  x.first_data_line = *data_line + 1;
  for (std::size_t i = *data_line; i < last; ++i) {
    if (scopeBlank(lines[i])) continue;
    if (detail::trim(lines[i]) == "EOF") {
      return fail(detail::parseError(i + 1, 1, "\"EOF\" before the end of the data"));
    }
    auto r = scopeDataRow(detail::splitFields(lines[i], d), i + 1, *layout, x, ended, first_tick);
    if (!r) return fail(r.error());
    x.last_data_line = i + 1;
  }
  for (const ScopeChannel& c : x.channels) {
    if (c.values.empty()) {
      return fail(detail::parseError(x.channel_line, 0,
                                     "channel " + scopeQuote(c.name) + " (field " +
                                         std::to_string(c.value_field) + ") has no samples"));
    }
  }
  return x;
}

void detail::twinCatTable(LogTable& t, ScopeExport& x) {
  t.format = LogFormat::kTwinCatScope;
  t.delimiter = x.delimiter;
  t.decimal_comma = x.decimal_comma;
  t.header_line = x.channel_line;
  t.first_data_line = x.first_data_line;
  t.last_data_line = x.last_data_line;
  t.metadata = std::move(x.header);
  const bool same = std::all_of(x.channels.begin(), x.channels.end(), [&](const ScopeChannel& c) {
    return c.time_ms == x.channels[0].time_ms;
  });
  // A group reuses the time column of an earlier one with the same times (Timelines "All"
  // writes one per channel), so that such channels can be imported together.
  std::vector<std::size_t> time_columns;
  std::size_t time_index = 0;
  for (std::size_t i = 0; i < x.channels.size(); ++i) {
    ScopeChannel& c = x.channels[i];
    if (i == 0 || x.channels[i - 1].group != c.group) {
      const auto reuse = std::find_if(time_columns.begin(), time_columns.end(), [&](std::size_t k) {
        return t.columns[k].values == c.time_ms;
      });
      if (reuse != time_columns.end()) {
        time_index = *reuse;
      } else {
        time_index = t.columns.size();
        time_columns.push_back(time_index);
        t.columns.push_back(LogColumn{same ? "time" : c.name + " time", "ms", c.time_ms, time_index,
                                      c.sample_time_s});
      }
    }
    LogColumn vc{c.name, c.unit, std::move(c.values), time_index, c.sample_time_s};
    vc.attributes = {{"data_type", c.data_type},
                     {"comment", c.comment},
                     {"scale_factor", scopeNumberText(c.scale_factor)},
                     {"offset", scopeNumberText(c.offset)},
                     {"unit_scale_factor", scopeNumberText(c.unit_scale_factor)},
                     {"unit_offset", scopeNumberText(c.unit_offset)}};
    t.columns.push_back(std::move(vc));
  }
  if (x.full_timestamp) {
    t.warnings.push_back({"full_timestamp", "filetime stamps read as ms since the first one"});
  }
}

}  // namespace flexteach::io
