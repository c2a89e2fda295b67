#pragma once
// Desired tip trajectories w(t) = W_s(l, t)/l (normalised: rad of an equivalent rigid hub
// rotation), exact in both domains: w(t) = Σ_j [Δa_j (t − t_j)₊²/2 + Δj_j (t − t_j)₊³/6], so
//   W(s) = Σ_j (Δa_j + Δj_j/s) e^(−s t_j) / s³   (Δj_j ≠ 0 only for the S-curve).
// Time values come from segment formulas (no cancellation); W(s) is evaluated from the sum,
// accurate to ~1e−15·Σ|Δa_j|/|s|³ relative for |s|·t_end ≳ 1e−2 (the inversion contours and the
// zeros of G_tip are far from s = 0; below that the sum cancels).

#include <optional>
#include <vector>

#include "flexteach/arm/arm_project.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::arm {

struct TipTrajectory {
  trajectory::PiecewiseQuadratic shape;      // w, ẇ, ẅ (right-continuous)
  std::vector<trajectory::Switch> switches;  // t_j [s], Δa_j [1/s²], Δj_j [1/s³]
  double start = 0.0;                        // s, the tip leaves rest
  double end = 0.0;                          // s, the tip is at rest at final_value
  double final_value = 1.0;                  // W_s/l at the end

  [[nodiscard]] laplace::Complex laplace(laplace::Complex s) const;  // W(s)
  [[nodiscard]] double value(double t) const { return shape.evaluate(t).pos; }
};

// P2's bang-bang target: +A on [delay, delay + duration/2), −A until delay + duration,
// A = 4·final/duration². P2: duration 1 s, delay 0.5 s, final 1:
// W(s) = e^(−0.5s)(1 − e^(−0.5s))²/(0.25 s³). Errors: kInvalidArgument (non-finite or
// non-positive duration, negative delay, zero or non-finite final value).
Result<TipTrajectory> bangBangTip(double duration, double delay, double final_value);

// The planner's minimum-time rest-to-rest profile (docs/design.md §3) of the tip, in normalised
// units (distance/l, v_max/l, a_max/l, j_max/l), starting at `delay`; with j_max its S-curve
// (§3.1). Errors: those of planMove / planSCurveMove.
Result<TipTrajectory> restToRestTip(double distance, double v_max, double a_max, double delay,
                                    std::optional<double> j_max = std::nullopt);

// From the project's tip motion: the normalised target (distance/l, or 1 when distance is
// empty). Errors: those of TipMotion::validate() and of the two functions above.
Result<TipTrajectory> tipTrajectory(const TipMotion& motion, double arm_length);

}  // namespace flexteach::arm
