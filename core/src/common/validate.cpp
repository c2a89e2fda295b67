#include "flexteach/common/validate.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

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

void appendRoundTrip(std::string& out, double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

namespace {
std::string withUnit(std::string_view unit) {
  return unit.empty() ? std::string() : " " + std::string(unit);
}
tl::unexpected<Error> invalid(std::string_view field, std::string_view what, double value,
                              std::string_view unit) {
  return fail(ErrorCode::kInvalidArgument, std::string(field) + " must be " + std::string(what) +
                                               withUnit(unit) + ", got " + formatNumber(value));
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
