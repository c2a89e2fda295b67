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

// Galil DMC contour mode (CM/DT/CD).
struct GalilParams {
  double tm_us = 1000.0;  // µs, the controller's servo sample time TM (31.25 … 20000)
  char axis = 'A';        // A … H
  std::int64_t max_increment = 32767;  // counts, |CD increment| allowed per segment (1 … 2^31−1)
  std::size_t max_lines = 4000;        // program lines before a warning (DMC-40x0: 4000)
};

// CiA 402 position table (cyclic synchronous position 0x607A / interpolated position 0x60C1).
struct Cia402Params {
  bool relative = false;               // targets relative to the first sample (else absolute)
  std::optional<int> exponent;         // force 0x60C2:02 (e.g. −3); else the largest that fits
  std::vector<double> allowed_cycles;  // s, the drive family's accepted cycles; empty: any
};

// PVT segments (Delta Tau PMAC and the plain table).
struct PvtParams {
  double segment_time = 0.001;  // s, decimated segment time (>= the signal's period, <= 4.095 s)
  int pmac_program = 1;         // PMAC motion program number (1 … 32767)
  char pmac_axis = 'X';         // PMAC axis letter (A … Z)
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
  // cia402/galil without unit counts, Galil TM or axis out of range, bad C identifier, …
  [[nodiscard]] Result<void> validate() const;
  // Output units per rad, including the sign (see the top of this file).
  [[nodiscard]] double scale() const;
  // Whether the format writes integer counts (and so needs unit counts).
  [[nodiscard]] bool needsCounts() const;
};

}  // namespace flexteach::io::exporting
