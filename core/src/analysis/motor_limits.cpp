#include "flexteach/analysis/motor_limits.hpp"

#include <algorithm>
#include <cmath>

namespace flexteach::analysis {

std::vector<MotorLimitViolation> checkMotorLimits(const trajectory::MotorLimits& limits,
                                                  const BeltMetrics& m) {
  std::vector<MotorLimitViolation> out;
  const auto check = [&](MotorQuantity q, const std::optional<double>& limit, double taught,
                         double simulated) {
    const double peak = std::max(taught, simulated);
    if (limit && peak > *limit) out.push_back({q, peak, *limit, taught, simulated});
  };
  check(MotorQuantity::kVelocity, limits.velocity, m.taught_max_abs_velocity, m.motor_max_velocity);
  check(MotorQuantity::kAcceleration, limits.acceleration, m.taught_max_abs_acceleration,
        m.motor_max_abs_acceleration);
  check(MotorQuantity::kTorque, limits.torque, m.motor_max_abs_torque, m.motor_max_abs_torque);
  return out;
}

std::optional<ErrorBand> errorBand(const std::vector<double>& e, const std::vector<double>& res,
                                   const std::vector<double>& unc, double ratio, BandEdge edge) {
  const std::size_t n = e.size();
  std::size_t mid = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs(e[i]) < std::abs(e[mid])) mid = i;
  }
  const auto within = [&](std::size_t i) { return res[i] <= ratio * unc[i]; };
  if (!within(mid)) return std::nullopt;
  // Where the margin ratio·uncompensated − residual crosses zero, linearly.
  const auto cross = [&](std::size_t in, std::size_t out) {
    const double a = ratio * unc[in] - res[in];
    const double c = ratio * unc[out] - res[out];
    return e[in] + (e[out] - e[in]) * a / (a - c);
  };
  std::size_t lo = mid, hi = mid;
  while (lo > 0 && within(lo - 1)) --lo;
  while (hi + 1 < n && within(hi + 1)) ++hi;
  ErrorBand b;
  b.low_at_edge = lo == 0;
  b.high_at_edge = hi + 1 == n;
  const bool grid = edge == BandEdge::kGridPoint;
  b.low = grid || b.low_at_edge ? e[lo] : cross(lo, lo - 1);
  b.high = grid || b.high_at_edge ? e[hi] : cross(hi, hi + 1);
  return b;
}

}  // namespace flexteach::analysis
