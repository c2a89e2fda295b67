// flexteach-cli export: runs the pipeline and writes the taught data for a motion controller.
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/pipeline/export_run.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::cli {

namespace {
namespace ex = io::exporting;

struct ExportOptions {
  std::string project, format, out, signal = "u", unit = "rad";
  double counts_per_rev = 0.0, gear_ratio = 1.0, pulley_radius = 0.0;
  bool invert = false, relative = false, galil_keep_tm = false, cia_velocity_ff = false,
       cia_torque_ff = false;
  std::optional<double> cycle, segment_time, galil_tm;
  int cia_exponent = -3, galil_block = 128;
  double cia_velocity_scale = 1.0, cia_rated_torque = 0.0;
  std::string cia_cycles, galil_axis = "A", pmac_axis = "X", c_name = "flexteach_taught_data",
                          pmac_time_base = "ms";
  std::int64_t galil_max_increment = ex::kGalilMaxIncrement;
  int pmac_program = 1;
};

Result<ex::ExportParams> toParams(const ExportOptions& o) {
  ex::ExportParams p;
  auto f = ex::parseFormat(o.format);
  if (!f) return fail(f.error().withContext("--format"));
  auto s = ex::parseSignalKind(o.signal);
  if (!s) return fail(s.error().withContext("--signal"));
  auto u = ex::parseUnit(o.unit);
  if (!u) return fail(u.error().withContext("--unit"));
  p.format = *f;
  p.signal = *s;
  p.unit = *u;
  p.counts_per_rev = o.counts_per_rev;
  p.gear_ratio = o.gear_ratio;
  p.pulley_radius = o.pulley_radius;
  p.invert = o.invert;
  p.cycle = o.cycle;
  p.cia402.relative = o.relative;
  p.cia402.exponent = o.cia_exponent;
  p.cia402.velocity_feedforward = o.cia_velocity_ff;
  p.cia402.velocity_scale = o.cia_velocity_scale;
  p.cia402.torque_feedforward = o.cia_torque_ff;
  p.cia402.rated_torque = o.cia_rated_torque;
  std::stringstream list(o.cia_cycles);
  for (std::string c; std::getline(list, c, ',');) {
    try {
      p.cia402.allowed_cycles.push_back(std::stod(c));
    } catch (const std::exception&) {
      return fail(ErrorCode::kInvalidArgument,
                  "--cia-cycles must be a comma-separated list of seconds, got \"" + c + "\"");
    }
  }
  p.galil.tm_us = o.galil_tm;
  p.galil.set_tm = !o.galil_keep_tm;
  p.galil.block = o.galil_block;
  auto base = ex::parsePmacTimeBase(o.pmac_time_base);
  if (!base) return fail(base.error().withContext("--pmac-time-base"));
  p.pvt.pmac_time_base = *base;
  if (o.galil_axis.size() != 1 || o.pmac_axis.size() != 1) {
    return fail(ErrorCode::kInvalidArgument,
                "--galil-axis and --pmac-axis take one letter, got \"" + o.galil_axis +
                    "\" and \"" + o.pmac_axis + "\"");
  }
  p.galil.axis = o.galil_axis[0];
  p.galil.max_increment = o.galil_max_increment;
  if (o.segment_time) p.pvt.segment_time = *o.segment_time;
  p.pvt.pmac_program = o.pmac_program;
  p.pvt.pmac_axis = o.pmac_axis[0];
  p.c_name = o.c_name;
  if (auto v = p.validate(); !v) return fail(v.error());
  return p;
}

int runExport(const ExportOptions& o) {
  auto params = toParams(o);
  if (!params) return reportError(params.error());
  auto project = loadProjectOrReport(o.project);
  if (!project) return kExitBadInput;
  if (project->kind == io::ProjectKind::kMulti) return runMultiExport(*project, *params, o.out);
  Result<ex::ExportData> data = fail(ErrorCode::kInternal, "no run");
  if (project->kind == io::ProjectKind::kBelt) {
    auto run = pipeline::runBelt(*project);
    if (!run) return reportError(run.error());
    data = pipeline::beltExportData(*project, *run, params->signal);
  } else {
    auto run = pipeline::runArm(*project);
    if (!run) return reportError(run.error());
    data = pipeline::armExportData(*project, *run, params->signal);
  }
  if (!data) return reportError(data.error());
  auto summary = ex::exportToFile(*data, *params, o.out);
  if (!summary) return reportExportError(summary.error());
  nlohmann::json j = ex::summaryJson(*summary);
  j["signal"] = data->meta.signal_name;
  j["project"] = project->name;
  j["scaling"] = {{"unit", ex::unitName(params->unit)}, {"scale", params->scale()},
                  {"sign", params->invert ? -1 : 1},    {"counts_per_rev", params->counts_per_rev},
                  {"gear_ratio", params->gear_ratio},   {"pulley_radius", params->pulley_radius}};
  printJson(j);
  return kExitOk;
}
}  // namespace

void registerExport(CLI::App& app, Action& action) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Run the pipeline and export the taught data to a motion controller format. Scaling: "
      "value = sign × scale × angle [rad]; deg: 180/π; mm: 1000 × pulley radius [m]; counts: "
      "counts_per_rev × gear_ratio / 2π, rounded half away from zero with the remainder carried "
      "(increments add up exactly). Everything a controller would reject (INT32 overflow, Galil "
      "per-segment limit, CiA 402 cycle encoding) is checked before writing; files are written "
      "atomically. Prints {format, file, samples, cycle, final_count, peak_increment, scaling, "
      "warnings, …}. Exit 2 on bad input or a rejected export.");
  cmd->add_option("project", o->project, "project file (JSON)")->required();
  cmd->add_option("--format", o->format,
                  "csv | json | cia402 | galil | pvt (table) | pmac | linuxcnc | c | mat")
      ->required();
  cmd->add_option("--out", o->out,
                  "output file (written atomically); a multi-axis project writes csv/json as one "
                  "file with a column per axis, other formats as one file per axis "
                  "<stem>-<axis><ext>")
      ->required();
  cmd->add_option("--signal", o->signal, "u (taught data, default) | r (objective) | motor (arm)");
  cmd->add_option("--unit", o->unit, "rad (default) | deg | mm | counts");
  cmd->add_option("--counts-per-rev", o->counts_per_rev, "encoder counts per revolution (counts)");
  cmd->add_option("--gear-ratio", o->gear_ratio,
                  "encoder revolutions per revolution of the exported angle (default 1)");
  cmd->add_option("--pulley-radius", o->pulley_radius, "pulley radius [m] (unit mm)");
  cmd->add_flag("--invert", o->invert, "invert the sign (the drive counts the other way)");
  cmd->add_option("--cycle", o->cycle,
                  "controller cycle [s] (default T); resampled by the exact closed form where the "
                  "signal has one, else by linear interpolation (stated in the file)");
  cmd->add_flag("--relative", o->relative, "cia402: targets relative to the first sample");
  cmd->add_option("--cia-exponent", o->cia_exponent,
                  "cia402: 0x60C2:02, -12 … 0 (default -3: whole ms, what most drives accept)");
  cmd->add_option("--cia-cycles", o->cia_cycles,
                  "cia402: cycles [s] the drive family accepts, comma-separated");
  cmd->add_flag("--cia-velocity-ff", o->cia_velocity_ff,
                "cia402: add the velocity feed-forward column 0x60B1 (INTEGER32)");
  cmd->add_option("--cia-velocity-scale", o->cia_velocity_scale,
                  "cia402: drive velocity units per count/s for 0x60B1 (default 1)");
  cmd->add_flag("--cia-torque-ff", o->cia_torque_ff,
                "cia402: add the torque feed-forward column 0x60B2 (INTEGER16, ‰ of rated)");
  cmd->add_option("--cia-rated-torque", o->cia_rated_torque,
                  "cia402: rated torque 0x6076 [N·m] for 0x60B2 (required with --cia-torque-ff)");
  cmd->add_option("--galil-tm", o->galil_tm,
                  "galil: servo sample time TM [µs] the program runs at (required)");
  cmd->add_flag("--galil-keep-tm", o->galil_keep_tm,
                "galil: do not set TM; the program checks _TM and stops when it differs");
  cmd->add_option("--galil-block", o->galil_block,
                  "galil: segments sent after each wait for buffer space (1 … 255, default 128)");
  cmd->add_option("--galil-axis", o->galil_axis, "galil: axis A … H (default A)");
  cmd->add_option("--galil-max-increment", o->galil_max_increment,
                  "galil: largest |CD| increment per segment [counts] (default and max 32762)");
  cmd->add_option("--segment-time", o->segment_time, "pvt/pmac: segment time [s] (default 0.001)");
  cmd->add_option("--pmac-program", o->pmac_program, "pmac: program number (default 1)");
  cmd->add_option("--pmac-axis", o->pmac_axis, "pmac: axis letter (default X)");
  cmd->add_option("--pmac-time-base", o->pmac_time_base,
                  "pmac: PVT time steps: ms (PMAC, Turbo I42=1; default) | quarter-us (Turbo "
                  "I42=0)");
  cmd->add_option("--c-name", o->c_name, "c: array name (default flexteach_taught_data)");
  cmd->callback([o, &action] { action = [o] { return runExport(*o); }; });
}

}  // namespace flexteach::cli
