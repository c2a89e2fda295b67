#pragma once
// Integer bookkeeping shared by the count-based formats (CiA 402, Galil, C header, halstreamer):
// rounding to INT32 counts, increments whose sum is exact, and the controllers' cycle encodings.
//
// Rounding: P_k = round(x_k − x_ref) (half away from zero), x in counts, x_ref = 0 (absolute)
// or x_0 (relative to the start). Increments d_k = P_k − P_{k−1}: the rounding remainder
// x_k − x_ref − P_k (|·| <= 0.5 count) is carried into the next segment, so the increments never
// drift and Σ d_k = P_{N−1} exactly.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"

namespace flexteach::io::exporting {

struct RoundedCounts {
  std::vector<std::int32_t> positions;   // P_k, counts
  std::vector<std::int64_t> increments;  // d_k = P_k − P_{k−1}, k = 1 … N−1 (size N−1)
  double max_remainder = 0.0;            // counts, max |x_k − x_ref − P_k| (<= 0.5)
  std::int64_t peak_increment = 0;       // counts, max |d_k|
  std::size_t peak_increment_index = 0;  // k of the peak increment
  [[nodiscard]] std::int64_t finalCount() const { return positions.empty() ? 0 : positions.back(); }
};

// Errors: kInvalidArgument when a value is not finite or a rounded position does not fit INT32
// (the message names the sample k, its time k·cycle in s, the value and the INT32 range).
Result<RoundedCounts> roundCounts(const Eigen::VectorXd& counts, bool relative, double cycle);

// CiA 402 object 0x60C2 "interpolation time period": cycle = mantissa · 10^exponent s,
// 0x60C2:01 mantissa UNSIGNED8 (1 … 255), 0x60C2:02 exponent INTEGER8 (here −12 … 0).
struct CiaCycle {
  int mantissa = 0;  // 0x60C2:01
  int exponent = 0;  // 0x60C2:02
  [[nodiscard]] double seconds() const;
};
// The encoding with the largest exponent that represents `cycle` exactly (to 1e-9 relative), or
// the one with the forced exponent. Errors: kInvalidArgument when none exists (e.g. 62.5 µs
// would need mantissa 625 > 255), naming the cycle and the nearest representable values.
Result<CiaCycle> encodeCiaCycle(double cycle, std::optional<int> exponent = std::nullopt);

// Galil contour segment time: 2^dt samples of TM µs, dt = 1 … 8.
struct GalilTiming {
  int dt = 0;                 // DT n
  double tm_us = 0.0;         // µs
  double segment_time = 0.0;  // s, 2^dt · TM
  bool resampled = false;     // segment_time differs from the signal's period
};
// With `cycle`: it must equal 2^n·TM for n = 1 … 8 (else kInvalidArgument listing the allowed
// values). Without: T itself when it is 2^n·TM, else the smallest 2^n·TM >= T (resampled), or
// kInvalidArgument when T > 256·TM.
Result<GalilTiming> chooseGalilTiming(double T, std::optional<double> cycle, double tm_us);

}  // namespace flexteach::io::exporting
