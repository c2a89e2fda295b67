// flexteach-cli: the headless front end of FlexTeach (same core as the GUI), for scripts and CI.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/common/process_tuning.hpp"
#include "flexteach/common/version.hpp"

namespace flexteach::cli {

namespace {
bool error_as_json = false;  // --error-json

// One error on stderr: "flexteach-cli: <message>" (with " (field: <path>)" when the message does
// not spell the field's path, and " (hint: …)" when given), or with --error-json one JSON object
// {"error": {"code", "message", "field" (when the error is about one), "hint" (when given)}}.
void printError(const Error& error, const std::string& hint = {}) {
  if (!error_as_json) {
    std::cerr << "flexteach-cli: " << error.message;
    // A message that names the field otherwise ("axes[1] (wrist): motion.T …") gets its path.
    if (!error.field.empty() && error.message.find(error.field) == std::string::npos) {
      std::cerr << " (field: " << error.field << ")";
    }
    if (!hint.empty()) std::cerr << " (hint: " << hint << ")";
    std::cerr << "\n";
    return;
  }
  nlohmann::json e = {{"code", std::string(errorCodeName(error.code))}, {"message", error.message}};
  if (!error.field.empty()) e["field"] = error.field;
  if (!hint.empty()) e["hint"] = hint;
  // A message may quote bytes of a file that are not UTF-8: replaced, never a throw.
  std::cerr << nlohmann::json{{"error", e}}.dump(-1, ' ', false,
                                                 nlohmann::json::error_handler_t::replace)
            << "\n";
}

int exitCodeOf(const Error& error) {
  switch (error.code) {
    case ErrorCode::kInvalidArgument:
    case ErrorCode::kParse:
    case ErrorCode::kVersion:
    case ErrorCode::kInfeasible:
    case ErrorCode::kUnstable:
      return kExitBadInput;
    default:
      return kExitFailed;
  }
}

// The hint for a failed run: the project's most unusual value, unless the error is about that
// field or its message names it already. A check of one field can fail because of another
// (motion.T "must be shorter than the move" when motion.distance is 1e-300): the hint points
// there, as a guess.
std::string unusualValueHint(const Error& error, const io::Project& project) {
  if (error.field == "kind") return {};  // the wrong kind of project: no value is to blame
  const std::string field = io::mostUnusualField(project);
  const std::string path = field.substr(0, field.find(' '));
  if (field.empty() || path == error.field || error.message.find(path) != std::string::npos) {
    return {};
  }
  return "the project's most unusual value is " + field;
}
}  // namespace

std::optional<io::Project> loadProjectOrReport(const std::string& path) {
  auto p = io::loadProject(path);
  if (!p) {
    printError(p.error());
    return std::nullopt;
  }
  return *p;
}

int reportError(const Error& error) {
  printError(error);
  return exitCodeOf(error);
}

int reportExportError(const Error& error) {
  return reportError(error.withContext(
      error.code == ErrorCode::kIo ? "export failed" : "export rejected, nothing written"));
}

void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

std::string firstNonFinite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? "" : path;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      auto p = firstNonFinite(*it, path.empty() ? it.key() : path + "." + it.key());
      if (!p.empty()) return p;
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      auto p = firstNonFinite(j[i], path + "[" + std::to_string(i) + "]");
      if (!p.empty()) return p;
    }
  }
  return {};
}

int reportRunError(const Error& error, const io::Project& project) {
  // The error's field is reported as it is; the heuristic is only a hint next to it.
  printError(error, unusualValueHint(error, project));
  return exitCodeOf(error);
}

int printReport(const nlohmann::json& j, const io::Project& project) {
  const std::string bad = firstNonFinite(j);
  if (bad.empty()) {
    printJson(j);
    return kExitOk;
  }
  const Error error{ErrorCode::kInvalidArgument,
                    "the result " + bad +
                        " is not finite (NaN or inf): the project's values are beyond what the "
                        "models handle"};
  printError(error, unusualValueHint(error, project));
  return exitCodeOf(error);
}

}  // namespace flexteach::cli

int main(int argc, char** argv) {
  flexteach::restartWithHugePages(argv);  // 2 MiB pages for the series (process_tuning.hpp)
  flexteach::tuneHeapForLargeSeries();    // keep freed series warm (process_tuning.hpp)
  using namespace flexteach::cli;
  CLI::App app{
      "flexteach-cli: plan minimum-time moves, compute the feed-forward taught data of belt "
      "drives and flexible arms, and simulate them. Reports are JSON on stdout (SI units); "
      "series are written as CSV with --csv. Exit status: 0 ok, 1 failed, 2 bad input."};
  app.set_version_flag("--version", std::string("flexteach-cli ") + flexteach::kVersionString);
  app.require_subcommand(1);
  app.add_flag("--error-json", error_as_json,
               "report an error on stderr as one JSON object {\"error\": {\"code\", \"message\", "
               "\"field\" (the JSON path of the project field it is about, when it is about "
               "one), \"hint\"}} instead of text; give it before the command");
  Action action;
  registerPlan(app, action);
  registerBelt(app, action);
  registerArm(app, action);
  registerIlt(app, action);
  registerExport(app, action);
  registerLog(app, action);
  registerCompareShapers(app, action);
  registerCompareProfiles(app, action);
  registerTune(app, action);
  registerRobustness(app, action);
  registerIdentify(app, action);
  registerExcite(app, action);
  registerFrf(app, action);
  registerFitFrf(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return action ? action() : kExitBadInput;
}
