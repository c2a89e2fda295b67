#pragma once
// Adapters from pipeline results to experiment-log records (storage/records.hpp), so that the
// GUI ("save run to log") and `flexteach-cli log add` store the same thing.

#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline {

// A belt run as a RunRecord: kind "belt", name = run.name (or the project's), the canonical
// project JSON, parameters (method, gamma, target, T, distance, v_max, a_max), metrics =
// beltReport(run), status "warnings" when run.warnings is not empty, and every series sampled at
// dt = T from t0 = 0: r, r_vel, r_acc [rad, rad/s, rad/s²], load_ideal, and for "comp_" and
// "uncomp_" each of u, motor_pos/vel/acc, load_pos/vel/acc, motor_torque, load_error (SI units).
// Values are copied bit for bit. Never fails.
storage::RunRecord beltRunRecord(const io::Project& project, const BeltRun& run);

// An arm run as a RunRecord: kind "arm", name = run.name (or the project's), the canonical
// project JSON, parameters (T, profile, duration, delay, distance, gear_ratio, M_p, J_p, c, l),
// metrics = armReport(run) (arm_report.hpp), status "warnings" when run.warnings is not empty,
// and every series sampled at dt = T from t0 = 0 (the names of the arm's CSV and .mat export):
// tip_target, tip_forward, tip_rigid [W_s/l, stored as "rad"], hub, hub_vel, hub_acc
// [rad, rad/s, rad/s²], motor [rad, gear_ratio·θ], hub_error_estimate [rad].
// Values are copied bit for bit. Never fails.
storage::RunRecord armRunRecord(const io::Project& project, const ArmRun& run);

// A multi-axis run as ONE RunRecord: kind "multi", name = run.name (or the project's), the
// canonical project JSON, parameters {"move_time", "motion_start", "axes": [{"name", "kind",
// "time_offset", "T"}]}, metrics = toJson(run) (run_multi.hpp), status "warnings" when
// run.warnings is not empty, and each axis' series as beltRunRecord/armRunRecord store them,
// grouped by the axis: "axes/<axis name>/<series>" (e.g. "axes/x/comp_motor_pos"), with the
// axis' own dt and its time offset on the common time line as t0. Never fails.
storage::RunRecord multiRunRecord(const io::Project& project, const MultiRun& run);

}  // namespace flexteach::pipeline
