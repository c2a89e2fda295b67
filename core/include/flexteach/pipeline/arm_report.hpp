#pragma once
// The JSON report of an arm run, shared by the CLI and the GUI's "copy metrics". SI units:
// {"name", "natural_frequencies_hz": [...], "damping_ratios": [...],
//  "participation_factors": [...], "zeros": [σ₊, 1/s], "zeros_lhp": [σ₋, 1/s],
//  "imaginary_zero_rad_s": ω or null, "h2": s², "tip": {profile, start, end, final_value},
//  "hub": {min, max, min_velocity, max_velocity}, "motor": {min, max}, "swing_back",
//  "pre_actuation_s", "post_actuation_s", "forward_check_max_error",
//  "rigid_input_residual_vibration", "compensated_residual_vibration",
//  "ilt": {a, k, m, removed_poles: [σ], residues: [R], error_estimate, tolerance_met, shift},
//  "samples", "T", "warnings": [{code, message}], "compute_seconds"}

#include <nlohmann/json_fwd.hpp>

#include "flexteach/pipeline/run_arm.hpp"

namespace flexteach::pipeline {

nlohmann::json armReport(const ArmRun& run);

}  // namespace flexteach::pipeline
