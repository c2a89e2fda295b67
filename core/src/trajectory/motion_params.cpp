#include "flexteach/trajectory/motion_params.hpp"

#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::trajectory {

namespace {
// Longest period accepted: far above any servo period, but it keeps sample counts meaningful.
constexpr double kMaxSettle = 1000.0;  // s
}  // namespace

std::string_view profileModeName(ProfileMode mode) {
  return mode == ProfileMode::kGrid ? "grid" : "exact";
}

Result<ProfileMode> parseProfileMode(std::string_view text) {
  if (text == "exact") return ProfileMode::kExact;
  if (text == "grid") return ProfileMode::kGrid;
  return failAt(ErrorCode::kInvalidArgument, "motion.profile",
                "motion.profile must be \"exact\" or \"grid\", got \"" + std::string(text) + "\"");
}

Result<void> MotionParams::validate() const {
  if (moves.empty()) {
    if (auto r = requireFinite("motion.distance", distance, "rad"); !r) return r;
  }
  if (auto r = requirePositive("motion.v_max", v_max, "rad/s"); !r) return r;
  if (auto r = requirePositive("motion.a_max", a_max, "rad/s²"); !r) return r;
  if (auto r = requireInRange("motion.T", T, 0.0, kMaxServoPeriod, "s"); !r) return r;
  if (!(T > 0)) return requirePositive("motion.T", T, "s");
  if (auto r = requireInRange("motion.settle_time", settle_time, 0.0, kMaxSettle, "s"); !r) {
    return r;
  }
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const std::string p = "motion.moves[" + std::to_string(i) + "].";
    const MoveSpec& m = moves[i];
    if (auto r = requireFinite(p + "distance", m.distance, "rad"); !r) return r;
    if (m.v_max) {
      if (auto r = requirePositive(p + "v_max", *m.v_max, "rad/s"); !r) return r;
    }
    if (m.a_max) {
      if (auto r = requirePositive(p + "a_max", *m.a_max, "rad/s²"); !r) return r;
    }
    if (auto r = requireInRange(p + "dwell", m.dwell, 0.0, kMaxSettle, "s"); !r) return r;
    if (m.j_max) {
      if (auto r = requirePositive(p + "j_max", *m.j_max, "rad/s³"); !r) return r;
    }
  }
  if (motor_limits.velocity) {
    if (auto r = requirePositive("motion.motor_limits.velocity", *motor_limits.velocity, "rad/s");
        !r) {
      return r;
    }
  }
  if (motor_limits.acceleration) {
    if (auto r = requirePositive("motion.motor_limits.acceleration", *motor_limits.acceleration,
                                 "rad/s²");
        !r) {
      return r;
    }
  }
  if (motor_limits.torque) {
    if (auto r = requirePositive("motion.motor_limits.torque", *motor_limits.torque, "N·m"); !r) {
      return r;
    }
  }
  if (j_max) {
    if (auto r = requirePositive("motion.j_max", *j_max, "rad/s³"); !r) return r;
  }
  return {};
}

}  // namespace flexteach::trajectory
