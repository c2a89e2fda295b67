#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::excitation {

namespace {

// `field`: the JSON path the message is about (Error::field).
tl::unexpected<Error> invalid(const std::string& field, const std::string& message) {
  return failAt(ErrorCode::kInvalidArgument, field, message);
}

bool periodicKind(SignalKind kind) {
  return kind == SignalKind::kPrbs || kind == SignalKind::kMultisine;
}

// Field checks shared by every kind: period, amplitude, band.
Result<void> validateCommon(const SignalParams& p) {
  if (auto r = requirePositive("excitation.T", p.T, "s"); !r) return r;
  if (auto r = requireInRange("excitation.T", p.T, 0.0, trajectory::kMaxServoPeriod, "s"); !r)
    return r;
  if (auto r = requireNonNegative("excitation.amplitude", p.amplitude, "rad"); !r) return r;
  if (auto r = requirePositive("excitation.f_low_hz", p.f_low_hz, "Hz"); !r) return r;
  if (auto r = requireFinite("excitation.f_high_hz", p.f_high_hz, "Hz"); !r) return r;
  if (!(p.f_low_hz < p.f_high_hz)) {
    return invalid("excitation.f_low_hz", "excitation.f_low_hz must be < excitation.f_high_hz " +
                                              formatNumber(p.f_high_hz) + " Hz, got " +
                                              formatNumber(p.f_low_hz) + " Hz");
  }
  const int div = p.kind == SignalKind::kPrbs ? std::max(p.divider, 1) : 1;
  const double nyquist = 0.5 / (div * p.T);
  const bool prbs = p.kind == SignalKind::kPrbs;
  if (prbs ? !(p.f_high_hz <= nyquist) : !(p.f_high_hz < nyquist)) {
    return invalid("excitation.f_high_hz",
                   std::string("excitation.f_high_hz must be ") + (prbs ? "<= " : "< ") +
                       (prbs ? "1/(2·divider·T) = " : "the Nyquist frequency ") +
                       formatNumber(nyquist) + " Hz, got " + formatNumber(p.f_high_hz) + " Hz");
  }
  if (auto r = requireNonNegative("excitation.fade_s", p.fade_s, "s"); !r) return r;
  return {};
}

Result<void> validatePeriodic(const SignalParams& p) {
  if (p.kind == SignalKind::kPrbs) {
    if (p.prbs_order < kMinPrbsOrder || p.prbs_order > kMaxPrbsOrder) {
      return invalid("excitation.prbs_order",
                     "excitation.prbs_order must be in [" + std::to_string(kMinPrbsOrder) + ", " +
                         std::to_string(kMaxPrbsOrder) + "], got " + std::to_string(p.prbs_order));
    }
    if (p.divider < 1 || p.divider > 1'000'000) {
      return invalid("excitation.divider", "excitation.divider must be in [1, 1000000], got " +
                                               std::to_string(p.divider));
    }
  } else if (p.period_samples < 8 || static_cast<double>(p.period_samples) > kMaxSamples) {
    return invalid("excitation.period_samples", "excitation.period_samples must be in [8, " +
                                                    formatNumber(kMaxSamples) + "], got " +
                                                    std::to_string(p.period_samples));
  }
  if (p.periods < 1) {
    return invalid("excitation.periods",
                   "excitation.periods must be >= 1, got " + std::to_string(p.periods));
  }
  const double period_s = static_cast<double>(p.periodLength()) * p.T;
  if (period_s * p.f_low_hz < 1.0) {
    return invalid("excitation.f_low_hz",
                   "excitation.f_low_hz must be >= 1/period = " + formatNumber(1.0 / period_s) +
                       " Hz (one period of the signal is " + formatNumber(period_s) + " s), got " +
                       formatNumber(p.f_low_hz) + " Hz");
  }
  if (p.fade_s > period_s) {
    return invalid("excitation.fade_s", "excitation.fade_s must be <= one period " +
                                            formatNumber(period_s) + " s, got " +
                                            formatNumber(p.fade_s) + " s");
  }
  return {};
}

Result<void> validateChirp(const SignalParams& p) {
  if (auto r = requirePositive("excitation.duration_s", p.duration_s, "s"); !r) return r;
  if (p.duration_s * p.f_low_hz < 1.0) {
    return invalid("excitation.duration_s",
                   "excitation.duration_s must be >= one period of f_low_hz, " +
                       formatNumber(1.0 / p.f_low_hz) + " s, got " + formatNumber(p.duration_s) +
                       " s");
  }
  if (2.0 * p.fade_s > p.duration_s) {
    return invalid("excitation.fade_s", "excitation.fade_s must be <= duration_s/2 = " +
                                            formatNumber(0.5 * p.duration_s) + " s, got " +
                                            formatNumber(p.fade_s) + " s");
  }
  return {};
}
}  // namespace

std::string_view signalKindName(SignalKind kind) {
  switch (kind) {
    case SignalKind::kChirpLinear:
      return "chirp_linear";
    case SignalKind::kChirpLog:
      return "chirp_log";
    case SignalKind::kPrbs:
      return "prbs";
    case SignalKind::kMultisine:
      return "multisine";
  }
  return "multisine";
}

Result<SignalKind> parseSignalKind(std::string_view text) {
  for (SignalKind k : {SignalKind::kChirpLinear, SignalKind::kChirpLog, SignalKind::kPrbs,
                       SignalKind::kMultisine}) {
    if (text == signalKindName(k)) return k;
  }
  return invalid(
      "excitation.kind",
      "excitation.kind must be \"chirp_linear\", \"chirp_log\", \"prbs\" or \"multisine\", got "
      "\"" +
          std::string(text) + "\"");
}

std::int64_t SignalParams::periodLength() const {
  switch (kind) {
    case SignalKind::kPrbs:
      return ((std::int64_t{1} << std::clamp(prbs_order, 1, 62)) - 1) * std::max(divider, 1);
    case SignalKind::kMultisine:
      return period_samples;
    default:
      return samples();
  }
}

std::int64_t SignalParams::samples() const {
  if (periodicKind(kind)) return periodLength() * std::max(periods, 1);
  const double n = std::floor(duration_s / T) + 1.0;
  return std::isfinite(n) && n < 9e18 ? static_cast<std::int64_t>(n) : INT64_MAX;
}

Result<void> SignalParams::validate() const {
  if (auto r = validateCommon(*this); !r) return r;
  if (auto r = periodicKind(kind) ? validatePeriodic(*this) : validateChirp(*this); !r) return r;
  const double n = periodicKind(kind)
                       ? static_cast<double>(periodLength()) * static_cast<double>(periods)
                       : std::floor(duration_s / T) + 1.0;
  if (n > kMaxSamples) {
    const bool periodic = periodicKind(kind);
    const std::string field = periodic ? "excitation.periods" : "excitation.duration_s";
    return invalid(field, field + " must give <= " + formatNumber(kMaxSamples) + " samples, got " +
                              formatNumber(periodic ? static_cast<double>(periods) : duration_s) +
                              (periodic ? "" : " s") + " (" + formatNumber(n) + " samples)");
  }
  if (kind == SignalKind::kMultisine) {
    const double NT = static_cast<double>(period_samples) * T;
    if (std::ceil(f_low_hz * NT) > std::floor(f_high_hz * NT)) {
      return invalid("excitation.f_high_hz",
                     "excitation.f_high_hz must reach the next line above f_low_hz on the grid " +
                         formatNumber(1.0 / NT) + " Hz, got the band [" + formatNumber(f_low_hz) +
                         ", " + formatNumber(f_high_hz) + "] Hz");
    }
  }
  return {};
}

Result<void> DesignParams::validate() const {
  if (auto r = signal.validate(); !r) return r;
  if (!(margin > 0.0 && margin <= 1.0)) {
    return invalid("excitation.margin",
                   "excitation.margin must be in (0, 1], got " + formatNumber(margin));
  }
  return {};
}

}  // namespace flexteach::excitation
