// flexteach-cli fit-frf: the belt model fitted to the frequency response of a measured
// excitation run (pipeline/fit_frf_measurement.hpp).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "flexteach/pipeline/fit_frf_measurement.hpp"
#include "log_access.hpp"

namespace flexteach::cli {

namespace {

struct FitFrfOptions {
  std::int64_t measurement = 0;
  std::string db, free = "J_M,J_L,K_L,D_L", channels, model = "sampled", method = "auto", out;
  double f_min = 0.0, f_max = 0.0;
  bool no_delay = false, compare = false, json = false;
};

Result<std::vector<identification::FrfChannel>> parseChannels(const std::string& text) {
  std::vector<identification::FrfChannel> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "motor") {
      out.push_back(identification::FrfChannel::kMotor);
    } else if (item == "load") {
      out.push_back(identification::FrfChannel::kLoad);
    } else if (item == "ratio") {
      out.push_back(identification::FrfChannel::kRatio);
    } else {
      return fail(ErrorCode::kInvalidArgument,
                  "unknown channel '" + item + "' (allowed: motor, load, ratio)");
    }
  }
  return out;
}

Result<pipeline::FitFrfMeasurementParams> makeParams(const FitFrfOptions& o) {
  pipeline::FitFrfMeasurementParams p;
  auto method = pipeline::parseFrfMethod(o.method);
  if (!method) return fail(method.error().withContext("--method"));
  p.frf.method = *method;
  auto free = identification::parseBeltParamList(o.free);
  if (!free) return fail(free.error().withContext("--free"));
  p.fit.free = *free;
  if (!o.channels.empty()) {
    auto c = parseChannels(o.channels);
    if (!c) return fail(c.error().withContext("--channels"));
    p.fit.channels = *c;
  }
  if (o.model == "continuous") {
    p.fit.model = identification::FrfModel::kContinuous;
  } else if (o.model != "sampled") {
    return fail(ErrorCode::kInvalidArgument,
                "--model must be sampled or continuous, got '" + o.model + "'");
  }
  p.fit.fit_delay = !o.no_delay;
  p.fit.f_min_hz = o.f_min;
  if (o.f_max > 0.0) p.fit.f_max_hz = o.f_max;
  p.compare_time_domain = o.compare;
  if (auto v = p.validate(); !v) return fail(v.error());
  return p;
}

Result<pipeline::FitFrfMeasurement> fit(const FitFrfOptions& o,
                                        const pipeline::FitFrfMeasurementParams& params) {
  auto r = loadMeasuredRun(o.db, o.measurement);
  if (!r) return fail(r.error());
  return pipeline::fitFrfOfMeasurement(r->run, r->measurement, params);
}

void printTable(const pipeline::FitFrfMeasurement& r) {
  std::printf("FRF fit of measurement %lld (run %lld), %s, %lld lines\n",
              static_cast<long long>(r.frf.measurement_id), static_cast<long long>(r.frf.run_id),
              std::string(pipeline::frfMethodName(r.frf.method)).c_str(),
              static_cast<long long>(r.frf.frf.f_hz.size()));
  std::printf("%-4s %-12s %14s %14s %14s %14s\n", "", "unit", "initial", "fitted", "ci95 low",
              "ci95 high");
  for (const auto& p : r.fit.identified) {
    std::printf("%-4s %-12s %14.6g %14.6g %14.6g %14.6g\n",
                std::string(identification::beltParamName(p.param)).c_str(),
                std::string(identification::beltParamUnit(p.param)).c_str(), p.initial, p.value,
                p.ci_low, p.ci_high);
  }
  const auto& f = r.fit;
  std::printf("resonance      %.6g Hz [%.6g, %.6g], zeta %.4g\n", f.resonance_hz.value,
              f.resonance_hz.ci_low, f.resonance_hz.ci_high, f.resonance_zeta.value);
  std::printf("anti-resonance %.6g Hz [%.6g, %.6g], zeta %.4g\n", f.antiresonance_hz.value,
              f.antiresonance_hz.ci_low, f.antiresonance_hz.ci_high, f.antiresonance_zeta.value);
  std::printf("delay          %.6g s\n", f.delay_s);
  if (r.comparison) std::printf("\n%s", pipeline::formatComparison(*r.comparison).c_str());
  for (const auto& w : r.warnings)
    std::printf("warning %s: %s\n", w.code.c_str(), w.message.c_str());
}

int runFitFrf(const FitFrfOptions& o) {
  auto params = makeParams(o);
  if (!params) return reportError(params.error());
  auto r = fit(o, *params);
  if (!r) {  // a log that cannot be opened is bad input, like a project file
    const int code = reportError(r.error());
    return r.error().code == ErrorCode::kIo ? kExitBadInput : code;
  }
  if (!o.out.empty()) {
    if (auto s = io::saveProject(r->fitted, o.out); !s) return reportError(s.error());
  }
  if (o.json) {
    nlohmann::json j = pipeline::toJson(*r);
    if (!o.out.empty()) j["out"] = o.out;
    printJson(j);
  } else {
    printTable(*r);
    if (!o.out.empty()) std::printf("fitted project written to %s\n", o.out.c_str());
  }
  return kExitOk;
}

}  // namespace

void registerFitFrf(CLI::App& app, Action& action) {
  auto o = std::make_shared<FitFrfOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit-frf",
      "Fit the belt model (J_M, J_L, K_L, D_L; Kp optional) to the frequency response of a "
      "measurement imported on an excitation run (see `frf`), weighted by the measured noise "
      "band, starting from the drive stored with the run. Prints the parameters with 95 % "
      "intervals, the resonance and anti-resonance with their intervals, and the delay; --json "
      "for the full report (per-line model vs measured for plots). Exit 0 ok, 1 failed, 2 bad "
      "input.");
  cmd->add_option("--measurement", o->measurement, "measurement id in the experiment log")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--db", o->db, "experiment log (default: the user's)");
  cmd->add_option("--free", o->free, "free parameters (default J_M,J_L,K_L,D_L; Kp may be added)");
  cmd->add_option("--channels", o->channels, "channels to fit: motor,load (default) or ratio");
  cmd->add_option("--model", o->model, "sampled (ZOH, default) | continuous");
  cmd->add_option("--method", o->method, "FRF estimate: auto (default) | periodic | welch");
  cmd->add_option("--f-min", o->f_min, "lowest frequency fitted, Hz (default: all lines)");
  cmd->add_option("--f-max", o->f_max, "highest frequency fitted, Hz (default: all lines)");
  cmd->add_flag("--no-delay", o->no_delay, "do not fit the measurement's pure delay");
  cmd->add_flag("--compare", o->compare,
                "also fit the same samples in the time domain (identify) and tabulate both");
  cmd->add_flag("--json", o->json, "print the JSON report");
  cmd->add_option("--out", o->out,
                  "write the run's project with the fitted drive here (then `belt` on it for "
                  "the feed-forward)");
  cmd->callback([o, &action] { action = [o] { return runFitFrf(*o); }; });
}

}  // namespace flexteach::cli
