#pragma once
// The frequency response of a measurement imported on an excitation run (issue 24): the FRF
// from the run's taught data u to the measured motor and load positions, and their ratio
// load/motor (which does not depend on the servo loop), by excitation::estimateFrfPeriodic
// (multisine, PRBS) or excitation::estimateFrfWelch (chirps, or when asked); excitation/frf.hpp
// states the methods, conventions and accuracy.
//
// Alignment: the measurement (storage::MeasurementRecord: series t, motor_pos, load_pos in SI, as
// `log import` stores them) must be uniformly sampled with dt = T of the run within 1e-6
// relative. Its first sample is at t0 of its "t" series, on u's time line (u_k at kT): t0 must be
// a whole number of samples (within 1e-6 T), positive when the scope started late, negative when
// it started early (those samples are skipped). Only the samples where both exist and e is
// defined (k < the run's signal_samples) are used; the periodic method starts at the first whole
// period inside them and still discards the run's transient periods counted from the signal's
// start (k = 0).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/excitation/frf.hpp"

namespace flexteach::storage {
struct RunRecord;
struct MeasurementRecord;
}  // namespace flexteach::storage

namespace flexteach::pipeline {

// kAuto: periodic for a periodic excitation (the run's parameters.periodic), else Welch.
enum class FrfMethod { kAuto, kPeriodic, kWelch };
std::string_view frfMethodName(FrfMethod method);  // "auto", "periodic", "welch"
Result<FrfMethod> parseFrfMethod(std::string_view text);
Result<excitation::Window> parseWindow(std::string_view text);  // "hann", "hamming", …

struct FrfMeasurementParams {
  FrfMethod method = FrfMethod::kAuto;
  int discard_periods = -1;  // periodic: transient periods; −1: the run's discard_periods
  // Welch: segment length L; 0: the period for a periodic excitation, else the largest power of
  // two ≤ N/4 (≥ 8), N the samples used.
  std::int64_t segment_samples = 0;
  double overlap = 0.5;  // Welch, [0, 1)
  excitation::Window window = excitation::Window::kHann;
  // kInvalidArgument naming frf.discard_periods (≥ −1), frf.segment_samples (0 or ≥ 8),
  // frf.overlap ([0, 1)).
  [[nodiscard]] Result<void> validate() const;
};

struct FrfMeasurement {
  std::int64_t run_id = 0, measurement_id = 0;
  std::string source;                       // the measurement's file name
  FrfMethod method = FrfMethod::kPeriodic;  // the one used
  double T = 0.0;                           // s
  std::int64_t offset_samples = 0;          // the measurement's t0 / T
  std::int64_t first_sample = 0;            // first sample of u used
  std::int64_t samples = 0;                 // samples used
  std::int64_t period_samples = 0;          // periodic: P
  int discard_periods = 0;                  // periodic: discarded inside the samples used
  std::int64_t segment_samples = 0;         // Welch: L
  double overlap = 0.0;                     // Welch
  excitation::Window window = excitation::Window::kHann;
  std::vector<std::string> channels;  // "motor", "load" (those measured), as frf.channels
  excitation::Frf frf;                // ratio = load/motor when both were measured
  std::vector<Warning> warnings;
};

// Errors (kInvalidArgument): those of params.validate(); a run that is not of kind
// "excitation" or lacks its parameters or the series u; a measurement of another run, without
// a uniform "t" series (dt 0) or without motor_pos and load_pos; dt ≠ T (the message names
// both); t0 not a whole number of samples; too few samples overlapping the signal; those of the
// estimators (periodic: too few whole periods after the discarded ones, frf.period_samples).
Result<FrfMeasurement> frfOfMeasurement(const storage::RunRecord& run,
                                        const storage::MeasurementRecord& measurement,
                                        const FrfMeasurementParams& params = {});

// {"run_id", "measurement_id", "source", "method", "accuracy" (text), "settings": {"T",
//  "first_sample", "samples", "offset_samples", "averages", periodic: "period_samples",
//  "discard_periods", "line_threshold"; Welch: "segment_samples", "overlap", "window",
//  "detrend", "resolution_hz"}, "input": "u", "channels": [{"name": "motor"|"load"|"ratio",
//  "response": "motor_pos/u", …, "lines": [{"f_Hz", "magnitude", "phase_deg", "coherence",
//  "noise_band", "std"}]}], "warnings"}. magnitude rad/rad, phase in degrees unwrapped along f,
//  noise_band relative (1 σ, Bendat–Piersol), std absolute (periodic; null for Welch and for one
//  period).
nlohmann::json toJson(const FrfMeasurement& frf);

// The same table as CSV: f_Hz, then for each channel <name>_magnitude, _phase_deg, _coherence,
// _noise_band, _std (NaN when not defined), with the method in a comment line. kIo on failure.
Result<void> writeFrfCsv(const FrfMeasurement& frf, const std::filesystem::path& path);

}  // namespace flexteach::pipeline
