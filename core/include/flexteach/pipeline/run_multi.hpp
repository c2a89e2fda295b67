#pragma once
// The multi-axis pipeline (P1 §4.3, issue 10): decoupled belt and arm axes, one move each, that
// start together and finish together.
//
// 1. Synchronisation (trajectory/synchronise.hpp): the slowest axis sets the common move time
//    T_move; the others are stretched to T_move by lowering their cruise velocity (belt:
//    motion.v_max; arm rest_to_rest: tip_motion.v_max; arm bang_bang: tip_motion.duration =
//    T_move). Each belt axis is planned in its own motion.profile mode (exact or grid).
// 2. Each synchronised axis becomes an ordinary single-axis project (AxisRun::project), run by
//    runBelt / runArm unchanged, so every per-axis figure equals what `flexteach-cli belt|arm`
//    reports for that project.
// 3. Common time line: t = 0 is the first sample of every run. Belt objectives start at t = 0;
//    the arm tips start at their tip_motion.delay, which runMulti sets to the largest delay of
//    the arm axes (they need pre-actuation time before the tip moves). AxisRun::time_offset is
//    the shift that puts an axis on the common line where all motions start together at
//    MultiRun::motion_start (belt axes: motion_start; arm axes: 0). The exporters use it.
// 4. Configuration-dependent load inertia (belt axes with a load_inertia_table), see
//    InertiaStudy below for the exact definitions.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/trajectory/synchronise.hpp"

namespace flexteach::pipeline {

// Worst case of the residual vibration over the J_L range of a belt axis' load_inertia_table.
//
// Positions: the axis travel [min(0, D), max(0, D)] (D = motion.distance), sampled at
// `inertia_points` uniformly spaced positions plus every table position inside the travel
// (sorted, duplicates removed; at least 20 points). J_L(position) is the table's linear
// interpolation. Each sample is a constant-J_L plant (quasi-static: J_L is frozen at that
// configuration for the whole move), all other drive parameters as the project's.
// Evaluation: the compensated taught data of the axis, designed with the project's nominal
// drive.J_L, applied to each plant exactly as the robustness study does (detail::metricsOnPlant:
// the same figures runBelt reports; a plant equal to the nominal one reproduces the run).
// Threshold: a sample passes when residual <= threshold_ratio × the uncompensated residual
// (u = r) on the same plant (RobustnessSample::within), or residual <= residual_threshold [rad]
// when that is set.
// Safe γ: the compensation γ scanned log-uniformly over [gamma_min, gamma_max] (defaults as
// tuneGamma: 2/move time … min(0.2π/T, 10 ω_belt)), `gamma_points` points; safe_gamma is the
// largest scan γ such that it and every smaller scan γ pass at every sample, refined by
// bisection (16 steps, on log γ) between it and the first failing scan γ; `safe_gamma_fails`
// is the smallest γ found to fail (the bracket's upper end). Empty when even gamma_min fails;
// `safe_gamma_at_scan_edge` when every scan γ passes (safe_gamma = gamma_max).
struct InertiaSample {
  double position = 0.0;                          // rad
  double J_L = 0.0;                               // kg·m²
  double residual_vibration = 0.0;                // rad, compensated move on this plant
  double residual_vibration_uncompensated = 0.0;  // rad, u = r on this plant
  double final_error = 0.0;                       // rad
  double peak_torque = 0.0;                       // N·m
  bool within = false;                            // passes the threshold
};

struct InertiaStudy {
  double position_low = 0.0, position_high = 0.0;  // rad, the travel scanned
  double J_L_min = 0.0, J_L_max = 0.0;             // kg·m², over the samples
  double nominal_J_L = 0.0;                        // kg·m², drive.J_L (the design inertia)
  double gamma = 0.0;                              // rad/s, the project's γ (samples below)
  std::vector<InertiaSample> samples;              // increasing position
  std::size_t worst = 0;                           // index of the largest residual
  bool all_within = false;                         // every sample passes at the project's γ
  double threshold_ratio = 0.05;
  std::optional<double> residual_threshold;  // rad, when set instead of the ratio
  std::optional<double> safe_gamma;          // rad/s
  std::optional<double> safe_gamma_fails;    // rad/s, smallest γ found to fail
  bool safe_gamma_at_scan_edge = false;
  bool safe_gamma_searched =
      false;  // MultiRunOptions::safe_gamma (else the fields above are empty)
  double gamma_min = 0.0, gamma_max = 0.0;  // rad/s, the scan range used
  std::string safe_gamma_reason;            // why (or why none), for people
  [[nodiscard]] const InertiaSample& worstSample() const { return samples.at(worst); }
};

struct AxisRun {
  std::string name;
  io::AxisKind kind = io::AxisKind::kBelt;
  io::Project project;          // the synchronised single-axis project that was run
  std::optional<BeltRun> belt;  // kind kBelt
  std::optional<ArmRun> arm;    // kind kArm
  trajectory::SyncAxisResult sync;
  double time_offset = 0.0;             // s, see the top of this file
  std::optional<InertiaStudy> inertia;  // belt axes with a load_inertia_table
  // Per-axis summary (copies of the run's metrics, for the table and the JSON).
  double move_time = 0.0;           // s, the axis' planned move (belt: objective move time;
                                    // arm: tip end − tip start)
  double residual_vibration = 0.0;  // belt: rad (compensated); arm: relative (|·|/|final|)
  double peak_torque = 0.0;         // N·m, belt: max |τ_M| simulated; arm: 0 (not simulated)
  double final_error = 0.0;         // belt: rad, θ_L − D at the end; arm: forward-check error
  std::optional<double> settling_time;  // s, belt: to 1e-4 rad; arm: empty
};

struct MultiSummary {
  double worst_residual_vibration = 0.0;  // rad, over the belt axes
  std::string worst_residual_axis;        // empty when no belt axis
  double worst_arm_residual = 0.0;        // relative, over the arm axes
  double max_peak_torque = 0.0;           // N·m, over the belt axes
  std::string max_peak_torque_axis;
  std::optional<double> last_settling_time;  // s, the latest belt settling (1e-4 rad); empty
                                             // when some belt axis does not settle
  // Over every inertia study: the worst residual and where it occurs.
  std::optional<double> inertia_worst_residual;  // rad
  std::string inertia_worst_axis;
  double inertia_worst_J_L = 0.0, inertia_worst_position = 0.0;  // kg·m², rad
};

struct MultiRun {
  std::string name;
  double move_time = 0.0;     // s, the common T_move
  double motion_start = 0.0;  // s, on the common time line (largest arm delay; 0 without arms)
  std::size_t slowest_axis = 0;
  std::vector<AxisRun> axes;  // in the project's order
  MultiSummary summary;
  std::vector<Warning> warnings;  // the axes' warnings prefixed "<axis>: ", and the run's own
  double compute_seconds = 0.0;
};

struct MultiRunOptions {
  std::optional<compensation::Method> method;   // overrides every belt axis' method
  const std::atomic<bool>* cancel = nullptr;    // checked between axes and stages: kCancelled
  bool inertia_study = true;                    // run the InertiaStudy of tabled belt axes
  int inertia_points = 41;                      // uniform positions, 20 … 401
  double threshold_ratio = 0.05;                // (0, 1), see InertiaStudy
  std::optional<double> residual_threshold;     // rad, > 0: absolute threshold instead
  bool safe_gamma = true;                       // also search the safe γ (costly)
  int gamma_points = 25;                        // 5 … 201
  double gamma_min = 0.0, gamma_max = 0.0;      // rad/s; 0: tuneGamma's defaults
  int threads = 0;                              // for the studies; 0: all cores
  [[nodiscard]] Result<void> validate() const;  // kInvalidArgument naming the field
};

// Errors: kInvalidArgument for a project that is not multi, options or inputs invalid (messages
// prefixed with the axis: "axes[1] (wrist): motion.v_max …"); a belt axis with motion.moves;
// the errors of synchronise, runBelt and runArm (prefixed with the axis); kCancelled.
// Warnings: the axes' own, and "inertia_table_short" when a table does not cover the travel
// (J_L held at its end value), "inertia_threshold_exceeded" when a J_L sample fails at the
// project's γ, "grid_sync_early" when a grid-mode axis finishes before T_move.
Result<MultiRun> runMulti(const io::Project& project, const MultiRunOptions& options = {});

// Axis `index` of a multi project as runMulti runs it: its single-axis project (io::axisProject)
// synchronised — belt: motion.v_max stretched; arm: tip_motion.duration (bang-bang) or v_max,
// and the common tip delay. What the per-axis studies (tune, robustness) work on, so their
// figures are the multi run's. Errors: a project that is not multi or invalid, synchronise's,
// an index out of range (kInvalidArgument).
Result<io::Project> synchronisedAxisProject(const io::Project& project, std::size_t index);

// The report of a multi run: {"name", "move_time_s", "motion_start_s", "slowest_axis",
// "axes": [{"name", "kind", "stretch_factor", "min_move_time_s", "v_max", "move_time_s",
// "residual_vibration", "peak_torque_Nm", "final_error", "settling_time_s", "inertia"?}],
// "summary": {…}, "warnings": […]}.
nlohmann::json toJson(const MultiRun& run);
nlohmann::json toJson(const InertiaStudy& study);

}  // namespace flexteach::pipeline
