#pragma once
// Minimum-time rest-to-rest objective trajectories under |v| <= v_max, |a| <= a_max
// (P1 eq. 1–3, 9–10; docs/design.md §3), optionally also |j| <= j_max (the 7-phase S-curve, the
// double-S of Biagiotti & Melchiorri §3.4 with rest at both ends), and sequences of such moves.
//
// Accuracy: the exact piecewise-polynomial description is exact in real arithmetic; samples are
// evaluated from segment formulas (never from the sum of ramps), so the error of a sample is a
// few ulps of max(|D|, v·t). Limits hold to 1e-12 relative; in grid mode the final position is
// reached exactly (bit for bit) at the last motion sample.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::trajectory {

// kSCurve: jerk-limited (j_max set), whichever of its degenerate cases; see MoveProfile::t_j.
enum class ProfileKind { kEmpty, kTriangle, kTrapezoid, kSCurve };
std::string_view profileKindName(ProfileKind kind);

// An acceleration jump Δa and a jerk jump Δj at time t:
//   r(t) = Σ_j Δa_j (t − t_j)₊² / 2 + Σ_j Δj_j (t − t_j)₊³ / 6
// (for reasoning only; the planner never evaluates r from this sum). Quadratic profiles have
// delta_j = 0 everywhere; S-curves have delta_a = 0 everywhere (their acceleration is continuous).
struct Switch {
  double t = 0.0;        // s
  double delta_a = 0.0;  // rad/s²
  double delta_j = 0.0;  // rad/s³
};

// r(t) = p0 + v0 τ + a τ² / 2 + j τ³ / 6, τ = t − t0, on [t0, t1).
struct Segment {
  double t0 = 0.0, t1 = 0.0;  // s
  double p0 = 0.0;            // rad
  double v0 = 0.0;            // rad/s
  double a = 0.0;             // rad/s², at t0
  double j = 0.0;             // rad/s³
};

struct State {
  double pos = 0.0;   // rad
  double vel = 0.0;   // rad/s
  double acc = 0.0;   // rad/s², right-continuous at a switch
  double jerk = 0.0;  // rad/s³, right-continuous at a switch
};

// Exact description of the objective: contiguous piecewise-cubic segments from t = 0; after the
// last segment the trajectory rests at `final_position`.
class PiecewisePolynomial {
 public:
  PiecewisePolynomial() = default;
  PiecewisePolynomial(std::vector<Segment> segments, double final_position);

  // Exact for cubic segments; positions are evaluated from the nearer end of the segment.
  [[nodiscard]] State evaluate(double t) const;
  // Acceleration and jerk jumps, merged where segments meet with equal times; instants where
  // both jumps are zero are dropped.
  [[nodiscard]] std::vector<Switch> switches() const;
  // True when some segment has a non-zero jerk (the profile is not piecewise quadratic).
  [[nodiscard]] bool hasJerk() const;
  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }
  [[nodiscard]] double endTime() const { return segments_.empty() ? 0.0 : segments_.back().t1; }
  [[nodiscard]] double finalPosition() const { return final_position_; }

 private:
  std::vector<Segment> segments_;
  double final_position_ = 0.0;
};
// The historical name: every profile used to be piecewise quadratic.
using PiecewiseQuadratic = PiecewisePolynomial;

// One planned move (starting at rest at t_start, position p_start).
struct MoveProfile {
  ProfileKind kind = ProfileKind::kEmpty;
  double distance = 0.0;        // rad, signed
  double t_start = 0.0;         // s
  double t_a = 0.0, t_c = 0.0;  // s, acceleration (= deceleration) and cruise durations
  double acceleration = 0.0;    // rad/s², magnitude used (<= a_max)
  double peak_velocity = 0.0;   // rad/s, magnitude reached (<= v_max)
  // S-curve only: each of the four jerk phases lasts t_j; the constant-acceleration phase
  // lasts t_a − 2 t_j (0 when a_max is not reached), the cruise t_c (0 when v_max is not).
  double t_j = 0.0;   // s
  double jerk = 0.0;  // rad/s³, magnitude used (<= j_max); 0 for quadratic profiles
  [[nodiscard]] double duration() const { return 2.0 * t_a + t_c; }
};

// Plans one move of signed distance `distance`. In grid mode the phase durations are whole
// multiples of T. Errors: non-finite or non-positive limits/period (kInvalidArgument).
Result<MoveProfile> planMove(double distance, double v_max, double a_max, double T,
                             ProfileMode mode);

// The time-optimal rest-to-rest S-curve under |v| <= v_max, |a| <= a_max, |j| <= j_max
// (kind kSCurve), with its degenerate cases: a_max not reached (t_a = 2 t_j), v_max not
// reached (t_c = 0), or both. Exact mode: duration exact to a few ulps. Grid mode: t_j,
// t_a − 2 t_j and t_c rounded up to whole periods and v, a, j lowered so the limits still hold
// (to 1e-13 relative) and the distance is met exactly. Errors: non-finite distance, non-finite
// or non-positive limits or period (kInvalidArgument, naming the field).
Result<MoveProfile> planSCurveMove(double distance, double v_max, double a_max, double j_max,
                                   double T, ProfileMode mode);

// The exact-mode shape of one planned move (quadratic or S-curve), starting at rest at
// (m.t_start, p_start) and ending at rest at p_start + m.distance: the segments planTrajectory
// would write for it, without sampling.
PiecewisePolynomial exactMoveShape(const MoveProfile& m, double p_start);

struct Trajectory {
  double T = 0.0;                  // s
  PiecewiseQuadratic exact;        // the continuous objective
  std::vector<MoveProfile> moves;  // with their start times
  // Of the single move; for a sequence: s-curve if any move is one, else trapezoid if any is.
  ProfileKind kind = ProfileKind::kEmpty;
  double move_time = 0.0;            // s, end of the last move
  std::size_t motion_samples = 0;    // N: first sample index with the motion finished
  Eigen::VectorXd t, pos, vel, acc;  // samples k = 0 … N + N_extra at t = kT (empty: unsampled)
  std::size_t sample_count = 0;      // N + N_extra + 1, also when the samples are not stored
  double peak_velocity = 0.0;        // rad/s, max |ṙ| of the exact profile
  double peak_acceleration = 0.0;    // rad/s², max |r̈|
  double peak_jerk = 0.0;            // rad/s³, max |r⃛| (0 for quadratic profiles)
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(t.size()); }
  [[nodiscard]] std::vector<Switch> switches() const { return exact.switches(); }
};

// Plans the whole motion (one move, or the sequence in params.moves with dwells) and samples it.
// A move is an S-curve when its j_max (MoveSpec::j_max, else MotionParams::j_max) is set.
// Errors: those of MotionParams::validate(), and kInfeasible when the sample count would exceed
// 1e8 (a period far too small for the move).
// `sample` false: t, pos, vel, acc stay empty (sample_count is set): for a caller that samples
// the objective in chunks with sampleTrajectory and must not hold 32 B per sample.
Result<Trajectory> planTrajectory(const MotionParams& params, bool sample = true);

// Samples k0 <= k < k1 of a planned trajectory (k1 <= r.sample_count), the values
// planTrajectory stores, bit for bit: t[k − k0] = kT, pos, vel, acc (rad, rad/s, rad/s²).
// A null pointer skips that series.
void sampleTrajectory(const Trajectory& r, std::size_t k0, std::size_t k1, double* t, double* pos,
                      double* vel, double* acc);

}  // namespace flexteach::trajectory
