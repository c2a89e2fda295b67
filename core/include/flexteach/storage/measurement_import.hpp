#pragma once
// From a parsed measured log (io/log_import.hpp) to a measurement of the experiment log: the
// user maps columns to time, motor position and load position, with unit scaling to SI.
// Presenter flow: io::readLog → show the table → guessChannelMap → let the user edit it →
// makeMeasurement → ExperimentLog::addMeasurement. All functions are pure (any thread).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::storage {

struct ChannelSpec {
  std::string column{};           // column name (exact, then case-insensitive) or "#N" / "N"
  std::optional<double> scale{};  // factor to SI (s or rad); empty: from the column's unit
};

struct ChannelMap {
  ChannelSpec time{};                  // required; s, ms, us, µs, ns
  std::optional<ChannelSpec> motor{};  // motor position: rad, mrad, deg, °, rev
  std::optional<ChannelSpec> load{};   // load position
  // Logs with several time bases (TwinCAT Scope): a channel on another time base than `time` is
  // refused unless this is set; then it is resampled onto `time` (see resampleChannel).
  bool resample = false;
  // Errors (kInvalidArgument): empty time column, no position channel, scale not finite > 0.
  [[nodiscard]] Result<void> validate() const;
};

// Index of a column by name or 1-based number. Errors: kInvalidArgument listing the columns.
Result<std::size_t> findColumn(const io::LogTable& table, std::string_view name_or_number);

// Factor from `unit` to SI (time: s; otherwise rad). Errors: kInvalidArgument for an unknown
// unit (the message lists the known ones); "" gives 1 (caller warns).
Result<double> unitScale(std::string_view unit, bool is_time);

// A first guess for the preview: time = a column named "t"/"time…" or with a time unit, else
// the first; motor/load = names containing "motor"/"mot" and "load"/"last"; else columns 2, 3.
// With several time bases, motor/load are never time columns and time is the motor's (else the
// load's) time column.
ChannelMap guessChannelMap(const io::LogTable& table);

// A channel (t, v) at the instants `target` (t and target strictly increasing and uniform, in one
// unit), for the target instants [first, first + values.size()) inside t's span (± 1e-6 period).
// Where target's period is k times t's (k >= 1) every k-th sample is taken: exact, the instants
// must coincide within 1e-6 of t's period. Where t's period is k times target's (k >= 2) the
// values are interpolated linearly (exact at the coinciding instants). Errors (kInvalidArgument):
// periods that are no integer multiples (naming both), instants that do not coincide, fewer than
// 2 samples, t not strictly increasing, no overlap.
struct ResampledChannel {
  std::size_t first = 0;
  std::vector<double> values;
};
Result<ResampledChannel> resampleChannel(const std::vector<double>& t, const std::vector<double>& v,
                                         const std::vector<double>& target);

// A cell of the mapped columns that breaks the measured-series rule of `log compare`
// (common/sampled_series.hpp: finite times and values, strictly increasing times).
struct ImportFinding {
  std::size_t line = 0;  // 1-based line of the file
  std::string column;    // the column's name
  double value = 0.0;    // the cell as read (before the scale to SI)
  // e.g. "line 7, column \"load\": NaN is not finite"; "line 9, column \"t\": 0.002 ms is not
  // after the previous time 0.002 ms (a duplicate time)".
  std::string message;
};
struct ImportCheck {
  std::vector<ImportFinding> findings;  // the first max_findings, in row order per time base
  std::size_t total = 0;                // every finding
  [[nodiscard]] bool ok() const { return total == 0; }
};

// The rule applied to what makeMeasurement would store: the time column with the channels on
// its base, and a channel of another time base (TwinCAT Scope) with its own time column, each
// scaled to SI (a finite cell that its scale makes infinite is a finding too). Errors: those of
// map.validate(), findColumn and unitScale.
Result<ImportCheck> checkMappedColumns(const io::LogTable& table, const ChannelMap& map,
                                       std::size_t max_findings = 20);

// The measurement for run_id: series "t" [s] always, "motor_pos" / "load_pos" [rad] as mapped,
// all with t0 = first time and dt = the sample period when uniform (|Δt − dt| <= 1e-6·dt for
// every step), else dt = 0. channel_map records columns, units and scales used; source_hash is
// "fnv1a64:…" of source_bytes. Errors: those of validate() and findColumn, unknown units,
// fewer than 2 rows, a finding of checkMappedColumns (kInvalidArgument: the first finding's
// message and how many there are); with
// several time bases: a time column that is a channel, a channel not on the time column's base
// without map.resample (naming both columns and their sample times), resampling errors. The
// series then cover the instants where every mapped channel has data (channel_map "rows").
Result<MeasurementRecord> makeMeasurement(std::int64_t run_id, const io::LogTable& table,
                                          const ChannelMap& map, const std::string& source_name,
                                          std::string_view source_bytes);

// A measured log as read for import (the GUI's Import Measurement and `log import` alike): the
// table, the file's bytes (for the source hash: the file is read once) and its name.
struct MeasuredLog {
  io::LogTable table;
  std::string bytes;
  std::string name;  // the file name without its folder, as the measurement's source
};
// io::readLog with `parse`'s caps (size, rows). Errors: readLog's (they name the file).
Result<MeasuredLog> readMeasuredLog(const std::filesystem::path& file,
                                    const io::LogParseOptions& parse = {});
// makeMeasurement of `log` for run_id with `map`, its source the file's name and bytes. Errors:
// makeMeasurement's, prefixed with the file name.
Result<MeasurementRecord> measurementOf(std::int64_t run_id, const MeasuredLog& log,
                                        const ChannelMap& map);

}  // namespace flexteach::storage
