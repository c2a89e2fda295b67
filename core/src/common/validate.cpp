#include "flexteach/common/validate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace flexteach {

std::string_view errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kInfeasible:
      return "infeasible";
    case ErrorCode::kUnstable:
      return "unstable";
    case ErrorCode::kNotConverged:
      return "not_converged";
    case ErrorCode::kParse:
      return "parse";
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kVersion:
      return "version";
    case ErrorCode::kCorrupt:
      return "corrupt";
    case ErrorCode::kUnsupported:
      return "unsupported";
    case ErrorCode::kCancelled:
      return "cancelled";
    case ErrorCode::kInternal:
      return "internal";
  }
  return "internal";
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

double roundSignificant(double value, int digits, Rounding mode) {
  if (!std::isfinite(value) || value == 0.0) return value;
  const int d = std::clamp(digits, 1, 17);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*e", d - 1, value);
  double r = std::strtod(buf, nullptr);
  if (mode == Rounding::kTowardZero && std::abs(r) > std::abs(value)) {
    // One unit of the last kept digit back towards zero, at the decade of the value itself (the
    // rounding may have carried into the next one: 999.96 → 1000, back to 999.9).
    const int e = static_cast<int>(std::floor(std::log10(std::abs(value))));
    std::snprintf(buf, sizeof buf, "%.*e", d - 1, r - std::copysign(std::pow(10.0, e - d + 1), r));
    r = std::strtod(buf, nullptr);
  }
  return r;
}

double roundToUncertainty(double value, double se) {
  if (!std::isfinite(value) || value == 0.0) return value;
  if (!(std::isfinite(se) && se > 0.0)) return roundSignificant(value, 6);
  const double lowest_decade = std::floor(std::log10(se)) - 1.0;  // a tenth of se
  const double top_decade = std::floor(std::log10(std::abs(value)));
  const double digits = top_decade - lowest_decade + 1.0;
  if (digits < 1.0) return roundSignificant(value, 1);
  return roundSignificant(value, static_cast<int>(std::min(digits, 17.0)));
}

void appendRoundTrip(std::string& out, double value) {
  char buf[40];
  // Plain decimals for ordinary magnitudes ("0.0005", not the shorter "5e-04"); the shortest
  // round-trip digits either way.
  const double mag = std::abs(value);
  const bool plain = mag >= 1e-4 && mag < 1e15;
  const auto r = plain ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

Result<void> requireIntInRange(std::string_view field, long long value, long long lo,
                               long long hi) {
  if (value < lo || value > hi) {
    return failAt(ErrorCode::kInvalidArgument, std::string(field),
                  std::string(field) + " must be in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + std::to_string(value));
  }
  return {};
}

namespace {
std::string withUnit(std::string_view unit) {
  return unit.empty() ? std::string() : " " + std::string(unit);
}
tl::unexpected<Error> invalid(std::string_view field, std::string_view what, double value,
                              std::string_view unit) {
  return failAt(ErrorCode::kInvalidArgument, std::string(field),
                std::string(field) + " must be " + std::string(what) + withUnit(unit) + ", got " +
                    formatNumber(value));
}
}  // namespace

Result<void> requireFinite(std::string_view field, double value, std::string_view unit) {
  if (!std::isfinite(value)) return invalid(field, "a finite number", value, unit);
  return {};
}

Result<void> requirePositive(std::string_view field, double value, std::string_view unit) {
  if (!std::isfinite(value) || !(value > 0)) return invalid(field, "> 0", value, unit);
  return {};
}

Result<void> requireNonNegative(std::string_view field, double value, std::string_view unit) {
  if (!std::isfinite(value) || !(value >= 0)) return invalid(field, ">= 0", value, unit);
  return {};
}

Result<void> requireInRange(std::string_view field, double value, double lo, double hi,
                            std::string_view unit) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid(field, "in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]", value, unit);
  }
  return {};
}

}  // namespace flexteach
