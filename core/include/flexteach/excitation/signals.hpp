#pragma once
// Excitation signals for measuring the frequency response of a servo axis: the commanded
// position increment e_k (rad) around 0, sampled at the servo period T (s), k = 0 … N−1. The
// caller adds e_k to a start position (or a slow move). Frequencies given by users are in Hz
// (fields named _hz); everything else is SI.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::excitation {

// kChirpLinear: e(t) = A w(t) sin(2π(f₀ t + (f₁ − f₀) t²/(2D))), the instantaneous frequency
//   sweeping linearly from f_low_hz (f₀) to f_high_hz (f₁) over duration_s (D).
// kChirpLog: e(t) = A w(t) sin(2π f₀ D/ln(f₁/f₀) · ((f₁/f₀)^{t/D} − 1)), frequency f₀
// (f₁/f₀)^{t/D}. kPrbs: a maximum-length binary sequence of order prbs_order, ±A, each bit held for
// `divider`
//   samples; one period is (2^n − 1)·divider samples.
// kMultisine: Σ_k cos(2π k j/N + φ_k) over the lines k/(N T) inside [f_low_hz, f_high_hz] of a
//   period of N = period_samples, equal amplitudes (a flat position spectrum), Schroeder phases
//   φ_i = −π i(i − 1)/K, i = 1 … K (M. R. Schroeder, "Synthesis of low-peak-factor signals and
//   binary sequences with low autocorrelation", IEEE Trans. Inf. Theory 16(1), 1970, pp. 85–89).
enum class SignalKind { kChirpLinear, kChirpLog, kPrbs, kMultisine };

std::string_view signalKindName(SignalKind kind);  // "chirp_linear", "chirp_log", "prbs", …
Result<SignalKind> parseSignalKind(std::string_view text);

inline constexpr int kMinPrbsOrder = 2;
inline constexpr int kMaxPrbsOrder = 24;
inline constexpr double kMaxSamples = 1e8;  // longest signal accepted

struct SignalParams {
  SignalKind kind = SignalKind::kMultisine;
  double T = 0.00025;         // s, servo period
  double amplitude = 1e-3;    // rad: the peak max_k |e_k| (multisine), the sine amplitude (chirps:
                              // max_k |e_k| ≤ A), ±A (PRBS)
  double f_low_hz = 10.0;     // Hz, > 0
  double f_high_hz = 1000.0;  // Hz, > f_low_hz, < 1/(2T) (PRBS: ≤ 1/(2·divider·T))
  // Chirps: length of the sweep (≥ 1/f_low_hz).
  double duration_s = 2.0;
  // Raised-cosine fade w(t) = ½(1 − cos(π t/fade_s)) over the first fade_s seconds (and, for
  // chirps, mirrored over the last fade_s), so that the command starts (and ends) at rest with
  // zero velocity. Periodic signals only fade in, inside the first period: discard that period
  // as a transient. 0 = no fade; chirps need 2·fade_s ≤ duration_s, periodic signals
  // fade_s ≤ one period.
  double fade_s = 0.0;
  // PRBS: LFSR order n (kMinPrbsOrder … kMaxPrbsOrder) and the clock divider (samples per bit).
  int prbs_order = 12;
  int divider = 1;
  // Multisine: samples per period N (≥ 8); lines k/(N T). PRBS and multisine: periods ≥ 1.
  std::int64_t period_samples = 8192;
  int periods = 4;

  // kInvalidArgument naming the field (prefix `excitation.`), its value and the allowed range:
  // T, amplitude (≥ 0, finite), the band (f_low_hz > 0, f_low_hz < f_high_hz, f_high_hz below
  // the Nyquist frequency), a duration or period shorter than 1/f_low_hz, a multisine band
  // without a line, fade_s, prbs_order, divider, periods, more than kMaxSamples samples.
  [[nodiscard]] Result<void> validate() const;
  // Samples of the whole signal (all periods) and of one period (N for chirps).
  [[nodiscard]] std::int64_t samples() const;
  [[nodiscard]] std::int64_t periodLength() const;
};

struct ExcitationSignal {
  Eigen::VectorXd e;  // rad, k = 0 … N−1
  double T = 0.0;     // s
  // Periodic signals: samples per period and number of periods (e.size() = their product).
  // Chirps: period_samples = e.size(), periods = 1, periodic = false.
  std::int64_t period_samples = 0;
  int periods = 1;
  bool periodic = false;
  // Multisine: the excited DFT line indices k of one period (f = k/(period_samples·T)).
  std::vector<std::int64_t> lines;
  // max|e| / rms(e): over one period (the last, unfaded one) for periodic signals, the whole
  // signal for chirps. Sine √2, PRBS 1, Schroeder multisine typically 1.4–1.8, zero-phase
  // multisine √(2K).
  double crest_factor = 0.0;
};

// Generates the signal. Errors: those of params.validate(). Accuracy: the samples are the
// formulas above to ~1e-15 relative (the multisine through an inverse real FFT: its DFT is zero
// off the chosen lines to ~1e-15 of the line amplitude).
Result<ExcitationSignal> makeSignal(const SignalParams& params);

// The maximum-length sequence of order n as ±1, one bit per entry, 2^n − 1 entries, from a
// Fibonacci LFSR with the taps of Xilinx XAPP052 table 3 (P. Alfke, "Efficient Shift Registers,
// LFSR Counters, and Long Pseudo-Random Sequence Generators", 1996; n = 2: x² + x + 1), seeded
// with all ones. Errors: kInvalidArgument for n outside kMinPrbsOrder … kMaxPrbsOrder.
Result<std::vector<int>> maximumLengthSequence(int order);

// Single-sided amplitude spectrum of x sampled at T: f_k = k/(N T), a_k = |X_k|·c/N with
// c = 1 at k = 0 (and k = N/2 for even N), 2 otherwise, so a sinusoid of amplitude A on a line
// shows as A. k = 0 … N/2.
struct AmplitudeSpectrum {
  Eigen::VectorXd f_hz;
  Eigen::VectorXd amplitude;  // rad
};
AmplitudeSpectrum amplitudeSpectrum(const Eigen::VectorXd& x, double T);

// A band around the belt resonance f_r: [f_r/5, min(3 f_r, 0.4/T)] Hz. Errors:
// kInvalidArgument for T <= 0 or a model without a belt mode (resonance_hz = 0, overdamped), and
// when the band is empty (f_r/5 ≥ 0.4/T: the servo rate is too low for the resonance).
struct Band {
  double f_low_hz = 0.0;
  double f_high_hz = 0.0;
};
Result<Band> defaultBand(const belt::BeltModel& model, double T);

// Peaks over the signal followed by 0.1 s held at its last value, starting at rest at 0:
// commanded velocity max|Δe_k|/T and acceleration max|Δ²e_k|/T² (backward differences with
// e_{−1} = e_{−2} = 0), simulated motor velocity, acceleration and torque (belt::motorTorque) of
// simulation::simulateNumeric.
struct ExcitationPeaks {
  double command_velocity = 0.0;      // rad/s
  double command_acceleration = 0.0;  // rad/s²
  double motor_velocity = 0.0;        // rad/s
  double motor_acceleration = 0.0;    // rad/s²
  double motor_torque = 0.0;          // N·m
};

// Seconds the last value is held after a signal when its peaks are checked: the stop is part
// of the test.
inline constexpr double kPeakTailSeconds = 0.1;

struct SimulatedPeaks {
  ExcitationPeaks peaks;
  Eigen::VectorXd motor_pos, load_pos;  // rad, simulated, the first x.size() samples
};

// The ExcitationPeaks of the commanded motor position x (rad, sampled at T s, from rest at 0,
// then held kPeakTailSeconds) on the model, and the simulated motor and load positions over x.
// The one definition of the peaks the design and the runs report. Errors: the simulation's.
Result<SimulatedPeaks> simulatePeaks(const belt::BeltModel& model, const Eigen::VectorXd& x,
                                     double T);

struct DesignParams {
  // signal.amplitude: the requested peak; 0 = as large as the limits allow.
  SignalParams signal;
  // Fraction of every limit the design may use (0 < margin ≤ 1).
  double margin = 0.9;
  [[nodiscard]] Result<void> validate() const;
};

struct ExcitationDesign {
  ExcitationSignal signal;  // at the chosen amplitude
  double amplitude = 0.0;   // rad, chosen
  ExcitationPeaks peaks;    // at the chosen amplitude
  // The limit that sets the amplitude ("motor_limits.velocity", ".acceleration", ".torque"), or
  // empty when the requested amplitude fits every limit.
  std::string binding_limit;
  AmplitudeSpectrum spectrum;     // of one period (periodic) or the whole signal (chirps)
  std::vector<Warning> warnings;  // "excitation_amplitude_reduced"
};

// The largest amplitude ≤ the requested one (or any, for amplitude 0) such that every given
// limit L holds with peak ≤ margin·L: velocity for the commanded and the motor velocity,
// acceleration for both accelerations, torque for the motor torque. The model is linear and
// starts at rest, so every peak is the unit-amplitude peak times the amplitude: one simulation.
// Errors: those of params.validate() and the limits (each > 0); kInvalidArgument naming
// excitation.amplitude for amplitude 0 without any limit; kInfeasible naming the limit when it
// allows less than 1e-12 rad; those of the simulation.
Result<ExcitationDesign> designExcitation(const belt::BeltModel& model,
                                          const trajectory::MotorLimits& limits,
                                          const DesignParams& params);

}  // namespace flexteach::excitation
