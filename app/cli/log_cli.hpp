#pragma once
// Internal to `flexteach-cli log …` (cmd_log.cpp, cmd_log_import.cpp): the options of the log
// subcommands, and opening the log they name.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "flexteach/analysis/measurement_compare.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::cli {

struct LogOptions {
  std::string db;
  std::string project, file, name, notes, csv, series, map, scale;
  std::vector<std::string> tags;
  std::int64_t id = 0, limit = 0, measurement = 0;
  double max_offset = analysis::CompareParams{}.max_offset_s;
  std::size_t max_bytes = io::LogParseOptions{}.max_file_bytes;
  std::size_t max_rows = io::LogParseOptions{}.max_rows;
  std::string text, tag, kind, from, to;
  bool trash = false, preview = false, json = true, resample = false;
};

// The log at --db (empty: the default path). Only a command that creates logs (`log add`)
// passes create = true: it may start a new log in a missing or empty (0-byte) file; every
// other command needs an existing log (log_access.hpp, openLogAt).
Result<storage::ExperimentLog> openLog(const LogOptions& o, bool create = false);

// `log import` (cmd_log_import.cpp).
void registerLogImport(CLI::App* log, Action& action, const std::shared_ptr<LogOptions>& o);

}  // namespace flexteach::cli
