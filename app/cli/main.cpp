// flexteach-cli: the headless front end of FlexTeach (same core as the GUI), for scripts and CI.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/common/process_tuning.hpp"
#include "flexteach/common/version.hpp"

namespace flexteach::cli {

std::optional<io::Project> loadProjectOrReport(const std::string& path) {
  auto p = io::loadProject(path);
  if (!p) {
    std::cerr << "flexteach-cli: " << p.error().message << "\n";
    return std::nullopt;
  }
  return *p;
}

int reportError(const Error& error) {
  std::cerr << "flexteach-cli: " << error.message << "\n";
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
  const std::string field = io::mostUnusualField(project);
  const std::string path = field.substr(0, field.find(' '));
  if (field.empty() || error.message.find(path) != std::string::npos) return reportError(error);
  return reportError(
      Error{error.code, error.message + " (the project's most unusual value: " + field + ")"});
}

int printReport(const nlohmann::json& j, const io::Project& project) {
  const std::string bad = firstNonFinite(j);
  if (bad.empty()) {
    printJson(j);
    return kExitOk;
  }
  const std::string field = io::mostUnusualField(project);
  return reportError(Error{ErrorCode::kInvalidArgument,
                           "the result " + bad +
                               " is not finite (NaN or inf): the project's values are beyond what "
                               "the models handle" +
                               (field.empty() ? std::string() : "; the most unusual is " + field)});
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
