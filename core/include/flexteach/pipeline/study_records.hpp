#pragma once
// Adapters from the batch studies (tune, robustness, compare-shapers) to experiment-log records,
// so that the GUI and the CLI (`--log FILE`) store the same thing (issue 9).

#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/compare_profiles.hpp"
#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline {

// kind "tune": the project, parameters {tolerance, gamma range, margin, limits}, metrics = the
// recommendation and the reason (toJson without the scan), status "warnings" when nothing fits;
// series (dt = 0, one value per run of the scan, increasing γ): gamma [rad/s], settling_time [s,
// NaN when not settled], peak_torque [N·m], peak_torque_rate [N·m/s], taught_peak_velocity
// [rad/s], taught_peak_acceleration [rad/s²], spike_height [rad/s], feasible [1/0].
storage::RunRecord tuneRecord(const io::Project& project, const TuneResult& result);

// kind "robustness": parameters {grid, range, points, monte_carlo, spread, seed, threshold},
// metrics = toJson(result) without the samples; series (dt = 0): for a one-parameter grid,
// error [relative], residual_vibration and residual_vibration_uncompensated [rad], final_error
// [rad], spike_height [rad/s]; for Monte Carlo, mc_residual_vibration [rad].
storage::RunRecord robustnessRecord(const io::Project& project, const RobustnessResult& result);

// kind "shapers": metrics = toJson(comparison).
storage::RunRecord shaperComparisonRecord(const io::Project& project,
                                          const ShaperComparison& comparison);

// kind "profiles" (trapezoid vs S-curve): parameters {tolerance_rad, j_max, j_max_source},
// metrics = toJson(comparison).
storage::RunRecord profileComparisonRecord(const io::Project& project,
                                           const ProfileComparison& comparison);

}  // namespace flexteach::pipeline
