#include "flexteach/pipeline/frf_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "flexteach/common/validate.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline {

namespace {

using nlohmann::json;
constexpr double kPeriodTolerance = 1e-6;  // relative: dt = T, t0 = whole samples

tl::unexpected<Error> invalid(const std::string& message) {
  return fail(ErrorCode::kInvalidArgument, message);
}

Eigen::VectorXd slice(const std::vector<double>& v, std::int64_t from, std::int64_t n) {
  return Eigen::Map<const Eigen::VectorXd>(v.data() + from, static_cast<Eigen::Index>(n));
}

// A number of the run's parameters (as excitationRunRecord writes them).
Result<double> parameter(const storage::RunRecord& run, const char* key) {
  const json& p = run.parameters;
  if (!p.is_object() || !p.contains(key) || !p[key].is_number()) {
    return invalid("run " + std::to_string(run.id) + " has no number parameters." + key +
                   " (not an excitation run stored by `excite --save`?)");
  }
  return p[key].get<double>();
}

struct RunInfo {
  double T = 0.0;
  bool periodic = false;
  std::int64_t period = 0, samples = 0;
  int discard = 0;
  const storage::Series* u = nullptr;
};

Result<RunInfo> runInfo(const storage::RunRecord& run) {
  if (run.kind != "excitation") {
    return invalid("run " + std::to_string(run.id) + " is of kind \"" + run.kind +
                   "\", not \"excitation\": the FRF needs the excitation it was measured with");
  }
  RunInfo i;
  auto T = parameter(run, "T");
  if (!T) return fail(T.error());
  i.T = *T;
  auto period = parameter(run, "period_samples");
  auto samples = parameter(run, "signal_samples");
  auto discard = parameter(run, "discard_periods");
  if (!period || !samples || !discard) {
    return fail(!period ? period.error() : !samples ? samples.error() : discard.error());
  }
  i.period = static_cast<std::int64_t>(*period);
  i.samples = static_cast<std::int64_t>(*samples);
  i.discard = static_cast<int>(*discard);
  i.periodic = run.parameters.contains("periodic") && run.parameters["periodic"].is_boolean() &&
               run.parameters["periodic"].get<bool>();
  i.u = storage::findSeries(run.series, "u");
  if (i.u == nullptr || static_cast<std::int64_t>(i.u->values.size()) < i.samples) {
    return invalid("run " + std::to_string(run.id) + " has no series u of " +
                   std::to_string(i.samples) + " samples (load it with its series)");
  }
  return i;
}

// The measurement's offset on u's time line, in samples (checks dt and t0).
Result<std::int64_t> measurementOffset(const storage::MeasurementRecord& m, double T) {
  const storage::Series* t = storage::findSeries(m.series, "t");
  if (t == nullptr) return invalid("the measurement has no time series \"t\"");
  if (t->dt == 0.0) {
    return invalid("measurement " + std::to_string(m.id) +
                   " is not uniformly sampled: the FRF needs a log at the servo period T = " +
                   formatNumber(T) + " s");
  }
  if (std::abs(t->dt - T) > kPeriodTolerance * T) {
    return invalid("measurement " + std::to_string(m.id) + " is sampled every " +
                   formatNumber(t->dt) + " s, the excitation every T = " + formatNumber(T) +
                   " s: they must agree within 1e-6 relative (log at the servo period)");
  }
  const double k = t->t0 / T;
  const double whole = std::round(k);
  if (!(std::abs(k - whole) <= kPeriodTolerance) || std::abs(whole) > 9e15) {
    return invalid("measurement " + std::to_string(m.id) +
                   " starts at t0 = " + formatNumber(t->t0) +
                   " s, not a whole number of samples of T = " + formatNumber(T) +
                   " s (t0 = k·T on u's time line)");
  }
  return static_cast<std::int64_t>(whole);
}

std::int64_t defaultSegment(std::int64_t n) {
  std::int64_t l = 8;
  while (l * 2 <= n / 4) l *= 2;
  return l;
}

// The samples k0 … k1 − 1 of u where the measurement (u index = offset + its index) exists.
struct Overlap {
  const RunInfo& info;
  std::vector<const storage::Series*> ys;
  std::int64_t offset = 0, k0 = 0, k1 = 0;
  std::optional<excitation::RatioSpec> ratio;
  // The channels on u's samples [from, to), recorded in `out`.
  std::vector<Eigen::VectorXd> channels(std::int64_t from, std::int64_t to,
                                        FrfMeasurement& out) const {
    out.first_sample = from;
    out.samples = to - from;
    std::vector<Eigen::VectorXd> ch;
    for (const auto* y : ys) ch.push_back(slice(y->values, from - offset, to - from));
    return ch;
  }
};

// From the first whole period inside the overlap; the run's transient periods (counted from
// k = 0) that lie before it are already skipped.
Result<excitation::Frf> periodicEstimate(const Overlap& o, const FrfMeasurementParams& params,
                                         FrfMeasurement& out) {
  const std::int64_t P = o.info.period;
  const std::int64_t start = (o.k0 + P - 1) / P * P;
  const int discard = params.discard_periods >= 0 ? params.discard_periods : o.info.discard;
  const auto skipped = static_cast<int>(start / P);
  const std::int64_t whole = std::max<std::int64_t>(0, (o.k1 - start) / P);
  excitation::PeriodicFrfParams pp;
  pp.T = o.info.T;
  pp.period_samples = P;
  pp.transient_periods = std::max(0, discard - skipped);
  pp.ratio = o.ratio;
  out.period_samples = P;
  out.discard_periods = pp.transient_periods;
  const auto ch = o.channels(start, start + whole * P, out);
  return excitation::estimateFrfPeriodic(pp, slice(o.info.u->values, start, whole * P), ch);
}

Result<excitation::Frf> welchEstimate(const Overlap& o, const FrfMeasurementParams& params,
                                      FrfMeasurement& out) {
  excitation::WelchParams wp;
  wp.T = o.info.T;
  wp.segment_samples = params.segment_samples > 0 ? params.segment_samples
                       : o.info.periodic          ? o.info.period
                                                  : defaultSegment(o.k1 - o.k0);
  wp.overlap = params.overlap;
  wp.window = params.window;
  wp.ratio = o.ratio;
  out.segment_samples = wp.segment_samples;
  out.overlap = wp.overlap;
  out.window = wp.window;
  const auto ch = o.channels(o.k0, o.k1, out);
  return excitation::estimateFrfWelch(wp, slice(o.info.u->values, o.k0, o.k1 - o.k0), ch);
}

}  // namespace

std::string_view frfMethodName(FrfMethod m) {
  return m == FrfMethod::kPeriodic ? "periodic" : m == FrfMethod::kWelch ? "welch" : "auto";
}

Result<FrfMethod> parseFrfMethod(std::string_view text) {
  for (FrfMethod m : {FrfMethod::kAuto, FrfMethod::kPeriodic, FrfMethod::kWelch}) {
    if (text == frfMethodName(m)) return m;
  }
  return invalid("frf.method must be \"auto\", \"periodic\" or \"welch\", got \"" +
                 std::string(text) + "\"");
}

Result<excitation::Window> parseWindow(std::string_view text) {
  using excitation::Window;
  for (Window w : {Window::kHann, Window::kHamming, Window::kRectangular}) {
    if (text == excitation::windowName(w)) return w;
  }
  return invalid("frf.window must be \"hann\", \"hamming\" or \"rectangular\", got \"" +
                 std::string(text) + "\"");
}

Result<void> FrfMeasurementParams::validate() const {
  if (discard_periods < -1) {
    return invalid("frf.discard_periods must be >= 0 (or -1 for the run's), got " +
                   std::to_string(discard_periods));
  }
  if (segment_samples != 0 && segment_samples < 8) {
    return invalid("frf.segment_samples must be 0 (automatic) or >= 8, got " +
                   std::to_string(segment_samples));
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    return invalid("frf.overlap must be in [0, 1), got " + formatNumber(overlap));
  }
  return {};
}

Result<FrfMeasurement> frfOfMeasurement(const storage::RunRecord& run,
                                        const storage::MeasurementRecord& m,
                                        const FrfMeasurementParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (m.run_id != run.id) {
    return invalid("measurement " + std::to_string(m.id) + " belongs to run " +
                   std::to_string(m.run_id) + ", not to run " + std::to_string(run.id));
  }
  auto info = runInfo(run);
  if (!info) return fail(info.error());
  auto offset = measurementOffset(m, info->T);
  if (!offset) return fail(offset.error());
  FrfMeasurement out;
  out.run_id = run.id;
  out.measurement_id = m.id;
  out.source = m.source_name;
  out.T = info->T;
  out.offset_samples = *offset;
  std::vector<const storage::Series*> ys;
  for (auto [series, name] : {std::pair{"motor_pos", "motor"}, {"load_pos", "load"}}) {
    if (const auto* s = storage::findSeries(m.series, series)) {
      ys.push_back(s);
      out.channels.emplace_back(name);
    }
  }
  if (ys.empty()) return invalid("the measurement has neither motor_pos nor load_pos");
  const auto M = static_cast<std::int64_t>(storage::findSeries(m.series, "t")->values.size());
  for (const auto* y : ys) {
    if (static_cast<std::int64_t>(y->values.size()) != M) {
      return invalid("the measurement's series " + y->name + " has another length than t");
    }
  }
  const std::int64_t k0 = std::max<std::int64_t>(0, *offset);
  const std::int64_t k1 = std::min<std::int64_t>(info->samples, *offset + M);
  if (k1 - k0 < 8) {
    return invalid("the measurement overlaps the excitation (samples 0 … " +
                   std::to_string(info->samples - 1) + " of u) in " +
                   std::to_string(std::max<std::int64_t>(0, k1 - k0)) + " samples (< 8)");
  }
  out.method = params.method != FrfMethod::kAuto ? params.method
               : info->periodic                  ? FrfMethod::kPeriodic
                                                 : FrfMethod::kWelch;
  Overlap o{*info, ys, *offset, k0, k1, std::nullopt};
  if (ys.size() == 2) o.ratio = excitation::RatioSpec{1, 0};
  if (out.method == FrfMethod::kPeriodic && !info->periodic) {
    return invalid("frf.method periodic needs a periodic excitation (multisine, PRBS); run " +
                   std::to_string(run.id) + " is a chirp: use welch");
  }
  auto frf = out.method == FrfMethod::kPeriodic ? periodicEstimate(o, params, out)
                                                : welchEstimate(o, params, out);
  if (!frf) return fail(frf.error().withContext("measurement " + std::to_string(m.id)));
  out.frf = std::move(*frf);
  if (out.frf.ratio) out.channels.emplace_back("ratio");
  return out;
}

}  // namespace flexteach::pipeline
