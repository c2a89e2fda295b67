// flexteach-cli frf: the frequency response of a measurement imported on an excitation run.
#include <memory>
#include <string>

#include "commands.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"
#include "log_access.hpp"

namespace flexteach::cli {

namespace {

struct FrfOptions {
  std::int64_t measurement = 0;
  std::string db, csv, method = "auto", window = "hann";
  std::int64_t segment = 0;
  double overlap = 0.5;
  int discard = -1;
};

Result<pipeline::FrfMeasurement> estimate(const FrfOptions& o,
                                          const pipeline::FrfMeasurementParams& params) {
  auto r = loadMeasuredRun(o.db, o.measurement);
  if (!r) return fail(r.error());
  return pipeline::frfOfMeasurement(r->run, r->measurement, params);
}

int runFrf(const FrfOptions& o) {
  pipeline::FrfMeasurementParams p;
  auto method = pipeline::parseFrfMethod(o.method);
  if (!method) return reportError(method.error().withContext("--method"));
  auto window = pipeline::parseWindow(o.window);
  if (!window) return reportError(window.error().withContext("--window"));
  p.method = *method;
  p.window = *window;
  p.segment_samples = o.segment;
  p.overlap = o.overlap;
  p.discard_periods = o.discard;
  if (auto v = p.validate(); !v) return reportError(v.error());
  auto r = estimate(o, p);
  if (!r) {  // a log that cannot be opened is bad input, like a project file
    const int code = reportError(r.error());
    return r.error().code == ErrorCode::kIo ? kExitBadInput : code;
  }
  nlohmann::json report = pipeline::toJson(*r);
  if (!o.csv.empty()) {
    if (auto w = pipeline::writeFrfCsv(*r, o.csv); !w) return reportError(w.error());
    report["csv"] = o.csv;
  }
  printJson(report);
  return kExitOk;
}

}  // namespace

void registerFrf(CLI::App& app, Action& action) {
  auto o = std::make_shared<FrfOptions>();
  CLI::App* cmd = app.add_subcommand(
      "frf",
      "Frequency response of a measurement imported (`log import`) on an excitation run "
      "(`excite --save`): from the taught data u to the measured motor and load positions and "
      "their ratio load/motor. Periodic excitations (multisine, PRBS): averaging over whole "
      "periods, transient periods discarded, std per line; chirps (or --method welch): Welch "
      "H1 with window, segment and overlap. The log must be sampled at the servo period T and "
      "start at a whole sample of u (its t0). Prints JSON {method, accuracy, settings, channels: "
      "[{name, lines: [{f_Hz, magnitude, phase_deg, coherence, noise_band, std}]}]}. Exit 0 ok, "
      "1 failed, 2 bad input.");
  cmd->add_option("--measurement", o->measurement, "measurement id in the experiment log")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--db", o->db, "experiment log (default: the user's)");
  cmd->add_option("--csv", o->csv, "write the same table as CSV");
  cmd->add_option("--method", o->method, "auto (default) | periodic | welch");
  cmd->add_option("--segment", o->segment,
                  "Welch segment length in samples (default: the period, or the largest power "
                  "of two <= N/4)");
  cmd->add_option("--overlap", o->overlap, "Welch overlap fraction in [0, 1) (default 0.5)");
  cmd->add_option("--window", o->window, "Welch window: hann (default) | hamming | rectangular");
  cmd->add_option("--discard", o->discard,
                  "periodic: transient periods to discard (default: the run's, 1)");
  cmd->callback([o, &action] { action = [o] { return runFrf(*o); }; });
}

}  // namespace flexteach::cli
