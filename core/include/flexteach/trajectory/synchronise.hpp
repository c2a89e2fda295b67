#pragma once
// Time synchronisation of decoupled axes (P1 §4.3): every axis makes one rest-to-rest move, all
// start together and finish together. The slowest axis (the longest minimum-time move under its
// own limits) sets the common move time T_move; every other axis is stretched to exactly T_move
// by lowering its cruise velocity only (a_max, and j_max for S-curves, are kept), so its limits
// hold by construction and the slowest axis is left unchanged.
//
// Exact mode: trapezoid/triangle in closed form: the rest-to-rest duration at cruise v <= v_peak
// is |D|/v + v/a, so v = (a·T_move − sqrt(a²T_move² − 4a|D|))/2 (the root with v² <= a|D|, a
// trapezoid); S-curve by bisection on v of planSCurveMove's exact duration (monotone in v),
// to 1e-13 relative in the duration. Grid mode: bisection on v of the grid planner's duration;
// the smallest v whose grid duration is <= T_move, so the axis finishes at T_move or up to the
// planner's rounding step (one or two periods) before it (`duration` says which).
// Axes of kind kFixedDuration (the arm's bang-bang tip) have no limits: `min_duration` is the
// project's duration, and the result's `duration` is T_move (the caller sets its duration).

#include <optional>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::trajectory {

enum class SyncAxisKind { kLimits, kFixedDuration };

// One axis' move, in its own units (rad, or m for an arm tip: only times matter here).
struct SyncAxis {
  SyncAxisKind kind = SyncAxisKind::kLimits;
  double distance = 0.0;        // signed; 0 is allowed (the axis stays at rest)
  double v_max = 0.0;           // > 0 (kLimits)
  double a_max = 0.0;           // > 0 (kLimits)
  std::optional<double> j_max;  // > 0 when set: S-curve (kLimits)
  double min_duration = 0.0;    // s, > 0 (kFixedDuration only)
  // This axis' sampling when it differs from SyncParams' (each belt axis has its own motion.T
  // and profile mode).
  std::optional<double> T;  // s
  std::optional<ProfileMode> mode;
};

struct SyncParams {
  std::vector<SyncAxis> axes;  // 1 … 64
  double T = 0.00025;          // s, servo period used by grid mode (and checked > 0)
  ProfileMode mode = ProfileMode::kExact;
  // Errors (kInvalidArgument) name the field: "axes[1].v_max must be > 0 and finite, got 0".
  [[nodiscard]] Result<void> validate() const;
};

struct SyncAxisResult {
  double min_duration = 0.0;    // s, the axis' own minimum-time move (0 for distance 0)
  double v_max = 0.0;           // the stretched cruise limit (== input v_max for the slowest axis)
  double a_max = 0.0;           // unchanged
  std::optional<double> j_max;  // unchanged
  double duration = 0.0;        // s, of the stretched move as the planner plans it (T_move
                                // in exact mode to 1e-12 relative; distance 0: 0)
  // T_move / min_duration (>= 1; 1 for the slowest axis and for distance 0).
  double stretch_factor = 1.0;
  bool slowest = false;  // this axis set T_move (the first one on ties)
};

struct SyncResult {
  double move_time = 0.0;  // s, T_move = max of min_duration
  std::size_t slowest_axis = 0;
  std::vector<SyncAxisResult> axes;
};

// Errors: params invalid (kInvalidArgument), every axis with distance 0 (kInvalidArgument: no
// move to synchronise), and the planner's errors.
Result<SyncResult> synchronise(const SyncParams& params);

// The cruise velocity v <= v_max of the exact-mode trapezoid/triangle of |distance| under
// a_max whose duration is `duration` (closed form above). Errors: kInfeasible when `duration`
// is shorter than the minimum-time move (naming both), kInvalidArgument for bad inputs.
Result<double> stretchedTrapezoidVelocity(double distance, double v_max, double a_max,
                                          double duration);

}  // namespace flexteach::trajectory
