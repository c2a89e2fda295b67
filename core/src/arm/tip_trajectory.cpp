#include "flexteach/arm/tip_trajectory.hpp"

#include <cmath>

#include "flexteach/common/validate.hpp"

namespace flexteach::arm {

using laplace::Complex;

Complex TipTrajectory::laplace(Complex s) const {
  Complex sum = 0.0;
  for (const trajectory::Switch& sw : switches) {
    sum += (sw.delta_j == 0.0 ? Complex(sw.delta_a) : sw.delta_a + sw.delta_j / s) *
           std::exp(-s * sw.t);
  }
  return sum / (s * s * s);
}

Result<TipTrajectory> bangBangTip(double duration, double delay, double final_value) {
  if (auto r = requirePositive("tip_motion.duration", duration, "s"); !r) return fail(r.error());
  if (auto r = requireNonNegative("tip_motion.delay", delay, "s"); !r) return fail(r.error());
  if (!std::isfinite(final_value) || final_value == 0.0) {
    return fail(ErrorCode::kInvalidArgument,
                "the tip target's final value must be finite and non-zero, got " +
                    formatNumber(final_value));
  }
  const double A = 4.0 * final_value / (duration * duration);
  const double half = 0.5 * duration;
  TipTrajectory tip;
  tip.start = delay;
  tip.end = delay + duration;
  tip.final_value = final_value;
  tip.switches = {{delay, A}, {delay + half, -2.0 * A}, {delay + duration, A}};
  tip.shape = trajectory::PiecewiseQuadratic(
      {trajectory::Segment{delay, delay + half, 0.0, 0.0, A},
       trajectory::Segment{delay + half, delay + duration, 0.5 * final_value, A * half, -A}},
      final_value);
  return tip;
}

Result<TipTrajectory> restToRestTip(double distance, double v_max, double a_max, double delay,
                                    std::optional<double> j_max) {
  if (auto r = requireNonNegative("tip_motion.delay", delay, "s"); !r) return fail(r.error());
  if (!std::isfinite(distance) || distance == 0.0) {
    return fail(
        ErrorCode::kInvalidArgument,
        "the tip target's distance must be finite and non-zero, got " + formatNumber(distance));
  }
  if (j_max) {  // the planner's S-curve: jerk jumps only (Δa = 0 at every switch)
    auto sc = trajectory::planSCurveMove(distance, v_max, a_max, *j_max, 1.0,
                                         trajectory::ProfileMode::kExact);
    if (!sc) return fail(sc.error());
    sc->t_start = delay;
    TipTrajectory tip;
    tip.shape = trajectory::exactMoveShape(*sc, 0.0);
    tip.switches = tip.shape.switches();
    tip.start = delay;
    tip.end = tip.shape.endTime();
    tip.final_value = distance;
    return tip;
  }
  // T only matters in grid mode; the exact profile is independent of it.
  auto mv = trajectory::planMove(distance, v_max, a_max, 1.0, trajectory::ProfileMode::kExact);
  if (!mv) return fail(mv.error());
  const double sgn = distance > 0 ? 1.0 : -1.0;
  const double A = sgn * mv->acceleration, vp = sgn * mv->peak_velocity;
  const double t1 = delay + mv->t_a, t2 = t1 + mv->t_c, t3 = t2 + mv->t_a;
  TipTrajectory tip;
  tip.start = delay;
  tip.end = t3;
  tip.final_value = distance;
  std::vector<trajectory::Segment> seg;
  seg.push_back({delay, t1, 0.0, 0.0, A});
  if (mv->t_c > 0) {
    seg.push_back({t1, t2, 0.5 * A * mv->t_a * mv->t_a, vp, 0.0});
    tip.switches = {{delay, A}, {t1, -A}, {t2, -A}, {t3, A}};
  } else {
    tip.switches = {{delay, A}, {t1, -2.0 * A}, {t3, A}};
  }
  seg.push_back({t2, t3, distance - 0.5 * A * mv->t_a * mv->t_a, vp, -A});
  tip.shape = trajectory::PiecewiseQuadratic(std::move(seg), distance);
  return tip;
}

Result<TipTrajectory> tipTrajectory(const TipMotion& motion, double arm_length) {
  if (auto r = motion.validate(); !r) return fail(r.error());
  if (auto r = requirePositive("arm.l", arm_length, "m"); !r) return fail(r.error());
  const double final_value = motion.distance ? *motion.distance / arm_length : 1.0;
  if (motion.profile == TipProfile::kBangBang) {
    return bangBangTip(motion.duration, motion.delay, final_value);
  }
  std::optional<double> j;
  if (motion.j_max) j = *motion.j_max / arm_length;
  return restToRestTip(final_value, motion.v_max / arm_length, motion.a_max / arm_length,
                       motion.delay, j);
}

}  // namespace flexteach::arm
