#pragma once
// The excitation of a belt project's axis for measuring its frequency response (issue 24): the
// project's `excitation` section (io/project.hpp; its defaults when absent) with the caller's
// overrides, designed by excitation::designExcitation on the project's belt model within
// motion.motor_limits, added to the start position (or the project's move), simulated as a
// preview, stored in the experiment log as a run of kind "excitation" and exported like any
// taught data. SI units (rad, s), frequencies in Hz.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/io/export/export_data.hpp"
#include "flexteach/io/export/export_params.hpp"
#include "flexteach/io/project.hpp"

namespace flexteach::storage {
struct RunRecord;
}  // namespace flexteach::storage

namespace flexteach::pipeline {

// Overrides of the project's section (the CLI's flags); empty: the section's value.
struct ExcitationOptions {
  std::optional<excitation::SignalKind> kind;
  std::optional<excitation::Band> band;  // Hz
  // Chirps: the sweep length. Periodic kinds: periods = ⌈duration_s / period⌉ unless `periods`
  // is given too.
  std::optional<double> duration_s;
  std::optional<int> periods;
  std::optional<double> amplitude;  // rad; 0: the largest within the limits
};

struct ExcitationRun {
  io::Project project;            // as given
  io::ExcitationSection section;  // effective: the section with the overrides, band resolved
  excitation::DesignParams params;
  // The signal e (rad), its chosen amplitude, the peaks of e alone, the binding limit, the
  // spectrum of e (one period for periodic kinds, the whole sweep for chirps).
  excitation::ExcitationDesign design;
  // The limits the design was given: motion.motor_limits, minus the move's own peaks for
  // base "move" (|peak(move + e)| ≤ peak(move) + peak(e), so the sum stays within the limits).
  trajectory::MotorLimits design_limits;
  double T = 0.0;                   // s, motion.T
  std::int64_t signal_samples = 0;  // N: samples of e (periods·period for periodic kinds)
  Eigen::VectorXd base;             // rad: start_position, plus the move r_k for base "move"
  Eigen::VectorXd u;                // rad, the taught data base + e at t = kT
  Eigen::VectorXd motor_pos;        // rad, simulated θ_M (preview), same length as u
  Eigen::VectorXd load_pos;         // rad, simulated θ_L
  // Peaks of u − start on the model (designExcitation's definition: from rest, the signal then
  // 0.1 s held at its last value): the figures to compare with motion.motor_limits.
  excitation::ExcitationPeaks peaks;
  std::vector<Warning> warnings;  // the design's; "excitation_on_move" (see runExcitation)
};

// Length of u: N, or the move's for base "move" when longer (e then held at its last value).
// Warnings: "excitation_on_move" for a periodic kind on a move that lasts longer than the
// discarded periods (the move's response is not periodic: the periodic FRF is biased).
// Errors: a project that is not a belt project (kInvalidArgument) or invalid; those of
// ExcitationSection::designParams (paths excitation.<key>, e.g. excitation.f_high_hz above the
// Nyquist frequency, excitation.duration_s shorter than 1/f_low_hz) and of designExcitation
// (excitation.amplitude 0 without limits, kInfeasible naming the limit that allows no
// amplitude); kInfeasible naming motion.motor_limits.<limit> when the move alone uses it up.
Result<ExcitationRun> runExcitation(const io::Project& project,
                                    const ExcitationOptions& options = {});

// The run as a RunRecord of kind "excitation": name "<project name> (excitation)", the canonical
// project with the effective section (so that it reproduces the signal), status "warnings"
// when there are any, and
//   parameters: kind, f_low_hz, f_high_hz, T, amplitude, periodic, period_samples, periods,
//     discard_periods, signal_samples, duration_s, margin, prbs_order, divider, fade_s, base,
//     start_position, spectrum {f0_hz, df_hz} — what pipeline/frf_measurement.hpp reads;
//   metrics: crest_factor, lines (multisine: excited lines), binding_limit, peaks, limits;
//   series (dt = T, t0 = 0): u, excitation (e), sim_motor_pos, sim_load_pos [rad]; and
//   "spectrum", a frequency series: values the amplitude spectrum of e [rad], t0 = f₀ = 0 and
//   dt = Δf, both in Hz (not s), as parameters.spectrum states.
// Values are copied bit for bit. Never fails.
storage::RunRecord excitationRunRecord(const io::Project& project, const ExcitationRun& run);

// The excitation as exporter input (every format of io/export): kTaught: u; kObjective: the
// base (start position, plus the move) without e; kMotor: kInvalidArgument. Series attached
// (.mat): excitation, sim_motor_pos, sim_load_pos. No closed form (resampling interpolates
// linearly, stated in the file). Metadata: the project's name and hash (of the effective
// project, as stored by excitationRunRecord).
Result<io::exporting::ExportData> excitationExportData(const ExcitationRun& run,
                                                       io::exporting::SignalKind signal);

// The project with the effective section (what excitationRunRecord stores).
io::Project effectiveProject(const ExcitationRun& run);

// {"project", "kind", "band": {"f_low_hz", "f_high_hz"}, "T", "samples" (of u),
//  "signal_samples", "duration_s", "periodic", "period_samples", "periods", "discard_periods",
//  "line_spacing_hz", "lines", "amplitude", "requested_amplitude", "margin", "base",
//  "start_position", "crest_factor", "peaks": {"command_velocity": {"peak", "limit", "ratio"},
//  … motor_velocity, command_acceleration, motor_acceleration, motor_torque},
//  "binding_limit" (null when none), "warnings": [{"code", "message"}]}. SI units, limits null
//  when not given. No series.
nlohmann::json toJson(const ExcitationRun& run);

}  // namespace flexteach::pipeline
