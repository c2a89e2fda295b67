#pragma once
// Identification of a belt project's drive model from a measured log (issue 10): maps the log's
// columns (the same mapping and units as `log import`, storage/measurement_import.hpp, plus the
// taught-data input), runs identification::identifyBelt (its header states the method and the
// accuracy) and builds the project with the identified model.
//
// The input u: a log column mapped to "input" (named u, taught…, input…, reference… or
// command…; any position unit), sampled with the log's period; without one, the project's own
// taught data (runBelt's compensated u, at the project's T), the log then starting with the move.

#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/identification/identify_belt.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/storage/measurement_import.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline {

struct IdentifyColumns {
  storage::ChannelMap channels{};               // time, motor, load (names or "#N", units)
  std::optional<storage::ChannelSpec> input{};  // taught data u; empty: the project's own
};

// storage::guessChannelMap on the columns other than the input; the input is a column named
// "u" or whose name contains "taught", "input", "reference" or "command" (case-insensitive).
IdentifyColumns guessIdentifyColumns(const io::LogTable& table);

// "time=COL,input=COL,motor=COL,load=COL" (any subset; COL a name or #N): the roles given
// replace the guess; motor/load/input not given are then not used. Errors (kInvalidArgument):
// an item without '=', an unknown role, a column not in the log.
Result<IdentifyColumns> parseIdentifyColumns(const io::LogTable& table, std::string_view text);

struct IdentifyModelOptions {
  std::vector<identification::BeltParam> free = identification::defaultFreeParams();
  std::vector<std::pair<identification::BeltParam, identification::ParamBounds>> bounds{};
  double max_offset_s = 0.02;                 // s
  const std::atomic<bool>* cancel = nullptr;  // kCancelled
};

struct ModelIdentification {
  io::Project project;     // as given
  io::Project identified;  // drive = the identified model, "<name> (identified)", notes: the log
  identification::IdentifyResult fit;
  std::string source;               // the log's file name
  bool input_from_project = false;  // u was the project's compensated taught data
  double T = 0.0;                   // s, period of u
  std::vector<Warning> warnings;    // the fit's and the mapping's
};

// Errors: a project that is not a belt project or invalid (kInvalidArgument), the mapping's
// (unknown column or unit, time not increasing), runBelt's, and every error of
// identification::identifyBelt (too short, no excitation, NaN, not identifiable, …).
Result<ModelIdentification> identifyModel(const io::Project& project, const io::LogTable& table,
                                          const IdentifyColumns& columns,
                                          const std::string& source_name,
                                          const IdentifyModelOptions& options = {});
// From a measurement of the experiment log (series t, motor_pos, load_pos in SI); the input is
// always the project's own taught data (a measurement stores no input).
Result<ModelIdentification> identifyModel(const io::Project& project,
                                          const storage::MeasurementRecord& measurement,
                                          const IdentifyModelOptions& options = {});

// The same with the run the measurement belongs to (its stored project is the start). Errors
// (kInvalidArgument): the measurement belongs to another run, the run has no project; the
// project's parse errors; those above.
Result<ModelIdentification> identifyModel(const storage::RunRecord& run,
                                          const storage::MeasurementRecord& measurement,
                                          const IdentifyModelOptions& options = {});

// {"source", "input": "log"|"project", "T", "parameters": [{"name", "unit", "project",
//  "identified", "std_error", "ci95": [lo, hi], "at_bound"}], "offset": {"s", "samples",
//  "initial_s", "std_error", "fitted"}, "channels": [{"channel", "rms", "samples"}],
//  "correlation": {"names", "matrix"}, "condition_number", "sigma", "residuals", "iterations",
//  "evaluations", "converged", "stop_reason", "drive": {Kp, Kv, J_M, J_L, K_L, D_L},
//  "warnings": [{"code", "message"}]}. SI units; no series (ModelIdentification::fit has them).
nlohmann::json toJson(const ModelIdentification& result);

}  // namespace flexteach::pipeline
