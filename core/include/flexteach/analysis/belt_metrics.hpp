#pragma once
// Metrics of a belt run (docs/design.md §7). SI units: rad, rad/s, s, N·m.

#include <optional>
#include <vector>

namespace flexteach::analysis {

// The motor's velocity spike after an acceleration switch (or a cluster of switches closer than
// the window W): dev = θ̇_M − θ̇_L in [first switch, last switch + W).
struct Spike {
  double switch_time = 0.0;       // s, first switch of the cluster
  double last_switch_time = 0.0;  // s, equal to switch_time for an isolated switch
  int switch_count = 1;
  double delta_a = 0.0;                  // rad/s², sum of the jumps in the cluster
  double peak = 0.0;                     // rad/s, signed value of largest |dev|
  double t_peak = 0.0;                   // s
  double max = 0.0, t_max = 0.0;         // rad/s, s
  double min = 0.0, t_min = 0.0;         // rad/s, s
  double peak_to_peak = 0.0;             // rad/s
  std::optional<double> predicted_peak;  // rad/s, the ideally compensated dev's peak (closed form)
};

struct SettlingTime {
  double tolerance = 0.0;      // rad
  std::optional<double> time;  // s from t = 0; empty: not settled within the horizon
};

struct BeltMetrics {
  double move_time = 0.0;  // s
  std::size_t samples = 0;
  // Taught data u.
  double taught_min = 0.0, taught_max = 0.0;  // rad
  double taught_max_abs_velocity = 0.0;       // rad/s (exact, from the closed form)
  double taught_max_abs_acceleration = 0.0;   // rad/s²
  // Simulated motor.
  double motor_max_velocity = 0.0;          // rad/s, max |θ̇_M|
  double motor_max_abs_acceleration = 0.0;  // rad/s²
  double motor_max_abs_torque = 0.0;        // N·m
  // Load.
  double load_error_at_end_of_motion = 0.0;    // rad, θ_L − D at the move time
  double load_final_error = 0.0;               // rad, at the end of the run
  double load_max_tracking_error_vs_r = 0.0;   // rad
  double load_max_tracking_error_vs_Hr = 0.0;  // rad
  std::vector<Spike> spikes;
  double residual_vibration_compensated = 0.0;    // rad, belt-mode envelope at t_hold
  double residual_vibration_uncompensated = 0.0;  // rad
  double t_hold = 0.0;                            // s, u constant from here on
  std::vector<SettlingTime> settling;             // 1e-3, 1e-4, 1e-5 rad
  double numerical_vs_analytical_position = 0.0;  // rad, max |numeric − analytic|
  double numerical_vs_analytical_velocity = 0.0;  // rad/s
  std::optional<double> compensation_vs_exact;    // rad, max |u − u_exact| (discrete methods)
};

}  // namespace flexteach::analysis
