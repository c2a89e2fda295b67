#include "flexteach/trajectory/synchronise.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::trajectory {

namespace {

constexpr std::size_t kMaxSyncAxes = 64;

// Duration of the planned move of `a` at cruise limit v (the planner's own figure).
Result<double> plannedDuration(const SyncAxis& a, double v, double T_default,
                               ProfileMode mode_default) {
  const double T = a.T.value_or(T_default);
  const ProfileMode mode = a.mode.value_or(mode_default);
  auto m = a.j_max ? planSCurveMove(a.distance, v, a.a_max, *a.j_max, T, mode)
                   : planMove(a.distance, v, a.a_max, T, mode);
  if (!m) return fail(m.error());
  return m->duration();
}

// Smallest v in (0, v_max] whose planned duration is <= target (the duration is non-increasing
// in v). Bisection on log v: 200 steps reach the double resolution of v.
Result<double> bisectVelocity(const SyncAxis& a, double target, double T, ProfileMode mode) {
  double hi = a.v_max;  // duration(hi) <= target (hi is the axis' own minimum time)
  double lo = hi;
  // Find lo with duration(lo) > target by halving.
  for (int i = 0; i < 2000; ++i) {
    lo *= 0.5;
    auto d = plannedDuration(a, lo, T, mode);
    if (!d) return fail(d.error());
    if (*d > target) break;
    hi = lo;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    const double m = (mid > lo && mid < hi) ? mid : 0.5 * (lo + hi);
    auto d = plannedDuration(a, m, T, mode);
    if (!d) return fail(d.error());
    (*d > target ? lo : hi) = m;
  }
  return hi;
}

}  // namespace

Result<void> SyncParams::validate() const {
  if (axes.empty() || axes.size() > kMaxSyncAxes) {
    return fail(ErrorCode::kInvalidArgument,
                "synchronise needs 1 … 64 axes, got " + std::to_string(axes.size()));
  }
  if (auto r = requirePositive("synchronise.T", T, "s"); !r) return r;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string p = "axes[" + std::to_string(i) + "].";
    const SyncAxis& a = axes[i];
    if (a.kind == SyncAxisKind::kFixedDuration) {
      if (auto r = requirePositive(p + "min_duration", a.min_duration, "s"); !r) return r;
      continue;
    }
    if (auto r = requireFinite(p + "distance", a.distance, ""); !r) return r;
    if (auto r = requirePositive(p + "v_max", a.v_max, ""); !r) return r;
    if (auto r = requirePositive(p + "a_max", a.a_max, ""); !r) return r;
    if (a.j_max) {
      if (auto r = requirePositive(p + "j_max", *a.j_max, ""); !r) return r;
    }
    if (a.T) {
      if (auto r = requirePositive(p + "T", *a.T, "s"); !r) return r;
    }
  }
  return {};
}

Result<double> stretchedTrapezoidVelocity(double distance, double v_max, double a_max,
                                          double duration) {
  if (auto r = requireFinite("distance", distance, ""); !r) return fail(r.error());
  if (auto r = requirePositive("v_max", v_max, ""); !r) return fail(r.error());
  if (auto r = requirePositive("a_max", a_max, ""); !r) return fail(r.error());
  if (auto r = requirePositive("duration", duration, "s"); !r) return fail(r.error());
  const double d = std::abs(distance);
  if (d == 0.0) return v_max;
  // Minimum-time duration: triangle 2·sqrt(d/a) when v_max is not reached, else d/v + v/a.
  const double v_peak = std::min(v_max, std::sqrt(a_max * d));
  const double t_min = d / v_peak + v_peak / a_max;
  if (duration < t_min * (1.0 - 1e-12)) {
    return fail(ErrorCode::kInfeasible, "duration " + formatNumber(duration) +
                                            " s is shorter than the minimum-time move " +
                                            formatNumber(t_min) + " s");
  }
  // v² − a·T·v + a·d = 0, the root with v² <= a·d; written without cancellation:
  // v = 2ad / (aT + sqrt(a²T² − 4ad)).
  const double aT = a_max * duration;
  const double disc = std::max(0.0, aT * aT - 4.0 * a_max * d);
  const double v = 2.0 * a_max * d / (aT + std::sqrt(disc));
  return std::min(v, v_max);
}

namespace {
// An axis' failure in the synchronisation: about a derived move (the stretched v_max), not a
// project field, so it names none.
Error axisFailure(const Error& e, std::size_t i) {
  Error out = e.withContext("axes[" + std::to_string(i) + "]");
  out.field.clear();
  return out;
}
}  // namespace

Result<SyncResult> synchronise(const SyncParams& params) {
  if (auto v = params.validate(); !v) return fail(v.error());
  SyncResult out;
  out.axes.resize(params.axes.size());
  bool any_move = false;
  for (std::size_t i = 0; i < params.axes.size(); ++i) {
    const SyncAxis& a = params.axes[i];
    SyncAxisResult& r = out.axes[i];
    r.v_max = a.v_max;
    r.a_max = a.a_max;
    r.j_max = a.j_max;
    if (a.kind == SyncAxisKind::kFixedDuration) {
      r.min_duration = a.min_duration;
    } else if (a.distance != 0.0) {
      auto d = plannedDuration(a, a.v_max, params.T, params.mode);
      if (!d) return fail(axisFailure(d.error(), i));
      r.min_duration = *d;
    }
    if (r.min_duration > 0.0) any_move = true;
    if (r.min_duration > out.move_time) {
      out.move_time = r.min_duration;
      out.slowest_axis = i;
    }
  }
  if (!any_move) {
    return fail(ErrorCode::kInvalidArgument,
                "every axis has distance 0: there is no move to synchronise");
  }
  for (std::size_t i = 0; i < params.axes.size(); ++i) {
    const SyncAxis& a = params.axes[i];
    SyncAxisResult& r = out.axes[i];
    r.slowest = i == out.slowest_axis;
    if (r.min_duration == 0.0) continue;  // at rest: nothing to stretch
    r.stretch_factor = out.move_time / r.min_duration;
    if (a.kind == SyncAxisKind::kFixedDuration) {
      r.duration = out.move_time;
      continue;
    }
    if (r.slowest) {
      r.duration = r.min_duration;
      continue;
    }
    if (!a.j_max && a.mode.value_or(params.mode) == ProfileMode::kExact) {
      auto v = stretchedTrapezoidVelocity(a.distance, a.v_max, a.a_max, out.move_time);
      if (!v) return fail(axisFailure(v.error(), i));
      r.v_max = *v;
    } else {
      auto v = bisectVelocity(a, out.move_time, params.T, params.mode);
      if (!v) return fail(axisFailure(v.error(), i));
      r.v_max = *v;
    }
    auto d = plannedDuration(a, r.v_max, params.T, params.mode);
    if (!d) return fail(axisFailure(d.error(), i));
    r.duration = *d;
  }
  return out;
}

}  // namespace flexteach::trajectory
