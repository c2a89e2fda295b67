#include "flexteach/trajectory/planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "scurve.hpp"

namespace flexteach::trajectory {

namespace {

using detail::ceilTol;

// Largest sample count a plan may have (memory guard: 1e8 samples are ~3 GB of series).
constexpr double kMaxSamples = 1e8;

// Appends the segments of one move. Positions are absolute; the deceleration phase is written
// relative to its end (p_end − A τ²/2 with τ the time to the end) through the segment of
// "reversed" form, so the final position is exact.
void appendMove(detail::Builder& b, const MoveProfile& m, double p_start, double T,
                ProfileMode mode) {
  if (m.kind == ProfileKind::kEmpty) return;
  const double s = m.distance > 0 ? 1.0 : -1.0;
  const double A = s * m.acceleration;
  const double vp = s * m.peak_velocity;
  const double t0 = m.t_start;
  double t1, t2, t3;
  if (mode == ProfileMode::kGrid) {
    // Integer multiples of T, computed as products so that sample times match exactly.
    const double n0 = std::round(t0 / T);
    const double na = std::round(m.t_a / T);
    const double nc = std::round(m.t_c / T);
    t1 = (n0 + na) * T;
    t2 = (n0 + na + nc) * T;
    t3 = (n0 + 2 * na + nc) * T;
  } else {
    t1 = t0 + m.t_a;
    t2 = t1 + m.t_c;
    t3 = t2 + m.t_a;
  }
  const double p_end = p_start + m.distance;
  const double p1 = p_start + 0.5 * A * m.t_a * m.t_a;
  const double p2 = p_end - 0.5 * A * m.t_a * m.t_a;
  b.add(t0, t1, p_start, 0.0, A);
  b.add(t1, t2, p1, vp, 0.0);
  b.add(t2, t3, p2, vp, -A);
}

}  // namespace

std::string_view profileKindName(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::kEmpty:
      return "empty";
    case ProfileKind::kTriangle:
      return "triangle";
    case ProfileKind::kTrapezoid:
      return "trapezoid";
    case ProfileKind::kSCurve:
      return "s-curve";
  }
  return "empty";
}

PiecewisePolynomial::PiecewisePolynomial(std::vector<Segment> segments, double final_position)
    : segments_(std::move(segments)), final_position_(final_position) {}

State PiecewisePolynomial::evaluate(double t) const {
  if (segments_.empty() || t < segments_.front().t0) {
    return State{segments_.empty() ? final_position_ : segments_.front().p0, 0.0, 0.0};
  }
  if (t >= segments_.back().t1) return State{final_position_, 0.0, 0.0};
  // Segments are sorted and contiguous: binary search for the one holding t.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double x, const Segment& s) { return x < s.t1; });
  const Segment& s = *it;
  if (t < s.t0) return State{s.p0, 0.0, 0.0};  // in a dwell between two moves
  const double tau = t - s.t0;
  const double rest = s.t1 - t;
  const double v = s.v0 + tau * (s.a + 0.5 * s.j * tau);
  const double a = s.a + s.j * tau;
  double p;
  if (tau <= rest) {
    p = s.p0 + tau * (s.v0 + tau * (0.5 * s.a + tau * (s.j / 6.0)));
  } else {
    // From the end of the segment: the position there is the next segment's start (or the
    // final position), so the samples near a rest are not polluted by the segment's length.
    const std::size_t idx = static_cast<std::size_t>(it - segments_.begin());
    const double p_end = idx + 1 < segments_.size() ? segments_[idx + 1].p0 : final_position_;
    const double len = s.t1 - s.t0;
    const double v_end = s.v0 + len * (s.a + 0.5 * s.j * len);
    const double a_end = s.a + s.j * len;
    p = p_end - rest * (v_end - rest * (0.5 * a_end - rest * (s.j / 6.0)));
  }
  return State{p, v, a, s.j};
}

bool PiecewisePolynomial::hasJerk() const {
  return std::any_of(segments_.begin(), segments_.end(),
                     [](const Segment& s) { return s.j != 0.0; });
}

std::vector<Switch> PiecewisePolynomial::switches() const {
  std::vector<Switch> out;
  // The acceleration at the end of the previous segment and the magnitude of that segment's
  // acceleration: within an S-curve the acceleration is continuous, and a jump below 1e-12 of
  // it is the rounding of a_end = a + j·(t1 − t0) (dropped, not a switch).
  double a_prev = 0.0, j_prev = 0.0, a_scale = 0.0;
  auto push = [&out, &a_scale](double t, double da, double dj, double scale) {
    if (std::abs(da) <= 1e-12 * std::max(scale, a_scale)) da = 0.0;
    if (da == 0.0 && dj == 0.0) return;
    if (!out.empty() && out.back().t == t) {
      out.back().delta_a += da;
      out.back().delta_j += dj;
      if (out.back().delta_a == 0.0 && out.back().delta_j == 0.0) out.pop_back();
    } else {
      out.push_back(Switch{t, da, dj});
    }
  };
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    // A gap between segments (a dwell) is a rest with zero acceleration and jerk.
    if (i > 0 && segments_[i - 1].t1 < s.t0) {
      push(segments_[i - 1].t1, -a_prev, -j_prev, 0.0);
      a_prev = j_prev = a_scale = 0.0;
    }
    const double a_end = s.a + s.j * (s.t1 - s.t0);
    push(s.t0, s.a - a_prev, s.j - j_prev, std::max(std::abs(s.a), std::abs(a_end)));
    a_prev = a_end;
    j_prev = s.j;
    a_scale = std::max(std::abs(s.a), std::abs(a_end));
  }
  if (!segments_.empty()) push(segments_.back().t1, -a_prev, -j_prev, 0.0);
  return out;
}

Result<MoveProfile> planMove(double distance, double v_max, double a_max, double T,
                             ProfileMode mode) {
  if (auto r = requireFinite("distance", distance, "rad"); !r) return fail(r.error());
  if (auto r = requirePositive("v_max", v_max, "rad/s"); !r) return fail(r.error());
  if (auto r = requirePositive("a_max", a_max, "rad/s²"); !r) return fail(r.error());
  if (auto r = requirePositive("T", T, "s"); !r) return fail(r.error());
  MoveProfile m;
  m.distance = distance;
  const double d = std::abs(distance);
  if (d == 0.0) return m;
  double t_a, t_c;
  if (d >= v_max * v_max / a_max) {
    m.kind = ProfileKind::kTrapezoid;
    t_a = v_max / a_max;
    t_c = std::max(0.0, d / v_max - t_a);
    m.acceleration = a_max;
    m.peak_velocity = v_max;
  } else {
    m.kind = ProfileKind::kTriangle;
    t_a = std::sqrt(d / a_max);
    t_c = 0.0;
    m.acceleration = a_max;
    m.peak_velocity = a_max * t_a;
  }
  if (mode == ProfileMode::kExact) {
    m.t_a = t_a;
    m.t_c = t_c;
    return m;
  }
  // Grid: whole periods, then lower v and A so that D is met exactly and the limits still hold.
  double na = std::max(1.0, ceilTol(t_a / T));
  double nc = t_c > 0 ? std::max(0.0, ceilTol(t_c / T)) : 0.0;
  for (int guard = 0; guard < 8; ++guard) {
    const double vp = d / ((na + nc) * T);
    const double A = vp / (na * T);
    const bool v_ok = vp <= v_max * (1 + 1e-13);
    const bool a_ok = A <= a_max * (1 + 1e-13);
    if (v_ok && a_ok) {
      m.t_a = na * T;
      m.t_c = nc * T;
      m.acceleration = A;
      m.peak_velocity = vp;
      if (nc == 0) m.kind = ProfileKind::kTriangle;
      return m;
    }
    if (!a_ok) na += 1;
    if (!v_ok) nc += 1;
  }
  return fail(ErrorCode::kInternal, "grid planning did not meet the limits for distance " +
                                        formatNumber(distance) + " rad");
}

PiecewisePolynomial exactMoveShape(const MoveProfile& m, double p_start) {
  detail::Builder b;
  if (m.kind == ProfileKind::kSCurve) {
    detail::appendSCurveMove(b, m, p_start, 1.0, ProfileMode::kExact);
  } else {
    appendMove(b, m, p_start, 1.0, ProfileMode::kExact);
  }
  return PiecewisePolynomial(std::move(b.segments), p_start + m.distance);
}

void sampleTrajectory(const Trajectory& r, std::size_t k0, std::size_t k1, double* t, double* pos,
                      double* vel, double* acc) {
  const std::size_t n = r.motion_samples;
  const double final_position = r.exact.finalPosition();
  for (std::size_t k = k0; k < k1; ++k) {
    const std::size_t i = k - k0;
    const double tk = static_cast<double>(k) * r.T;
    if (t) t[i] = tk;
    State s{final_position, 0.0, 0.0, 0.0};
    if (k < n) s = r.exact.evaluate(tk);
    if (pos) pos[i] = s.pos;
    if (vel) vel[i] = s.vel;
    if (acc) acc[i] = s.acc;
  }
}

Result<Trajectory> planTrajectory(const MotionParams& params, bool sample) {
  if (auto r = params.validate(); !r) return fail(r.error());
  const double T = params.T;
  std::vector<MoveSpec> specs = params.moves;
  if (specs.empty()) specs.push_back(MoveSpec{params.distance, {}, {}, 0.0, {}});

  Trajectory out;
  out.T = T;
  detail::Builder builder;
  double t = 0.0, p = 0.0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const MoveSpec& spec = specs[i];
    const double v_max = spec.v_max.value_or(params.v_max);
    const double a_max = spec.a_max.value_or(params.a_max);
    const std::optional<double> j_max = spec.j_max ? spec.j_max : params.j_max;
    auto move = j_max ? planSCurveMove(spec.distance, v_max, a_max, *j_max, T, params.profile)
                      : planMove(spec.distance, v_max, a_max, T, params.profile);
    if (!move) return fail(move.error().withContext("motion.moves[" + std::to_string(i) + "]"));
    move->t_start = t;
    if (move->kind == ProfileKind::kSCurve) {
      detail::appendSCurveMove(builder, *move, p, T, params.profile);
    } else {
      appendMove(builder, *move, p, T, params.profile);
    }
    out.peak_velocity = std::max(out.peak_velocity, move->peak_velocity);
    out.peak_acceleration = std::max(out.peak_acceleration,
                                     move->kind == ProfileKind::kEmpty ? 0.0 : move->acceleration);
    out.peak_jerk = std::max(out.peak_jerk, move->jerk);
    auto rank = [](ProfileKind k) {
      return k == ProfileKind::kSCurve      ? 3
             : k == ProfileKind::kTrapezoid ? 2
             : k == ProfileKind::kTriangle  ? 1
                                            : 0;
    };
    if (rank(move->kind) > rank(out.kind)) out.kind = move->kind;
    p += spec.distance;
    t += move->duration();
    const bool last = i + 1 == specs.size();
    if (!last) t += params.profile == ProfileMode::kGrid ? ceilTol(spec.dwell / T) * T : spec.dwell;
    out.moves.push_back(*move);
  }
  const double final_position = p;
  if (params.profile == ProfileMode::kGrid) t = std::round(t / T) * T;
  out.move_time = builder.segments.empty() ? 0.0 : builder.segments.back().t1;
  out.exact = PiecewiseQuadratic(std::move(builder.segments), final_position);

  if (out.move_time > 0 && T >= out.move_time) {
    return failAt(ErrorCode::kInfeasible, "motion.T",
                  "motion.T must be shorter than the move (" + formatNumber(out.move_time) +
                      " s), got " + formatNumber(T) + " s");
  }
  const double n_motion = out.move_time > 0 ? ceilTol(out.move_time / T) : 0.0;
  const double n_extra = ceilTol(params.settle_time / T);
  if (n_motion + n_extra + 1 > kMaxSamples) {
    return failAt(ErrorCode::kInfeasible, "motion.T",
                  "motion.T = " + formatNumber(T) + " s gives " +
                      formatNumber(n_motion + n_extra + 1) +
                      " samples for this move and settle time; at most 1e+08 are allowed");
  }
  out.motion_samples = static_cast<std::size_t>(n_motion);
  out.sample_count = static_cast<std::size_t>(n_motion + n_extra) + 1;
  if (!sample) return out;
  const auto total = static_cast<Eigen::Index>(out.sample_count);
  out.t.resize(total);
  out.pos.resize(total);
  out.vel.resize(total);
  out.acc.resize(total);
  sampleTrajectory(out, 0, out.sample_count, out.t.data(), out.pos.data(), out.vel.data(),
                   out.acc.data());
  return out;
}

}  // namespace flexteach::trajectory
