#pragma once
// TwinCAT 3 Scope View CSV exports (issue 19), read from the layout Beckhoff documents (Infosys,
// TE13xx TC3 Scope View, "Export in csv": options Timelines All / For each sampletime, Sort
// channels by sampletime, Scale values before export, Include EOF-Tag, Full Timestamp,
// CSV-Separator incl. custom, decimal mark; "Export to svb" for the header fields) and checked
// against the Scope 3.4 exports published as test data of the pytcs project:
//
//   Name<d>ScopeName                            header: key<d>value… lines (Name, File,
//   File<d>C:\…\rec.csv                          "Starttime of export", "Endtime of export" with
//   Starttime of export<d>1329…<d>Montag, 2. Mai 2022<d>15:56:24.376     filetime, German date,
//   time) <blank lines> Name<d>a<d>Name<d>b<d>c                     channel block, one row per
//   attribute; its key starts SymbolComment<d><d>SymbolComment<d><d>      each time group.
//   Timelines "All": a group per channel SampleTime[ms]<d>0,2<d>SampleTime[ms]<d>1<d>1
//   (Name<d>a<d>Name<d>b); "For each sampletime" …  Unit<d>(None)…, Unit ScaleFactor, Unit Offset
//   (exclude double timestamps): consecutive <blank line>                                channels
//   with one sample time share it (b, c here) 0<d>1,5<d>0<d>7<d>8                         data: per
//   group its time (ms since the first 0,2<d>1,6<d> <d> <d>                         sample), then
//   its channels' values; a group that has EOF                                         ended writes
//   blank fields or the row just ends.
//
// Each channel keeps its own time base and length. Values are returned as written: the file does
// not record whether "Scale values before export" was on, so the header's ScaleFactor/Offset and
// Unit ScaleFactor/Unit Offset are reported, not applied. Not supported: a blank (space)
// separator (its missing-value fields cannot be told apart), "Timelines: None" (no time columns),
// trigger and marker tables after the data.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::io {

struct ScopeChannel {
  std::string name;
  std::string unit;          // "V" from "V (Voltage)"; "" for "(None)" or no Unit row
  std::string data_type;     // "REAL64" …, "" when not given
  std::string comment;       // SymbolComment
  double sample_time_s = 0;  // SampleTime[ms] / 1000; 0 when not given
  double scale_factor = 1.0, offset = 0.0;            // ScaleFactor, Offset
  double unit_scale_factor = 1.0, unit_offset = 0.0;  // Unit ScaleFactor, Unit Offset
  std::size_t group = 0;        // 0-based time group: channels of one group share its time column
  std::size_t time_field = 0;   // 1-based field of the group's time column in the data rows
  std::size_t value_field = 0;  // 1-based field of the channel's values
  std::vector<double> time_ms;  // ms since the first sample (Full Timestamp: since the first tick)
  std::vector<double> values;   // as written
};

struct ScopeExport {
  char delimiter = '\t';
  bool decimal_comma = false;
  bool eof_tag = false;
  bool full_timestamp = false;  // times were written as filetime ticks (100 ns)
  std::vector<std::pair<std::string, std::string>> header;  // lines above the channel block
  std::size_t channel_line = 0;     // 1-based line of the channels' Name row
  std::size_t first_data_line = 0;  // 1-based
  std::size_t last_data_line = 0;   // 1-based
  std::size_t groups = 0;           // number of time columns
  std::vector<ScopeChannel> channels;
};

// The separator when `lines` look like a Scope export: the first non-blank line is "Name"
// followed by a separator character (not a letter, digit, '.', '-' or '+'); `forced` must match.
std::optional<char> twinCatSeparator(const std::vector<std::string_view>& lines,
                                     std::optional<char> forced = std::nullopt);

// Reads the export (lines without line ends, already UTF-8). Errors (kParse), each naming the line
// (1-based) and where it applies the column: no channel Name row above the data, a group without
// channels, an attribute row whose keys are not where the Name row starts its groups, a bad
// number (field and text), a value without a time, a group's time column resuming after it ended,
// a row wider than the channel block, an "EOF" line before the end, a channel without samples.
Result<ScopeExport> parseTwinCatScope(const std::vector<std::string_view>& lines, char delimiter,
                                      std::optional<bool> decimal_comma = std::nullopt);

}  // namespace flexteach::io
