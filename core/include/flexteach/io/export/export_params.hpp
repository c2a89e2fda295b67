#pragma once
// What to export and how to scale it (issue 7, docs/design.md §11): format, signal, unit, scaling,
// sign and the controller-specific settings. One aggregate, checked by validate().
//
// Scaling: value_out = sign · scale · θ, θ in rad (the signal's own unit), with
//   rad:    scale = 1
//   deg:    scale = 180/π
//   mm:     scale = 1000 · pulley_radius            (arc length on the pulley, pulley_radius in m)
//   counts: scale = counts_per_rev · gear_ratio / (2π)   (encoder counts; rounded, see counts.hpp)
// and sign = −1 when `invert`, else +1.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flexteach/common/error.hpp"

namespace flexteach::io::exporting {

enum class Format { kCsv, kJson, kCia402, kGalil, kPvt, kPmac, kLinuxCnc, kCHeader, kMat };
enum class Unit { kRad, kDeg, kMm, kCounts };
// kTaught: the taught data u (default); kObjective: r; kMotor: the arm's motor angle
// (gear ratio × hub angle). Used by the run adapters (pipeline/export_run.hpp).
enum class SignalKind { kTaught, kObjective, kMotor };

std::string_view formatName(Format format);  // "csv", "json", "cia402", …
Result<Format> parseFormat(std::string_view text);
std::string_view unitName(Unit unit);  // "rad", "deg", "mm", "counts"
Result<Unit> parseUnit(std::string_view text);
std::string_view signalKindName(SignalKind kind);  // "u", "r", "motor"
Result<SignalKind> parseSignalKind(std::string_view text);

// Galil DMC contour mode (CM/DT/CD; command reference limits, docs/export.md "Galil").
inline constexpr std::int64_t kGalilMaxIncrement = 32762;  // |CD n| <= 32762 counts per segment
inline constexpr int kGalilContourBuffer = 511;            // contour buffer depth, segments
struct GalilParams {
  // µs, the servo sample time TM the program runs at (31.25 … 20000). Required: without it the
  // export is refused, since a controller at another TM plays the move 2^k times slower/faster.
  std::optional<double> tm_us;
  // true: the program sets it (`TM n` before CM); false: TM is left alone (other axes are tuned
  // at it) and the program checks _TM and stops with a message when it differs.
  bool set_tm = true;
  char axis = 'A';                                  // A … H
  std::int64_t max_increment = kGalilMaxIncrement;  // counts, |CD| per segment (1 … 32762)
  int block = 128;               // segments sent after each wait for free buffer space (1 … 255)
  std::size_t max_lines = 4000;  // program lines before a warning (DMC-40x0: 4000)
};

// CiA 402 position table (cyclic synchronous position 0x607A / interpolated position 0x60C1).
struct Cia402Params {
  // Targets relative to the first sample (else absolute). For a drive that does not start at 0:
  // the master adds the actual position 0x6064 read before the start to every target.
  bool relative = false;
  int exponent = -3;  // 0x60C2:02 (−12 … 0); −3 (whole ms) is what most drives accept
  std::vector<double> allowed_cycles;  // s, the drive family's accepted cycles; empty: any
  // Velocity feed-forward column 0x60B1 (velocity offset, INTEGER32) in drive velocity units:
  // round(velocity_scale · v), v in counts/s (velocity_scale: drive units per count/s).
  bool velocity_feedforward = false;
  double velocity_scale = 1.0;
  // Torque feed-forward column 0x60B2 (torque offset, INTEGER16) in ‰ of the rated torque
  // 0x6076: round(1000 · τ / rated_torque), τ the signal's torque [N·m] (ExportSignal::torque).
  bool torque_feedforward = false;
  double rated_torque = 0.0;  // N·m (0x6076 is in mN·m); required (> 0) with torque_feedforward
};

// Delta Tau PMAC PVT segment time resolution (the PVT{data} command).
enum class PmacTimeBase {
  kWholeMs,   // PMAC (rounds PVT times to whole ms), Turbo PMAC with I42 = 1: 1 ms steps
  kQuarterUs  // Turbo PMAC with I42 = 0 (default): 0.25 µs steps, up to 4095.9998 ms
};
std::string_view pmacTimeBaseName(PmacTimeBase base);  // "ms", "quarter-us"
Result<PmacTimeBase> parsePmacTimeBase(std::string_view text);

// PVT segments (Delta Tau PMAC and the plain table).
struct PvtParams {
  double segment_time = 0.001;  // s, decimated segment time (>= the signal's period, <= 4.095 s)
  int pmac_program = 1;         // PMAC motion program number (1 … 32767)
  char pmac_axis = 'X';         // PMAC axis letter (A … Z)
  // PMAC: segment_time must be a whole number of these steps (else refused); the last, shorter
  // segment is lengthened to the next step.
  PmacTimeBase pmac_time_base = PmacTimeBase::kWholeMs;
};

struct ExportParams {
  Format format = Format::kCsv;
  SignalKind signal = SignalKind::kTaught;
  Unit unit = Unit::kRad;
  double counts_per_rev = 0.0;  // counts per encoder revolution; required (> 0) for counts
  double gear_ratio = 1.0;      // encoder revolutions per revolution of the exported angle
  double pulley_radius = 0.0;   // m; required (> 0) for mm
  bool invert = false;          // sign convention: true exports −θ
  std::optional<double> cycle;  // s, controller cycle; default the signal's period T
  GalilParams galil;
  Cia402Params cia402;
  PvtParams pvt;
  std::string c_name = "flexteach_taught_data";  // C identifier of the array (C header)

  // Errors (kInvalidArgument, naming the field, value and allowed range): missing or
  // non-positive counts_per_rev / pulley_radius for their unit, gear_ratio <= 0, cycle <= 0,
  // cia402/galil without unit counts, Galil TM missing (format galil) or out of range, Galil
  // axis, increment or block out of range, CiA 402 exponent, velocity scale or rated torque out
  // of range, bad C identifier, …
  [[nodiscard]] Result<void> validate() const;
  // Output units per rad, including the sign (see the top of this file).
  [[nodiscard]] double scale() const;
  // Whether the format writes integer counts (and so needs unit counts).
  [[nodiscard]] bool needsCounts() const;
};

}  // namespace flexteach::io::exporting
