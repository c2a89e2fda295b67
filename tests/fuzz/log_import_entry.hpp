// The measured-log importer's fuzz entry point, shared by the libFuzzer target
// (tests/fuzz/log_import_fuzz.cpp, built by scripts/fuzz) and the corpus replay in every ctest run
// (tests/core/io/log_import_corpus_test.cpp): parse the bytes as `log import` does, then build the
// measurement with the guessed channel map, and check what must hold for any input.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/measurement_import.hpp"

namespace flexteach::test {

// Empty when every invariant holds; else what was violated. Never throws for any bytes.
inline std::string checkLogImport(std::string_view bytes) {
  // Default detection, and a forced dialect chosen by the first byte (the paths of the options).
  io::LogParseOptions forced;
  if (!bytes.empty()) {
    static constexpr char kDelimiters[] = {'\t', ';', ',', ' '};
    const auto b = static_cast<unsigned char>(bytes.front());
    forced.delimiter = kDelimiters[b % 4];
    forced.decimal_comma = (b & 4) != 0;
  }
  for (const io::LogParseOptions& options : {io::LogParseOptions{}, forced}) {
    auto table = io::parseLog(bytes, options);
    if (!table) {
      if (table.error().message.empty()) return "an error without a message";
      continue;
    }
    const io::LogTable& t = *table;
    if (t.columns.size() < 2) return "a table with fewer than 2 columns";
    if (t.rows() == 0) return "a table without rows";
    for (const auto& c : t.columns) {
      // One length per time base: the table's rows, or (TwinCAT Scope) its time column's.
      if (c.time_column && *c.time_column >= t.columns.size()) return "a time column out of range";
      const std::size_t n = c.time_column ? t.columns[*c.time_column].values.size() : t.rows();
      if (c.values.size() != n) return "a column of another length than its time base";
      if (c.values.empty()) return "an empty column";
      if (c.name.empty()) return "a column without a name";
    }
    if (t.first_data_line == 0 || t.last_data_line < t.first_data_line) {
      return "data lines out of order";
    }
    const storage::ChannelMap map = storage::guessChannelMap(t);
    auto m = storage::makeMeasurement(1, t, map, "fuzz.csv", bytes);
    if (!m) {
      if (m.error().message.empty()) return "a measurement error without a message";
      continue;
    }
    if (m->series.empty() || m->series[0].name != "t") return "a measurement without \"t\"";
    const auto& tv = m->series[0].values;
    for (const auto& s : m->series) {
      if (s.values.size() != tv.size() || tv.size() > t.rows()) {
        return "a series of another length than the time or longer than the table";
      }
    }
    for (std::size_t i = 1; i < tv.size(); ++i) {
      if (!(tv[i] > tv[i - 1])) return "time not strictly increasing in a measurement";
    }
    if (!(m->series[0].dt >= 0.0) || !std::isfinite(m->series[0].dt)) return "a bad dt";
  }
  return {};
}

}  // namespace flexteach::test
