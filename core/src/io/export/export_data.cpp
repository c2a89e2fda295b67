#include "flexteach/io/export/export_data.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::io::exporting {

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Result<void> ExportData::validate() const {
  if (auto r = requireInRange("signal.T", signal.T, 1e-9, 10.0, "s"); !r) return r;
  const Eigen::Index n = signal.values.size();
  if (n < 2) {
    return fail(ErrorCode::kInvalidArgument,
                "signal must have at least 2 samples, got " + std::to_string(n));
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(signal.values[k])) {
      return fail(ErrorCode::kInvalidArgument, "signal sample " + std::to_string(k) +
                                                   " must be finite, got " +
                                                   formatNumber(signal.values[k]));
    }
  }
  if (signal.velocity.size() != 0) {
    if (signal.velocity.size() != n) {
      return fail(ErrorCode::kInvalidArgument, "signal velocity must have " + std::to_string(n) +
                                                   " samples like the signal, got " +
                                                   std::to_string(signal.velocity.size()));
    }
    if (!signal.velocity.allFinite()) {
      return fail(ErrorCode::kInvalidArgument, "signal velocity has a non-finite sample");
    }
  }
  if (signal.torque.size() != 0 && (signal.torque.size() != n || !signal.torque.allFinite())) {
    return fail(ErrorCode::kInvalidArgument, "signal torque must have " + std::to_string(n) +
                                                 " finite samples like the signal, got " +
                                                 std::to_string(signal.torque.size()));
  }
  if (static_cast<bool>(signal.exact_position) != static_cast<bool>(signal.exact_velocity)) {
    return fail(ErrorCode::kInvalidArgument,
                "signal exact form needs both exact_position and exact_velocity");
  }
  for (const auto& s : series) {
    if (s.values.size() != n) {
      return fail(ErrorCode::kInvalidArgument, "series " + s.name + " must have " +
                                                   std::to_string(n) + " samples, got " +
                                                   std::to_string(s.values.size()));
    }
  }
  return {};
}

}  // namespace flexteach::io::exporting
