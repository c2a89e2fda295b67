#pragma once
// Automatic choice of the filter pole γ of H = γ⁴/(s+γ)⁴ under the drive's limits (issue 9).
// P1 §4.1 leaves γ open and warns that a large γ drives the servo into saturation: the load
// settles sooner as γ grows, while the taught data's and the motor's peaks (torque above all)
// grow with it. tuneGamma() scans γ on a log grid, runs the whole belt pipeline (runBelt) at every
// point, and picks the γ whose compensated load settles first to the tolerance among the points
// whose taught data and simulated motor stay within every limit; it then refines around that
// point (the feasibility boundary by bisection, an interior minimum by golden section). Every
// figure it reports, the recommendation included, comes from a full simulated run, so the
// recommended γ never violates a limit on the simulation (not only on a prediction). The curves
// need not be monotone: the scan brackets, the refinement only ever replaces the best point by
// a better simulated one. Each run lasts at least 30/γ after the move (H settles to 1e-9), longer
// than the project's settle_time when γ is small.
//
// maxLimits() answers the converse question for a given γ: the largest a_max (at the project's
// v_max) and the largest v_max (at the project's a_max) whose runs still fit every limit.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::pipeline {

// Called from a worker thread with (points done, points planned); the count may grow during
// refinement. Must be cheap and thread-safe.
using StudyProgress = std::function<void(int done, int total)>;

// The limits a run must meet. Velocity, acceleration and torque default to the project's
// motion.motor_limits; torque rate and spike height exist only here.
struct TuneLimits {
  std::optional<double> velocity;      // rad/s: max(|u̇| taught, |θ̇_M| simulated)
  std::optional<double> acceleration;  // rad/s²: max(|ü| taught, |θ̈_M| simulated)
  std::optional<double> torque;        // N·m: max |τ_M| simulated
  std::optional<double> torque_rate;   // N·m/s: max |Δτ_M|/T (a proxy for the current slew)
  std::optional<double> spike;         // rad/s: max |spike peak| of θ̇_M − θ̇_L
  [[nodiscard]] bool any() const {
    return velocity || acceleration || torque || torque_rate || spike;
  }
};

// The limits a tune applies before its margin: each limit given in `given`, else velocity,
// acceleration and torque from the project's motion.motor_limits (torque rate and spike have no
// project value). What the CLI's --max-* flags mean.
TuneLimits limitsOverProject(const io::Project& project, const TuneLimits& given);

// The default γ scan of the tune and of the multi-axis safe-γ search, rad/s: from 2 / move_time
// (H's lag 4/γ is then two move times) to min(0.2π/T, 10 Ω), Ω = belt::freeBeltFrequency.
struct GammaRange {
  double min = 0.0, max = 0.0;
};
GammaRange defaultGammaRange(const io::Project& project, double move_time);

struct TuneParams {
  double tolerance = 1e-4;           // rad, the load's settling tolerance, > 0
  double gamma_min = 0.0;            // rad/s; 0: 2 / move time (H's lag 4/γ = 2 move times)
  double gamma_max = 0.0;            // rad/s; 0: min(0.2·π/T, 10·ω_belt)
  int scan_points = 41;              // log-spaced scan points, 5 … 401
  double margin = 0.0;               // every limit is lowered to (1 − margin)·limit, in [0, 0.5]
  std::optional<TuneLimits> limits;  // empty: the project's motor limits
  int threads = 0;                   // worker threads; 0: all cores
  [[nodiscard]] Result<void> validate() const;  // kInvalidArgument naming the field
};

// One simulated run of the study.
struct TunePoint {
  double gamma = 0.0;                     // rad/s
  std::optional<double> settling_time;    // s from the start of the motion; empty: not settled
  double peak_torque = 0.0;               // N·m
  double peak_torque_rate = 0.0;          // N·m/s
  double taught_peak_velocity = 0.0;      // rad/s
  double taught_peak_acceleration = 0.0;  // rad/s²
  double motor_peak_velocity = 0.0;       // rad/s
  double motor_peak_acceleration = 0.0;   // rad/s²
  double spike_height = 0.0;              // rad/s
  double residual_vibration = 0.0;        // rad
  std::vector<std::string> violations;    // one line per limit exceeded; empty: feasible
  [[nodiscard]] bool feasible() const { return violations.empty(); }
};

struct TuneResult {
  TuneParams params;                       // as used (gamma_min/max resolved)
  TuneLimits limits;                       // as applied (margin included)
  std::vector<TunePoint> scan;             // the log grid, increasing γ
  std::vector<TunePoint> refinement;       // the extra runs, in the order made
  std::optional<TunePoint> recommended;    // the best feasible run; empty: none fits
  std::string reason;                      // why this point (or why none)
  bool at_scan_edge = false;               // the recommendation is the scan's upper end
  std::optional<TunePoint> project_point;  // the project's own γ, for comparison
};

// Errors: runBelt's (input errors, kUnstable…), params invalid, kCancelled when *cancel is set.
// A study where no γ fits is not an error: `recommended` is empty and `reason` says which limit
// fails at the gentlest γ.
Result<TuneResult> tuneGamma(const io::Project& project, const TuneParams& params = {},
                             const StudyProgress& progress = {},
                             const std::atomic<bool>* cancel = nullptr);

struct MaxLimitsResult {
  double gamma = 0.0;               // rad/s
  std::optional<double> max_a_max;  // rad/s² at the project's v_max; empty: none fits
  std::optional<double> max_v_max;  // rad/s at the project's a_max
  bool a_max_unbounded = false;     // fits up to 64× the project's a_max
  bool v_max_unbounded = false;     // fits up to 64× (the profile never reaches v_max)
};

// Largest a_max and v_max (relative accuracy 1e-3) whose runs at `gamma` fit `limits`
// (TuneParams semantics). Errors: as tuneGamma.
Result<MaxLimitsResult> maxLimits(const io::Project& project, double gamma,
                                  const TuneParams& params = {},
                                  const std::atomic<bool>* cancel = nullptr);

nlohmann::json toJson(const TunePoint& point);
nlohmann::json toJson(const TuneResult& result);
nlohmann::json toJson(const MaxLimitsResult& result);

}  // namespace flexteach::pipeline
