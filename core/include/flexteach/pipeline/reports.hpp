#pragma once
// JSON reports of the core's results, shared by the CLI, the GUI's "copy metrics" and the
// experiment log, so that every front end shows the same numbers. SI units throughout.

#include <nlohmann/json_fwd.hpp>

#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::pipeline {

// {"move_time", "samples", "T", "kind", "peak_velocity", "peak_acceleration", "switch_times",
//  "moves": [{distance, t_start, duration, kind, t_a, t_c, acceleration, peak_velocity}]}
nlohmann::json planReport(const trajectory::Trajectory& trajectory);

// The belt run's report: poles, resonance_hz, resonance_zeta, move_time, samples, taught, motor,
// load, spikes, residual_vibration, settling_time, numerical_vs_analytical, warnings, … (the keys
// of `flexteach-cli belt`, documented in docs/cli.md).
nlohmann::json beltReport(const BeltRun& run);

}  // namespace flexteach::pipeline
