// flexteach-cli excite: the excitation signal that measures a belt axis (issue 24), designed
// within the motor limits, reported, exported, stored in the experiment log.
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/storage/experiment_log.hpp"

namespace flexteach::cli {

namespace {
namespace ex = io::exporting;

struct ExciteOptions {
  std::string project, kind, band, export_format, out, csv, unit = "rad";
  std::optional<double> duration, amplitude;
  std::optional<int> periods;
  double counts_per_rev = 0.0;
  int cia_exponent = -3;           // --export cia402: 0x60C2:02
  std::optional<double> galil_tm;  // --export galil: TM [µs]
  StudyStore store;
};

// chirp | chirp-log | prbs | multisine, or the project file's names (chirp_linear, …).
Result<excitation::SignalKind> parseKind(std::string text) {
  if (text == "chirp") text = "chirp_linear";
  if (text == "chirp-log") text = "chirp_log";
  auto k = excitation::parseSignalKind(text);
  if (!k) {
    return fail(ErrorCode::kInvalidArgument,
                "--kind must be chirp, chirp-log, prbs or multisine, got \"" + text + "\"");
  }
  return *k;
}

Result<excitation::Band> parseBand(const std::string& text) {
  const auto comma = text.find(',');
  const auto bad = [&] {
    return fail(ErrorCode::kInvalidArgument,
                "--band must be F_LOW,F_HIGH in Hz (e.g. 5,150), got \"" + text + "\"");
  };
  if (comma == std::string::npos) return bad();
  try {
    std::size_t a = 0, b = 0;
    const std::string lo = text.substr(0, comma), hi = text.substr(comma + 1);
    excitation::Band band{std::stod(lo, &a), std::stod(hi, &b)};
    if (a != lo.size() || b != hi.size()) return bad();
    return band;
  } catch (const std::exception&) {
    return bad();
  }
}

Result<pipeline::ExcitationOptions> toOptions(const ExciteOptions& o) {
  pipeline::ExcitationOptions opt;
  if (!o.kind.empty()) {
    auto k = parseKind(o.kind);
    if (!k) return fail(k.error());
    opt.kind = *k;
  }
  if (!o.band.empty()) {
    auto b = parseBand(o.band);
    if (!b) return fail(b.error());
    opt.band = *b;
  }
  opt.duration_s = o.duration;
  opt.periods = o.periods;
  opt.amplitude = o.amplitude;
  return opt;
}

// --export FORMAT --out FILE: the taught data u in any exporter format.
int writeExport(const ExciteOptions& o, const pipeline::ExcitationRun& run,
                nlohmann::json& report) {
  ex::ExportParams p;
  auto f = ex::parseFormat(o.export_format);
  if (!f) return reportError(f.error().withContext("--export"));
  auto u = ex::parseUnit(o.unit);
  if (!u) return reportError(u.error().withContext("--unit"));
  p.format = *f;
  p.unit = *u;
  p.counts_per_rev = o.counts_per_rev;
  p.cia402.exponent = o.cia_exponent;
  p.galil.tm_us = o.galil_tm;
  if (auto v = p.validate(); !v) return reportError(v.error());
  auto data = pipeline::excitationExportData(run, ex::SignalKind::kTaught);
  if (!data) return reportError(data.error());
  auto summary = ex::exportToFile(*data, p, o.out);
  if (!summary) return reportExportError(summary.error());
  report["export"] = ex::summaryJson(*summary);
  return kExitOk;
}

int writeCsv(const ExciteOptions& o, const pipeline::ExcitationRun& run, nlohmann::json& report) {
  const Eigen::Index n = run.u.size();
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1) * run.T);
  const Eigen::VectorXd e = run.u - run.base;
  auto w = io::writeCsv(o.csv, {{"t", &t},
                                {"u", &run.u},
                                {"excitation", &e},
                                {"sim_motor_pos", &run.motor_pos},
                                {"sim_load_pos", &run.load_pos}});
  if (!w) return reportError(w.error());
  report["csv"] = o.csv;
  return kExitOk;
}

int runExcite(const ExciteOptions& o) {
  if (o.export_format.empty() != o.out.empty()) {
    return reportError(Error{ErrorCode::kInvalidArgument,
                             "--export FORMAT and --out FILE go together: give both or neither"});
  }
  auto opt = toOptions(o);
  if (!opt) return reportError(opt.error());
  auto project = loadProjectOrReport(o.project);
  if (!project) return kExitBadInput;
  if (project->kind == io::ProjectKind::kMulti) return multiUnsupported("excite");
  auto run = pipeline::runExcitation(*project, *opt);
  if (!run) return reportError(run.error());
  nlohmann::json report = pipeline::toJson(*run);
  if (!o.export_format.empty()) {
    if (int rc = writeExport(o, *run, report); rc != kExitOk) return rc;
  }
  if (!o.csv.empty()) {
    if (int rc = writeCsv(o, *run, report); rc != kExitOk) return rc;
  }
  if (int rc = o.store.store(pipeline::excitationRunRecord(*project, *run), report);
      rc != kExitOk) {
    return rc;
  }
  printJson(report);
  return kExitOk;
}
}  // namespace

void registerExcite(CLI::App& app, Action& action) {
  auto o = std::make_shared<ExciteOptions>();
  CLI::App* cmd = app.add_subcommand(
      "excite",
      "Design the excitation that measures a belt axis's frequency response: the project's "
      "`excitation` section (defaults: a Schroeder multisine over the band around the belt "
      "mode, as large as motion.motor_limits allow) with these overrides, checked on the "
      "simulated model. Prints {kind, band, samples, duration_s, amplitude, crest_factor, "
      "peaks: {…: {peak, limit, ratio}}, binding_limit, warnings, …} (SI units, Hz). --save "
      "stores it as a run of kind excitation (import the measurement onto it with `log import`, "
      "then `frf --measurement ID`). Exit 0 ok, 1 failed, 2 bad input or no amplitude fits.");
  cmd->add_option("project", o->project, "belt project file (JSON)")->required();
  cmd->add_option("--kind", o->kind, "chirp | chirp-log | prbs | multisine");
  cmd->add_option("--band", o->band, "F_LOW,F_HIGH in Hz (default: the section's or the model's)");
  cmd->add_option("--duration", o->duration,
                  "s: the chirp's length; periodic kinds: periods = ceil(duration/period)");
  cmd->add_option("--periods", o->periods, "periods of a multisine or PRBS");
  cmd->add_option("--amplitude", o->amplitude,
                  "rad: peak of e (multisine), sine amplitude (chirps), ±A (PRBS); 0: the largest "
                  "within the limits");
  cmd->add_option("--export", o->export_format,
                  "write u in this format: csv | json | cia402 | galil | pvt | pmac | linuxcnc | "
                  "c | mat (with --out)");
  cmd->add_option("--out", o->out, "file of --export (written atomically)");
  cmd->add_option("--unit", o->unit, "--export unit: rad (default) | deg | mm | counts");
  cmd->add_option("--counts-per-rev", o->counts_per_rev, "--export: encoder counts per rev");
  cmd->add_option("--cia-exponent", o->cia_exponent, "--export cia402: 0x60C2:02 (default -3)");
  cmd->add_option("--galil-tm", o->galil_tm, "--export galil: servo sample time TM [µs]");
  cmd->add_option("--csv", o->csv, "write t, u, excitation, sim_motor_pos, sim_load_pos here");
  o->store.addOptions(cmd);
  cmd->callback([o, &action] { action = [o] { return runExcite(*o); }; });
}

}  // namespace flexteach::cli
