#include "flexteach/trajectory/planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::trajectory {

namespace {

// A sample within this fraction of a period of an instant counts as on it (DESIGN.md §3).
constexpr double kGridTolerance = 1e-9;
// Largest sample count a plan may have (memory guard: 1e8 samples are ~3 GB of series).
constexpr double kMaxSamples = 1e8;

// ceil(x) that treats x within kGridTolerance above an integer as that integer.
double ceilTol(double x) { return std::ceil(x - kGridTolerance); }

// Builder of contiguous segments; evaluates positions from the nearer end of each segment.
struct Builder {
  std::vector<Segment> segments;
  void add(double t0, double t1, double p0, double v0, double a) {
    if (t1 > t0) segments.push_back(Segment{t0, t1, p0, v0, a});
  }
};

// Appends the segments of one move. Positions are absolute; the deceleration phase is written
// relative to its end (p_end − A τ²/2 with τ the time to the end) through the segment of
// "reversed" form, so the final position is exact.
void appendMove(Builder& b, const MoveProfile& m, double p_start, double T, ProfileMode mode) {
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
  }
  return "empty";
}

PiecewiseQuadratic::PiecewiseQuadratic(std::vector<Segment> segments, double final_position)
    : segments_(std::move(segments)), final_position_(final_position) {}

State PiecewiseQuadratic::evaluate(double t) const {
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
  const double v = s.v0 + s.a * tau;
  double p;
  if (tau <= rest) {
    p = s.p0 + tau * (s.v0 + 0.5 * s.a * tau);
  } else {
    // From the end of the segment: the position there is the next segment's start (or the
    // final position), so the samples near a rest are not polluted by the segment's length.
    const std::size_t idx = static_cast<std::size_t>(it - segments_.begin());
    const double p_end = idx + 1 < segments_.size() ? segments_[idx + 1].p0 : final_position_;
    const double v_end = s.v0 + s.a * (s.t1 - s.t0);
    p = p_end - rest * (v_end - 0.5 * s.a * rest);
  }
  return State{p, v, s.a};
}

std::vector<Switch> PiecewiseQuadratic::switches() const {
  std::vector<Switch> out;
  double a_prev = 0.0;
  auto push = [&out](double t, double da) {
    if (da == 0.0) return;
    if (!out.empty() && out.back().t == t) {
      out.back().delta_a += da;
      if (out.back().delta_a == 0.0) out.pop_back();
    } else {
      out.push_back(Switch{t, da});
    }
  };
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    // A gap between segments (a dwell) is a rest with zero acceleration.
    if (i > 0 && segments_[i - 1].t1 < s.t0) {
      push(segments_[i - 1].t1, -a_prev);
      a_prev = 0.0;
    }
    push(s.t0, s.a - a_prev);
    a_prev = s.a;
  }
  if (!segments_.empty()) push(segments_.back().t1, -a_prev);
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

Result<Trajectory> planTrajectory(const MotionParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  const double T = params.T;
  std::vector<MoveSpec> specs = params.moves;
  if (specs.empty()) specs.push_back(MoveSpec{params.distance, {}, {}, 0.0});

  Trajectory out;
  out.T = T;
  Builder builder;
  double t = 0.0, p = 0.0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const MoveSpec& spec = specs[i];
    auto move = planMove(spec.distance, spec.v_max.value_or(params.v_max),
                         spec.a_max.value_or(params.a_max), T, params.profile);
    if (!move) return fail(move.error().withContext("motion.moves[" + std::to_string(i) + "]"));
    move->t_start = t;
    appendMove(builder, *move, p, T, params.profile);
    out.peak_velocity = std::max(out.peak_velocity, move->peak_velocity);
    out.peak_acceleration = std::max(out.peak_acceleration,
                                     move->kind == ProfileKind::kEmpty ? 0.0 : move->acceleration);
    if (move->kind == ProfileKind::kTrapezoid) out.kind = ProfileKind::kTrapezoid;
    if (move->kind == ProfileKind::kTriangle && out.kind == ProfileKind::kEmpty) {
      out.kind = ProfileKind::kTriangle;
    }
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
    return fail(ErrorCode::kInfeasible, "motion.T must be shorter than the move (" +
                                            formatNumber(out.move_time) + " s), got " +
                                            formatNumber(T) + " s");
  }
  const double n_motion = out.move_time > 0 ? ceilTol(out.move_time / T) : 0.0;
  const double n_extra = ceilTol(params.settle_time / T);
  if (n_motion + n_extra + 1 > kMaxSamples) {
    return fail(ErrorCode::kInfeasible,
                "motion.T = " + formatNumber(T) + " s gives " +
                    formatNumber(n_motion + n_extra + 1) +
                    " samples for this move and settle time; at most 1e+08 are allowed");
  }
  const auto n = static_cast<Eigen::Index>(n_motion);
  const auto total = static_cast<Eigen::Index>(n_motion + n_extra) + 1;
  out.motion_samples = static_cast<std::size_t>(n);
  out.t.resize(total);
  out.pos.resize(total);
  out.vel.resize(total);
  out.acc.resize(total);
  for (Eigen::Index k = 0; k < total; ++k) {
    const double tk = static_cast<double>(k) * T;
    out.t[k] = tk;
    if (k >= n) {
      out.pos[k] = final_position;
      out.vel[k] = 0.0;
      out.acc[k] = 0.0;
    } else {
      const State s = out.exact.evaluate(tk);
      out.pos[k] = s.pos;
      out.vel[k] = s.vel;
      out.acc[k] = s.acc;
    }
  }
  return out;
}

}  // namespace flexteach::trajectory
