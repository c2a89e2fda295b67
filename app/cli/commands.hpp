#pragma once
// Subcommands of flexteach-cli. Each registers itself on the CLI11 app and runs when selected.
// Exit codes: 0 success, 1 computation failed, 2 bad input (project file or options).

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "flexteach/common/error.hpp"
#include "flexteach/io/export/export_params.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

// The action to run after parsing; set by the selected subcommand.
using Action = std::function<int()>;

void registerPlan(CLI::App& app, Action& action);
void registerBelt(CLI::App& app, Action& action);
void registerArm(CLI::App& app, Action& action);              // cmd_arm.cpp
void registerIlt(CLI::App& app, Action& action);              // cmd_ilt.cpp
void registerExport(CLI::App& app, Action& action);           // cmd_export.cpp
void registerLog(CLI::App& app, Action& action);              // cmd_log.cpp (experiment log)
void registerCompareShapers(CLI::App& app, Action& action);   // cmd_shapers.cpp
void registerCompareProfiles(CLI::App& app, Action& action);  // cmd_profiles.cpp
void registerTune(CLI::App& app, Action& action);             // cmd_tune.cpp
void registerRobustness(CLI::App& app, Action& action);       // cmd_tune.cpp
void registerIdentify(CLI::App& app, Action& action);         // cmd_identify.cpp
void registerExcite(CLI::App& app, Action& action);           // cmd_excite.cpp
void registerFrf(CLI::App& app, Action& action);              // cmd_frf.cpp
void registerFitFrf(CLI::App& app, Action& action);           // cmd_fit_frf.cpp

// --save / --db FILE of the studies (tune, robustness, compare-shapers): store the study in the
// experiment log and add {"log": {"id", "db"}} to the report (cmd_tune.cpp).
struct StudyStore {
  bool save = false;
  std::string db;
  void addOptions(CLI::App* cmd);
  [[nodiscard]] int store(const storage::RunRecord& record, nlohmann::json& report) const;
};

// Multi-axis projects (cmd_multi.cpp): `belt` and `export` run them; every other command
// reports that it does not support them (exit 2).
struct MultiCliOptions {
  std::string csv;             // --csv: the taught data of every axis on the common time line
  std::string method;          // --compensation, for every belt axis
  bool table = false;          // --table: a text table instead of the JSON report
  bool no_inertia = false;     // --no-inertia: skip the load-inertia study
  bool no_safe_gamma = false;  // --no-safe-gamma: skip the safe-γ search
  double threshold_ratio = 0.05;
};
void addMultiOptions(CLI::App* cmd, MultiCliOptions& options);
int runMultiBelt(const io::Project& project, const MultiCliOptions& options);
int runMultiExport(const io::Project& project, const io::exporting::ExportParams& params,
                   const std::string& out);
int multiUnsupported(std::string_view command);

// Loads a project; on error reports it like reportError and returns nullopt.
std::optional<io::Project> loadProjectOrReport(const std::string& path);
// Prints an error to stderr — "flexteach-cli: <message>", or with --error-json one JSON object
// {"error": {"code", "message", "field"}} ("field": Error::field, only when the error is about
// one) — and returns the exit code that fits its kind.
int reportError(const Error& error);
// reportError for a failed export: "export rejected, nothing written: …" when the data or the
// parameters were refused, "export failed: …" when the file could not be written (kIo; the
// message says whether an existing file is unchanged).
int reportExportError(const Error& error);
// Prints JSON to stdout with full double precision.
void printJson(const nlohmann::json& j);
// The path of the first non-finite number in `j` ("axes[1].report.peak_torque"), or "".
std::string firstNonFinite(const nlohmann::json& j, const std::string& path = "");
// Prints the report of a run of `project` with printJson and returns kExitOk; when the report
// holds a non-finite number (NaN or inf, which JSON cannot carry: nlohmann would write null) it
// prints nothing and reports an error naming the report's key, with the project's most unusual
// field (io::mostUnusualField) as a hint, exit 2: absurd but finite inputs must not end in a
// silent null.
int printReport(const nlohmann::json& j, const io::Project& project);
// reportError for a failed run of `project`, its Error::field reported as it is. When neither
// the field nor the message is the project's most unusual field (io::mostUnusualField) — a
// numerical failure, e.g. "belt model poles: coefficient of s^0 … inf" for drive.Kp = 1e308, or
// a check of one field failing because of another — that field is added as a hint, "(hint: the
// project's most unusual value is drive.Kp = 1e+308 …)": a guess, worded as one.
int reportRunError(const Error& error, const io::Project& project);

}  // namespace flexteach::cli
