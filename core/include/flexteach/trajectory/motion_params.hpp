#pragma once
// Parameters of the objective trajectory (the "motion" section of a project, docs/design.md §2–§3).

#include <optional>
#include <string>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::trajectory {

// `exact`: the continuous optimum sampled at kT (switches off the grid).
// `grid`: phase durations rounded up to whole periods, limits lowered so they still hold.
enum class ProfileMode { kExact, kGrid };

// One move of a sequence. Limits left empty take the motion's v_max / a_max / j_max.
struct MoveSpec {
  double distance = 0.0;                       // rad, signed
  std::optional<double> v_max;                 // rad/s
  std::optional<double> a_max;                 // rad/s²
  double dwell = 0.0;                          // s, rest after this move (before the next one)
  std::optional<double> j_max = std::nullopt;  // rad/s³ (S-curve even when the motion has none)
};

// Optional limits of the motor, checked against taught data and simulated motor.
struct MotorLimits {
  std::optional<double> velocity;      // rad/s
  std::optional<double> acceleration;  // rad/s²
  std::optional<double> torque;        // N·m
  [[nodiscard]] bool any() const { return velocity || acceleration || torque; }
};

// s: the longest servo (sample) period any FlexTeach input accepts (motion.T, excitation.T,
// frf.T).
inline constexpr double kMaxServoPeriod = 1.0;

struct MotionParams {
  double distance = 6.28;  // rad (ignored when `moves` is not empty)
  double v_max = 24.0;     // rad/s
  double a_max = 4314.0;   // rad/s²
  double T = 0.00025;      // s, servo period
  ProfileMode profile = ProfileMode::kExact;
  double settle_time = 0.3;     // s, appended after the last move, held at the target
  std::vector<MoveSpec> moves;  // optional sequence; empty means one move of `distance`
  MotorLimits motor_limits;
  std::optional<double> j_max;  // rad/s³: when set, the moves are jerk-limited S-curves

  // Checks every field; the message names the field (prefix `motion.`), value and range.
  [[nodiscard]] Result<void> validate() const;
};

std::string_view profileModeName(ProfileMode mode);
Result<ProfileMode> parseProfileMode(std::string_view text);

}  // namespace flexteach::trajectory
