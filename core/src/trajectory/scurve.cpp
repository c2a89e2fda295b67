// The jerk-limited (S-curve) objective: the time-optimal rest-to-rest double-S profile under
// |v| <= v_max, |a| <= a_max, |j| <= j_max (Biagiotti & Melchiorri, "Trajectory Planning for
// Automatic Machines and Robots", §3.4, with v0 = v1 = 0). Seven phases: jerk +J for t_j,
// constant acceleration A for t_a − 2 t_j, jerk −J for t_j, cruise at V for t_c, and the mirror
// image. With D = |distance|:
//   a_max reached on the way to v_max iff v_max j_max >= a_max²: t_j = a_max/j_max,
//     t_a = t_j + v_max/a_max; else t_j = √(v_max/j_max), t_a = 2 t_j;
//   v_max reached iff D >= v_max t_a (then t_c = D/v_max − t_a);
//   else a_max reached iff D >= 2 a_max³/j_max²: t_j = a_max/j_max,
//     t_a = (t_j + √(t_j² + 4D/a_max))/2, V = a_max (t_a − t_j);
//   else t_j = ∛(D/(2 j_max)), t_a = 2 t_j, A = j_max t_j, V = j_max t_j².
#include <algorithm>
#include <cmath>

#include "flexteach/common/validate.hpp"
#include "scurve.hpp"

namespace flexteach::trajectory {

namespace {
// Relative slack of the grid-mode limit checks (the lowered limits are quotients of products).
constexpr double kGridLimitSlack = 1e-13;
}  // namespace

Result<MoveProfile> planSCurveMove(double distance, double v_max, double a_max, double j_max,
                                   double T, ProfileMode mode) {
  if (auto r = requireFinite("distance", distance, "rad"); !r) return fail(r.error());
  if (auto r = requirePositive("v_max", v_max, "rad/s"); !r) return fail(r.error());
  if (auto r = requirePositive("a_max", a_max, "rad/s²"); !r) return fail(r.error());
  if (auto r = requirePositive("j_max", j_max, "rad/s³"); !r) return fail(r.error());
  if (auto r = requirePositive("T", T, "s"); !r) return fail(r.error());
  MoveProfile m;
  m.distance = distance;
  const double d = std::abs(distance);
  if (d == 0.0) return m;
  m.kind = ProfileKind::kSCurve;
  const double V = v_max, A = a_max, J = j_max;
  const double aj = A / J;  // s, the jerk time that reaches a_max
  // The acceleration phase that reaches v_max (from rest).
  const bool a_on_way_to_v = V / A >= aj;  // V J >= A², without overflow
  const double tj_v = a_on_way_to_v ? aj : std::sqrt(V / J);
  const double ta_v = a_on_way_to_v ? aj + V / A : 2.0 * tj_v;
  double tj, ta, tc, a_lim, v_lim;
  if (d >= V * ta_v) {
    tj = tj_v;
    ta = ta_v;
    tc = std::max(0.0, d / V - ta);
    a_lim = a_on_way_to_v ? A : J * tj;
    v_lim = V;
  } else if (d >= 2.0 * A * aj * aj) {
    tj = aj;
    ta = 0.5 * (tj + std::sqrt(tj * tj + 4.0 * d / A));
    tc = 0.0;
    a_lim = A;
    v_lim = A * (ta - tj);
  } else {
    tj = std::cbrt(d / (2.0 * J));
    ta = 2.0 * tj;
    tc = 0.0;
    a_lim = J * tj;
    v_lim = J * tj * tj;
  }
  if (mode == ProfileMode::kExact) {
    m.t_j = tj;
    m.t_a = ta;
    m.t_c = tc;
    m.jerk = J;
    m.acceleration = a_lim;
    m.peak_velocity = v_lim;
    return m;
  }
  // Grid: whole periods for each phase, then the one profile of that shape that covers D:
  // D = V' (t_a + t_c), V' = A' (t_a − t_j), A' = J' t_j. Every factor only grew, so the lowered
  // J', A', V' stay within the limits; the loop only absorbs the tolerance of ceilTol.
  double nj = std::max(1.0, detail::ceilTol(tj / T));
  double na = std::max(0.0, detail::ceilTol((ta - 2.0 * tj) / T));
  double nc = tc > 0 ? std::max(0.0, detail::ceilTol(tc / T)) : 0.0;
  for (int guard = 0; guard < 8; ++guard) {
    const double Tj = nj * T, Ta = (2.0 * nj + na) * T, Tc = nc * T;
    const double vp = d / (Ta + Tc);
    const double ap = vp / (Ta - Tj);
    const double jp = ap / Tj;
    const bool j_ok = jp <= J * (1 + kGridLimitSlack);
    const bool a_ok = ap <= A * (1 + kGridLimitSlack);
    const bool v_ok = vp <= V * (1 + kGridLimitSlack);
    if (j_ok && a_ok && v_ok) {
      m.t_j = Tj;
      m.t_a = Ta;
      m.t_c = Tc;
      m.jerk = jp;
      m.acceleration = ap;
      m.peak_velocity = vp;
      return m;
    }
    if (!j_ok) nj += 1;
    if (!a_ok) na += 1;
    if (!v_ok) nc += 1;
  }
  return fail(ErrorCode::kInternal, "grid S-curve planning did not meet the limits for distance " +
                                        formatNumber(distance) + " rad");
}

namespace detail {

void appendSCurveMove(Builder& b, const MoveProfile& m, double p_start, double T,
                      ProfileMode mode) {
  if (m.kind != ProfileKind::kSCurve) return;
  const double s = m.distance > 0 ? 1.0 : -1.0;
  const double J = m.jerk, A = m.acceleration, V = m.peak_velocity;
  const double tj = m.t_j, ta = m.t_a, tc = m.t_c;
  // Phase boundaries t[0] … t[7].
  double t[8];
  if (mode == ProfileMode::kGrid) {
    // Integer multiples of T, computed as products so that sample times match exactly.
    const double n0 = std::round(m.t_start / T);
    const double nj = std::round(tj / T), na = std::round(ta / T), nc = std::round(tc / T);
    const double n[8] = {0, nj, na - nj, na, na + nc, na + nc + nj, 2 * na + nc - nj, 2 * na + nc};
    for (int i = 0; i < 8; ++i) t[i] = (n0 + n[i]) * T;
  } else {
    const double t0 = m.t_start;
    t[0] = t0;
    t[1] = t0 + tj;
    t[2] = t0 + (ta - tj);
    t[3] = t0 + ta;
    t[4] = t[3] + tc;
    t[5] = t[4] + tj;
    t[6] = t[4] + (ta - tj);
    t[7] = t[4] + ta;
  }
  // The acceleration phase relative to its start, from rest: at t_j, at t_a − t_j, at t_a.
  const double p1 = J * tj * tj * tj / 6.0, v1 = 0.5 * J * tj * tj;
  const double p3 = 0.5 * V * ta;  // the velocity is symmetric about the phase's midpoint
  const double p2 = p3 - V * tj + J * tj * tj * tj / 6.0, v2 = V - v1;
  const double p_end = p_start + m.distance;
  b.add(t[0], t[1], p_start, 0.0, 0.0, s * J);
  b.add(t[1], t[2], p_start + s * p1, s * v1, s * A, 0.0);
  b.add(t[2], t[3], p_start + s * p2, s * v2, s * A, -s * J);
  b.add(t[3], t[4], p_start + s * p3, s * V, 0.0, 0.0);
  b.add(t[4], t[5], p_end - s * p3, s * V, 0.0, -s * J);
  b.add(t[5], t[6], p_end - s * p2, s * v2, -s * A, 0.0);
  b.add(t[6], t[7], p_end - s * p1, s * v1, -s * A, s * J);
}

}  // namespace detail

}  // namespace flexteach::trajectory
