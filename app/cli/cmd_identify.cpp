// flexteach-cli identify: the belt model fitted to a measured log (issue 10).

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "flexteach/io/log_import.hpp"
#include "flexteach/pipeline/identify_model.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "log_access.hpp"

namespace flexteach::cli {

namespace {

struct IdentifyOptions {
  std::string project, log, map, free = "J_M,J_L,K_L,D_L", out, db;
  std::int64_t measurement = 0;  // > 0: fit a measurement of the experiment log
  double max_offset = 0.02;
  bool json = false;
};

// --measurement ID: the measurement (t, motor_pos, load_pos in SI, as `log import` stored it)
// and, without PROJECT.json, the project stored with its run. The input is the project's taught
// data (a measurement stores no input).
Result<pipeline::ModelIdentification> identifyStored(const IdentifyOptions& o,
                                                     const pipeline::IdentifyModelOptions& opt) {
  auto log = openExistingLog(o.db);
  if (!log) return fail(log.error());
  auto m = log->loadMeasurement(o.measurement);
  if (!m) return fail(m.error());
  if (!o.project.empty()) {
    auto project = io::loadProject(o.project);
    if (!project) return fail(project.error());
    if (project->kind == io::ProjectKind::kMulti) {
      return fail(ErrorCode::kUnsupported, "identify does not support multi-axis projects");
    }
    return pipeline::identifyModel(*project, *m, opt);
  }
  auto run = log->loadRun(m->run_id, false);
  if (!run) return fail(run.error());
  return pipeline::identifyModel(*run, *m, opt);
}

// A fit that failed (not identifiable, not converged) is exit 1; bad data or options exit 2.
int reportFitError(const Error& e) {
  if (e.code == ErrorCode::kInfeasible || e.code == ErrorCode::kNotConverged) {
    reportError(e);  // printed as every error; the exit code is this command's
    return kExitFailed;
  }
  return reportError(e);
}

void printTable(const pipeline::ModelIdentification& r) {
  const auto& f = r.fit;
  std::printf("Belt model identified from %s (input: %s)\n", r.source.c_str(),
              r.input_from_project ? "the project's taught data" : "the log's input column");
  // "±" is two bytes in UTF-8: one more column of width keeps the header aligned.
  std::printf("%-10s %14s %14s %15s  %s\n", "parameter", "project", "identified", "±95 %", "unit");
  for (const auto& p : f.identified) {
    std::printf("%-10s %14.6g %14.6g %14.3g  %s%s\n", std::string(beltParamName(p.param)).c_str(),
                p.initial, p.value, f.t_quantile * p.std_error,
                std::string(beltParamUnit(p.param)).c_str(), p.at_bound ? "  (at bound)" : "");
  }
  std::printf("%-10s %14.6g %14.6g %14.3g  %s\n", "offset", f.offset_initial_s, f.offset_s,
              f.t_quantile * f.offset_std_error, "s (log late by)");
  for (const auto& c : f.channels) {
    std::printf("RMS residual %s: %.4g rad (%td samples)\n", c.channel.c_str(), c.rms,
                c.residual.size());
  }
  std::printf("condition number %.3g, %d iterations, %d model evaluations, %s\n",
              f.condition_number, f.iterations, f.evaluations, f.stop_reason.c_str());
  for (const auto& w : r.warnings) std::printf("warning: %s\n", w.message.c_str());
}

// Writes --out and prints the table or the JSON.
int report(const IdentifyOptions& o, const pipeline::ModelIdentification& r) {
  if (!o.out.empty()) {
    if (auto s = io::saveProject(r.identified, o.out); !s) return reportError(s.error());
  }
  if (o.json) {
    auto j = pipeline::toJson(r);
    if (!o.out.empty()) j["out"] = o.out;
    printJson(j);
  } else {
    printTable(r);
    if (!o.out.empty()) std::printf("identified project written to %s\n", o.out.c_str());
  }
  return kExitOk;
}

}  // namespace

void registerIdentify(CLI::App& app, Action& action) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Fit the belt model (J_M, J_L, K_L, D_L; optionally Kp, Kv) to a measured log of the "
      "motor and/or load position by nonlinear least squares, with the log's time offset, 95 % "
      "intervals and identifiability checks. Columns headed time, input (u, taught…), motor and "
      "load are recognised, units in brackets (\"time [ms]\", \"motor [deg]\"). Without an input "
      "column the input is the project's own taught data (its compensated u), the log starting "
      "with the move. Prints a table, or JSON with --json (SI units). Exit 0 ok, 1 fit failed "
      "(not identifiable, not converged), 2 bad input.");
  cmd->add_option("project", o->project,
                  "belt project file (JSON); with --measurement optional (default: the project "
                  "stored with the measurement's run)");
  cmd->add_option("log", o->log, "measured log (CSV, TwinCAT Scope CSV); not with --measurement");
  cmd->add_option("--measurement", o->measurement,
                  "fit this measurement of the experiment log (`log import`) instead of a file")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--db", o->db, "experiment log for --measurement (default: the user's)");
  cmd->add_option("--map", o->map,
                  "time=COL,input=COL,motor=COL,load=COL (name or #number; default: guessed)");
  cmd->add_option("--free", o->free, "free parameters: J_M,J_L,K_L,D_L[,Kp,Kv]");
  cmd->add_option("--max-offset", o->max_offset, "s, bound of the offset search")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--out", o->out, "write the project with the identified model here");
  cmd->callback([o, &action] {
    action = [o]() -> int {
      pipeline::IdentifyModelOptions opt;
      auto free = identification::parseBeltParamList(o->free);
      if (!free) return reportError(free.error().withContext("--free"));
      opt.free = *free;
      opt.max_offset_s = o->max_offset;
      if (o->measurement > 0 || !o->db.empty()) {
        if (o->measurement <= 0 || !o->log.empty() || !o->map.empty()) {
          return reportError(Error{ErrorCode::kInvalidArgument,
                                   "--measurement ID (with --db FILE) replaces LOG.csv and --map: "
                                   "give either a log file or a stored measurement"});
        }
        auto r = identifyStored(*o, opt);
        if (!r) {
          return r.error().code == ErrorCode::kIo ? (reportError(r.error()), kExitBadInput)
                                                  : reportFitError(r.error());
        }
        return report(*o, *r);
      }
      if (o->project.empty() || o->log.empty()) {
        return reportError(Error{ErrorCode::kInvalidArgument,
                                 "identify needs PROJECT.json and LOG.csv, or --measurement ID"});
      }
      auto project = loadProjectOrReport(o->project);
      if (!project) return kExitBadInput;
      if (project->kind == io::ProjectKind::kMulti) return multiUnsupported("identify");
      auto table = io::readLog(o->log);
      if (!table) {  // a log that cannot be read is bad input, like the project file
        const int code = reportError(table.error());
        return table.error().code == ErrorCode::kIo ? kExitBadInput : code;
      }
      auto columns = o->map.empty()
                         ? Result<pipeline::IdentifyColumns>(pipeline::guessIdentifyColumns(*table))
                         : pipeline::parseIdentifyColumns(*table, o->map);
      if (!columns) return reportError(columns.error());
      const std::string name = std::filesystem::path(o->log).filename().string();
      auto r = pipeline::identifyModel(*project, *table, *columns, name, opt);
      if (!r) return reportFitError(r.error());
      return report(*o, *r);
    };
  });
}

}  // namespace flexteach::cli
