// The FRF of a measurement as JSON and CSV.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "flexteach/io/csv_writer.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::finiteOrNull;
using detail::kNaN;
using nlohmann::json;

const excitation::FrfChannel& channelAt(const FrfMeasurement& r, std::size_t i) {
  return i < r.frf.channels.size() ? r.frf.channels[i] : *r.frf.ratio;
}

std::string accuracy(const FrfMeasurement& r) {
  if (r.method == FrfMethod::kPeriodic) {
    return "periodic averaging of " + std::to_string(r.frf.averages) +
           " whole periods: leakage-free at the excited lines; noise-free data of a linear system "
           "in periodic steady state give its G_d(e^{jwT}) to ~1e-11 relative "
           "(excitation/frf.hpp). "
           "Random error per line: noise_band = sqrt((1 - coherence)/(2 coherence n)), relative, "
           "1 sigma (Bendat & Piersol); std = the standard deviation of the mean from the spread "
           "of the per-period estimates (absolute).";
  }
  return "Welch H1 = S_uy/S_uu (H2 in excitation::Frf) over " + std::to_string(r.frf.averages) +
         " segments of " + std::to_string(r.segment_samples) + " samples, window " +
         std::string(excitation::windowName(r.window)) +
         ", mean removed: bias by the window's smoothing, leading term (df^2/6) H'' for Hann, and "
         "leakage between segments (low coherence marks it). Random error per line: noise_band = "
         "sqrt((1 - coherence)/(2 coherence n)), relative, 1 sigma (Bendat & Piersol; optimistic "
         "with overlap).";
}

json settings(const FrfMeasurement& r) {
  json s = {{"T", r.T},
            {"first_sample", r.first_sample},
            {"samples", r.samples},
            {"offset_samples", r.offset_samples},
            {"averages", r.frf.averages}};
  if (r.method == FrfMethod::kPeriodic) {
    s["period_samples"] = r.period_samples;
    s["discard_periods"] = r.discard_periods;
    s["line_threshold"] = excitation::PeriodicFrfParams{}.line_threshold;
  } else {
    s["segment_samples"] = r.segment_samples;
    s["overlap"] = r.overlap;
    s["window"] = std::string(excitation::windowName(r.window));
    s["detrend"] = "mean";
    s["resolution_hz"] = 1.0 / (static_cast<double>(r.segment_samples) * r.T);
  }
  return s;
}

json frfChannelJson(const FrfMeasurement& r, std::size_t i) {
  const excitation::FrfChannel& c = channelAt(r, i);
  const std::string& name = r.channels[i];
  json lines = json::array();
  for (Eigen::Index k = 0; k < r.frf.f_hz.size(); ++k) {
    lines.push_back({{"f_Hz", r.frf.f_hz[k]},
                     {"magnitude", c.magnitude[k]},
                     {"phase_deg", c.phase_deg[k]},
                     {"coherence", c.coherence[k]},
                     {"noise_band", finiteOrNull(c.noise_band[k])},
                     {"std", c.std_dev.size() > k ? finiteOrNull(c.std_dev[k]) : json(nullptr)}});
  }
  const std::string response = name == "ratio" ? "load_pos/motor_pos" : name + "_pos/u";
  return {{"name", name}, {"response", response}, {"lines", lines}};
}
}  // namespace

json toJson(const FrfMeasurement& r) {
  json channels = json::array();
  for (std::size_t i = 0; i < r.channels.size(); ++i) channels.push_back(frfChannelJson(r, i));
  json warnings = json::array();
  for (const auto& w : r.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  return {{"run_id", r.run_id},
          {"measurement_id", r.measurement_id},
          {"source", r.source},
          {"method", std::string(frfMethodName(r.method))},
          {"accuracy", accuracy(r)},
          {"settings", settings(r)},
          {"input", "u"},
          {"lines", r.frf.f_hz.size()},
          {"channels", channels},
          {"warnings", warnings}};
}

Result<void> writeFrfCsv(const FrfMeasurement& r, const std::filesystem::path& path) {
  const Eigen::Index n = r.frf.f_hz.size();
  std::vector<Eigen::VectorXd> store;
  std::vector<std::string> names;
  store.reserve(5 * r.channels.size());
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    const excitation::FrfChannel& c = channelAt(r, i);
    const std::string& p = r.channels[i];
    store.push_back(c.magnitude);
    store.push_back(c.phase_deg);
    store.push_back(c.coherence);
    store.push_back(c.noise_band);
    store.push_back(c.std_dev.size() == n ? c.std_dev : Eigen::VectorXd::Constant(n, kNaN));
    for (const char* s : {"_magnitude", "_phase_deg", "_coherence", "_noise_band", "_std"}) {
      names.push_back(p + s);
    }
  }
  std::vector<io::CsvColumn> cols{{"f_Hz", &r.frf.f_hz}};
  for (std::size_t i = 0; i < store.size(); ++i) cols.push_back({names[i], &store[i]});
  return io::writeCsv(
      path, cols,
      {" FRF of measurement " + std::to_string(r.measurement_id) + " (run " +
       std::to_string(r.run_id) + "), method " + std::string(frfMethodName(r.method)) + ", " +
       std::to_string(r.frf.averages) + " averages"});
}

}  // namespace flexteach::pipeline
