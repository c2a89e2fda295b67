// Writes TwinCAT 3 Scope View CSV exports for tests, from the layout Beckhoff documents for the
// export (Infosys TE13xx "Export in csv": Timelines All / For each sampletime, separators, decimal
// mark, EOF tag, Full Timestamp, sorting by sample time) and as Scope 3.4 writes it: a header of
// key/value lines with German dates, two blank lines, the channel block (one row per attribute,
// its key at the start of every time group), a blank line, the data (per group: time in ms, then
// the values; an ended group writes " " fields, or — at the end of a row — nothing).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace flexteach::test {

struct ScopeGenChannel {
  std::string name;
  std::string unit = "(None)";  // as TwinCAT writes it: "(None)", "V (Voltage)", "° (Degree)"
  double sample_ms = 1.0;
  std::size_t samples = 10;
  std::function<double(std::size_t)> value = [](std::size_t k) { return static_cast<double>(k); };
  double scale_factor = 1.0, offset = 0.0, unit_scale_factor = 1.0, unit_offset = 0.0;
  std::string data_type = "REAL64";
};

struct ScopeGenOptions {
  bool shared_time = false;  // "exclude double timestamps" (Timelines: For each sampletime)
  char separator = '\t';
  bool decimal_comma = false;
  bool eof = false;
  bool trailing_blanks = true;  // ended groups at a row's end write " " (else the row ends)
  bool full_timestamp = false;  // times as filetime ticks (100 ns since 1601)
  bool header = true;           // the Name/File/Starttime/Endtime block
};

inline std::string scopeGenNumber(double v, bool decimal_comma) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  std::string s = buf;
  if (decimal_comma) std::replace(s.begin(), s.end(), '.', ',');
  return s;
}

// Time groups: a group per channel, or consecutive channels with one sample time and length.
inline std::vector<std::vector<std::size_t>> scopeGenGroups(const std::vector<ScopeGenChannel>& ch,
                                                            bool shared) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < ch.size(); ++i) {
    const bool join = shared && !groups.empty() &&
                      ch[groups.back().front()].sample_ms == ch[i].sample_ms &&
                      ch[groups.back().front()].samples == ch[i].samples;
    if (join) {
      groups.back().push_back(i);
    } else {
      groups.push_back({i});
    }
  }
  return groups;
}

inline std::string writeScopeCsv(const std::vector<ScopeGenChannel>& ch, const ScopeGenOptions& o) {
  const std::string d(1, o.separator);
  // Scope 3.4 writes the header's sample times with ',' whatever the data's decimal mark.
  const bool header_comma = o.separator != ',';
  std::string out;
  if (o.header) {
    out += "Name" + d + "Prüfstand Achse 1\n";
    out += "File" + d + "C:\\TwinCAT\\Scope\\Messung Größe.csv\n";
    out += "Starttime of export" + d + "132959733843760000" + d + "Donnerstag, 3. März 2022" + d +
           "15:56:24.376\n";
    out += "Endtime of export" + d + "132959733853750000" + d + "Donnerstag, 3. März 2022" + d +
           "15:56:25.375\n\n\n";
  }
  const auto groups = scopeGenGroups(ch, o.shared_time);
  auto row = [&](const std::string& key,
                 const std::function<std::string(const ScopeGenChannel&)>& f) {
    std::string line;
    for (const auto& g : groups) {
      line += (line.empty() ? "" : d) + key;
      for (std::size_t i : g) line += d + f(ch[i]);
    }
    out += line + "\n";
  };
  auto num = [&](double v) { return scopeGenNumber(v, header_comma); };
  row("Name", [](const ScopeGenChannel& c) { return c.name; });
  row("SymbolComment", [](const ScopeGenChannel&) { return std::string(); });
  row("Data-Type", [](const ScopeGenChannel& c) { return c.data_type; });
  row("SampleTime[ms]", [&](const ScopeGenChannel& c) { return num(c.sample_ms); });
  row("VariableSize", [](const ScopeGenChannel&) { return std::string("8"); });
  row("SymbolBased", [](const ScopeGenChannel&) { return std::string("True"); });
  row("IndexGroup", [](const ScopeGenChannel&) { return std::string("16448"); });
  row("IndexOffset", [](const ScopeGenChannel&) { return std::string("385048"); });
  row("SymbolName", [](const ScopeGenChannel& c) { return "MAIN." + c.name; });
  row("NetID", [](const ScopeGenChannel&) { return std::string("192.168.178.20.1.1"); });
  row("Port", [](const ScopeGenChannel&) { return std::string("851"); });
  row("Offset", [&](const ScopeGenChannel& c) { return num(c.offset); });
  row("ScaleFactor", [&](const ScopeGenChannel& c) { return num(c.scale_factor); });
  row("BitMask", [](const ScopeGenChannel&) { return std::string("0xffffffffffffffff"); });
  row("Unit", [](const ScopeGenChannel& c) { return c.unit; });
  row("Unit ScaleFactor", [&](const ScopeGenChannel& c) { return num(c.unit_scale_factor); });
  row("Unit Offset", [&](const ScopeGenChannel& c) { return num(c.unit_offset); });
  out += "\n";
  std::size_t rows = 0;
  for (const auto& c : ch) rows = std::max(rows, c.samples);
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<std::string> fields;
    for (const auto& g : groups) {
      const ScopeGenChannel& head = ch[g.front()];
      if (r >= head.samples) {
        fields.insert(fields.end(), g.size() + 1, " ");
        continue;
      }
      const double ms = static_cast<double>(r) * head.sample_ms;
      if (o.full_timestamp) {
        const auto tick = 132959733843760000LL + static_cast<std::int64_t>(ms * 1e4 + 0.5);
        fields.push_back(std::to_string(tick));
      } else {
        fields.push_back(scopeGenNumber(ms, o.decimal_comma));
      }
      for (std::size_t i : g) fields.push_back(scopeGenNumber(ch[i].value(r), o.decimal_comma));
    }
    if (!o.trailing_blanks) {
      while (!fields.empty() && fields.back() == " ") fields.pop_back();
    }
    std::string line;
    for (std::size_t k = 0; k < fields.size(); ++k) line += (k ? d : "") + fields[k];
    out += line + "\n";
  }
  if (o.eof) out += "EOF\n";
  return out;
}

}  // namespace flexteach::test
