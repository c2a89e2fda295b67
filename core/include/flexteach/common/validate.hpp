#pragma once
// Checks of scalar parameters. Each failure message names the field, the value and what is
// allowed, e.g. "drive.J_L must be > 0 kg·m², got -1e-05".

#include <string>
#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach {

// Formats a double the way messages show it: shortest round-trip-ish %.6g ("nan", "inf" too).
std::string formatNumber(double value);
// `value` rounded to `digits` significant decimal digits (clamped to 1 … 17), exactly as its
// decimal text reads back (so 304.9886909 at 4 digits is the double of "305"); NaN, ±inf and 0
// unchanged.
// kTowardZero truncates instead (e.g. a largest-safe value that must not grow: 304.9886909 at 4
// digits → 304.9).
enum class Rounding { kNearest, kTowardZero };
double roundSignificant(double value, int digits, Rounding mode = Rounding::kNearest);
// A fitted value rounded to what its standard error says is known: down to the decade of se/10
// (two significant digits of se), e.g. 0.600124 ± 0.00031 → 0.60012; 6 significant digits when
// se is not finite and > 0. The result differs from value by at most se/20.
double roundToUncertainty(double value, double se);

// Appends the shortest text that reads back (strtod) to exactly `value` (std::to_chars), e.g.
// "0.00025" where %.17g writes "0.00025000000000000001"; plain decimals for 1e-4 <= |x| < 1e15,
// else the shortest of plain and exponent form ("1.5e-05"); "nan", "inf", "-inf". For data files
// (CSV), where every digit must survive and none should be noise.
void appendRoundTrip(std::string& out, double value);

// value must be finite and > 0.
Result<void> requirePositive(std::string_view field, double value, std::string_view unit);
// value must be finite and >= 0.
Result<void> requireNonNegative(std::string_view field, double value, std::string_view unit);
// value must be finite.
Result<void> requireFinite(std::string_view field, double value, std::string_view unit);
// An integer in [lo, hi]: "ilt.k must be in [1, 65536], got 0".
Result<void> requireIntInRange(std::string_view field, long long value, long long lo, long long hi);
// value must be finite and in [lo, hi].
Result<void> requireInRange(std::string_view field, double value, double lo, double hi,
                            std::string_view unit);

}  // namespace flexteach
