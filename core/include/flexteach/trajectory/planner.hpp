#pragma once
// Minimum-time rest-to-rest objective trajectories under |v| <= v_max, |a| <= a_max
// (P1 eq. 1–3, 9–10; DESIGN.md §3), and sequences of such moves.
//
// Accuracy: the exact piecewise-quadratic description is exact in real arithmetic; samples are
// evaluated from segment formulas (never from the sum of ramps), so the error of a sample is a
// few ulps of max(|D|, v·t). Limits hold to 1e-12 relative; in grid mode the final position is
// reached exactly (bit for bit) at the last motion sample.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::trajectory {

enum class ProfileKind { kEmpty, kTriangle, kTrapezoid };
std::string_view profileKindName(ProfileKind kind);

// An acceleration jump Δa at time t: r(t) = Σ_j Δa_j (t − t_j)₊² / 2 (for reasoning only; the
// planner never evaluates r from this sum).
struct Switch {
  double t = 0.0;        // s
  double delta_a = 0.0;  // rad/s²
};

// r(t) = p0 + v0 (t − t0) + a (t − t0)² / 2 on [t0, t1).
struct Segment {
  double t0 = 0.0, t1 = 0.0;  // s
  double p0 = 0.0;            // rad
  double v0 = 0.0;            // rad/s
  double a = 0.0;             // rad/s²
};

struct State {
  double pos = 0.0;  // rad
  double vel = 0.0;  // rad/s
  double acc = 0.0;  // rad/s², right-continuous at a switch
};

// Exact description of the objective: contiguous segments from t = 0; after the last segment
// the trajectory rests at `final_position`.
class PiecewiseQuadratic {
 public:
  PiecewiseQuadratic() = default;
  PiecewiseQuadratic(std::vector<Segment> segments, double final_position);

  [[nodiscard]] State evaluate(double t) const;
  // Acceleration jumps, merged where segments meet with equal times; zero jumps are dropped.
  [[nodiscard]] std::vector<Switch> switches() const;
  [[nodiscard]] const std::vector<Segment>& segments() const { return segments_; }
  [[nodiscard]] double endTime() const { return segments_.empty() ? 0.0 : segments_.back().t1; }
  [[nodiscard]] double finalPosition() const { return final_position_; }

 private:
  std::vector<Segment> segments_;
  double final_position_ = 0.0;
};

// One planned move (starting at rest at t_start, position p_start).
struct MoveProfile {
  ProfileKind kind = ProfileKind::kEmpty;
  double distance = 0.0;        // rad, signed
  double t_start = 0.0;         // s
  double t_a = 0.0, t_c = 0.0;  // s, acceleration (= deceleration) and cruise durations
  double acceleration = 0.0;    // rad/s², magnitude used (<= a_max)
  double peak_velocity = 0.0;   // rad/s, magnitude reached (<= v_max)
  [[nodiscard]] double duration() const { return 2.0 * t_a + t_c; }
};

// Plans one move of signed distance `distance`. In grid mode the phase durations are whole
// multiples of T. Errors: non-finite or non-positive limits/period (kInvalidArgument).
Result<MoveProfile> planMove(double distance, double v_max, double a_max, double T,
                             ProfileMode mode);

struct Trajectory {
  double T = 0.0;                          // s
  PiecewiseQuadratic exact;                // the continuous objective
  std::vector<MoveProfile> moves;          // with their start times
  ProfileKind kind = ProfileKind::kEmpty;  // of the single move; trapezoid if any move is one
  double move_time = 0.0;                  // s, end of the last move
  std::size_t motion_samples = 0;          // N: first sample index with the motion finished
  Eigen::VectorXd t, pos, vel, acc;        // samples k = 0 … N + N_extra at t = kT
  double peak_velocity = 0.0;              // rad/s, max |ṙ| of the exact profile
  double peak_acceleration = 0.0;          // rad/s², max |r̈|
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(t.size()); }
  [[nodiscard]] std::vector<Switch> switches() const { return exact.switches(); }
};

// Plans the whole motion (one move, or the sequence in params.moves with dwells) and samples it.
// Errors: those of MotionParams::validate(), and kInfeasible when the sample count would exceed
// 1e8 (a period far too small for the move).
Result<Trajectory> planTrajectory(const MotionParams& params);

}  // namespace flexteach::trajectory
