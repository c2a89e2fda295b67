// Multi-axis projects (kind "multi") in `flexteach-cli belt` and `flexteach-cli export`.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flexteach/io/csv_writer.hpp"
#include "flexteach/io/export/exporter.hpp"
#include "flexteach/pipeline/arm_report.hpp"
#include "flexteach/pipeline/export_multi.hpp"
#include "flexteach/pipeline/reports.hpp"
#include "flexteach/pipeline/run_multi.hpp"

namespace flexteach::cli {

namespace {

std::string num(double v, const char* fmt = "%.6g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

void printTable(const pipeline::MultiRun& run) {
  std::cout << "multi-axis project: " << run.name << "\n";
  std::cout << "common move time T_move: " << num(run.move_time) << " s (set by axis "
            << run.axes[run.slowest_axis].name << ")";
  if (run.motion_start > 0) std::cout << ", motions start at " << num(run.motion_start) << " s";
  std::cout << "\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-14s %-5s %12s %8s %12s %14s %12s %12s\n", "axis", "kind",
                "min time [s]", "stretch", "v_max", "residual", "torque [N·m]", "settle [s]");
  std::cout << line;
  for (const auto& a : run.axes) {
    const bool belt = a.kind == io::AxisKind::kBelt;
    const std::string v =
        belt ? num(a.sync.v_max) + " rad/s" : num(a.project.arm.tip_motion.v_max) + " m/s";
    std::snprintf(line, sizeof line, "%-14s %-5s %12s %8s %12s %14s %12s %12s\n", a.name.c_str(),
                  belt ? "belt" : "arm", num(a.sync.min_duration).c_str(),
                  num(a.sync.stretch_factor, "%.4f").c_str(), v.c_str(),
                  (num(a.residual_vibration) + (belt ? " rad" : " rel")).c_str(),
                  belt ? num(a.peak_torque).c_str() : "-",
                  a.settling_time ? num(*a.settling_time).c_str() : "-");
    std::cout << line;
  }
  for (const auto& a : run.axes) {
    if (!a.inertia) continue;
    const auto& s = *a.inertia;
    const auto& w = s.worstSample();
    std::cout << "\n"
              << a.name << ": load inertia J_L " << num(s.J_L_min) << " … " << num(s.J_L_max)
              << " kg·m² over the travel [" << num(s.position_low) << ", " << num(s.position_high)
              << "] rad (" << s.samples.size() << " plants, designed for J_L " << num(s.nominal_J_L)
              << ")\n";
    std::cout << "  worst residual " << num(w.residual_vibration) << " rad at J_L " << num(w.J_L)
              << " kg·m² (position " << num(w.position) << " rad); uncompensated there "
              << num(w.residual_vibration_uncompensated) << " rad; "
              << (s.all_within ? "every J_L within the threshold" : "THRESHOLD EXCEEDED")
              << " at γ " << num(s.gamma) << " rad/s\n";
    if (s.safe_gamma) {
      std::cout << "  safe γ for every J_L: " << num(*s.safe_gamma) << " rad/s"
                << (s.safe_gamma_at_scan_edge ? " (top of the scan range)" : "") << "\n";
    } else {
      std::cout << "  safe γ: none (" << s.safe_gamma_reason << ")\n";
    }
  }
  if (!run.warnings.empty()) {
    std::cout << "\nwarnings:\n";
    for (const auto& w : run.warnings) std::cout << "  " << w.code << ": " << w.message << "\n";
  }
}

}  // namespace

void addMultiOptions(CLI::App* cmd, MultiCliOptions& o) {
  cmd->add_flag("--table", o.table, "multi-axis projects: print a text table instead of JSON");
  cmd->add_flag("--no-inertia", o.no_inertia,
                "multi-axis projects: skip the load_inertia_table worst-case study");
  cmd->add_flag("--no-safe-gamma", o.no_safe_gamma,
                "multi-axis projects: skip the search of the γ that is safe for every J_L");
  cmd->add_option("--threshold-ratio", o.threshold_ratio,
                  "multi-axis projects: a J_L passes when its residual <= ratio × the "
                  "uncompensated residual on the same plant (default 0.05)");
}

int multiUnsupported(std::string_view command) {
  return reportError(Error{ErrorCode::kInvalidArgument,
                           std::string(command) +
                               " does not support multi-axis projects (kind \"multi\"); run them "
                               "with `flexteach-cli belt` and `flexteach-cli export`"});
}

int runMultiBelt(const io::Project& project, const MultiCliOptions& o) {
  pipeline::MultiRunOptions ro;
  if (!o.method.empty()) {
    auto m = compensation::parseMethod(o.method);
    if (!m) return reportError(m.error());
    ro.method = *m;
  }
  ro.inertia_study = !o.no_inertia;
  ro.safe_gamma = !o.no_safe_gamma;
  ro.threshold_ratio = o.threshold_ratio;
  auto run = pipeline::runMulti(project, ro);
  if (!run) return reportRunError(run.error(), project);
  if (!o.csv.empty()) {
    auto table = pipeline::multiTable(*run, io::exporting::SignalKind::kTaught);
    if (!table) return reportError(table.error());
    std::vector<io::CsvColumn> csv{{"t", &table->t}};
    for (std::size_t i = 0; i < table->names.size(); ++i) {
      csv.push_back({table->names[i] + "_u", &table->columns[i]});
    }
    if (auto w = io::writeCsv(o.csv, csv); !w) return reportError(w.error());
  }
  if (o.table) {
    printTable(*run);
    return kExitOk;
  }
  nlohmann::json j = pipeline::toJson(*run);
  for (std::size_t i = 0; i < run->axes.size(); ++i) {
    const auto& a = run->axes[i];
    j["axes"][i]["report"] = a.belt ? pipeline::beltReport(*a.belt) : pipeline::armReport(*a.arm);
  }
  return printReport(j, project);
}

int runMultiExport(const io::Project& project, const io::exporting::ExportParams& params,
                   const std::string& out) {
  pipeline::MultiRunOptions ro;
  ro.inertia_study = false;  // not needed for the taught data
  auto run = pipeline::runMulti(project, ro);
  if (!run) return reportError(run.error());
  auto r = pipeline::exportMulti(project, *run, params, out);
  if (!r) return reportError(r.error().withContext("export rejected"));
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : r->files) {
    nlohmann::json s = io::exporting::summaryJson(f.summary);
    s["axis"] = f.axis.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.axis);
    files.push_back(std::move(s));
  }
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : r->warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  printJson({{"project", project.name},
             {"signal", io::exporting::signalKindName(params.signal)},
             {"move_time_s", run->move_time},
             {"files", files},
             {"warnings", warnings}});
  return kExitOk;
}

}  // namespace flexteach::cli
