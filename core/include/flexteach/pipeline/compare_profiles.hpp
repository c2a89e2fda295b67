#pragma once
// Trapezoid against jerk-limited S-curve on the same belt drive (issue 10): the same move (the
// project's distances, v_max, a_max), planned once as the minimum-time trapezoid and once as the
// minimum-time S-curve under j_max, each run through the whole belt pipeline with the
// feed-forward and without compensation. What a commissioning engineer weighs: the S-curve is
// longer but excites the belt less; with the feed-forward the vibration is removed either way,
// so the question is what the S-curve still buys in spikes and peak torque for its extra time.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {

struct ProfileComparisonParams {
  // rad/s³, > 0. Empty: the project's motion.j_max; when that is empty too, a_max · f_belt, so
  // that each jerk phase lasts one period of the belt mode (a ramp of acceleration that long
  // leaves the undamped mode at rest: the classic choice); 4·a_max²/v_max when the belt is
  // overdamped.
  std::optional<double> j_max;
  double tolerance = 1e-4;  // rad, settling tolerance of the load, > 0
  [[nodiscard]] Result<void> validate() const;
};

struct ProfileComparisonRow {
  std::string profile;       // "trapezoid" or "s-curve"
  std::string compensation;  // "feed-forward" (the project's method, exact when it is none)
                             // or "none"
  double j_max = 0.0;        // rad/s³ used, 0 for the trapezoid
  double move_time = 0.0;    // s, end of the objective
  std::optional<double> settling_time;    // s from t = 0, load within tolerance; empty: never
  double residual_vibration = 0.0;        // rad, belt-mode envelope once u is constant
  double spike_height = 0.0;              // rad/s, max |θ̇_M − θ̇_L| over the spike windows
  double peak_torque = 0.0;               // N·m, max |τ_M|
  double taught_peak_velocity = 0.0;      // rad/s, max |u̇| of the taught data
  double taught_peak_acceleration = 0.0;  // rad/s², max |ü|
  double objective_peak_jerk = 0.0;       // rad/s³, max |r⃛| of the objective (0: trapezoid)
};

struct ProfileComparison {
  ProfileComparisonParams params;  // with j_max resolved
  std::string j_max_source;        // "option", "project", "belt mode" or "a²/v"
  // trapezoid + feed-forward, trapezoid + none, s-curve + feed-forward, s-curve + none.
  std::vector<ProfileComparisonRow> rows;
  // The feed-forward runs, for plots (each also holds its u = r run); run without the analytic
  // cross-check (BeltRunOptions::analytic_check: metrics.numerical_vs_analytical_* are NaN).
  BeltRun trapezoid;
  BeltRun scurve;
};

// Errors: those of runBelt's inputs (kInvalidArgument naming the field), a project that is not
// a belt project, params invalid, and the pipeline's errors; kCancelled when `cancel` is set.
Result<ProfileComparison> compareProfiles(const io::Project& project,
                                          const ProfileComparisonParams& params = {},
                                          const std::atomic<bool>* cancel = nullptr);

// {"j_max_rad_s3", "j_max_source", "tolerance_rad", "rows": [{"profile", "compensation",
//  "j_max_rad_s3", "move_time_s", "settling_time_s" (null: never), "residual_vibration_rad",
//  "spike_height_rad_s", "peak_torque_Nm", "taught_peak_velocity_rad_s",
//  "taught_peak_acceleration_rad_s2", "objective_peak_jerk_rad_s3"}]}.
nlohmann::json toJson(const ProfileComparison& comparison);

}  // namespace flexteach::pipeline
