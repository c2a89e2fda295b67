#pragma once
// Checks of scalar parameters. Each failure message names the field, the value and what is
// allowed, e.g. "drive.J_L must be > 0 kg·m², got -1e-05".

#include <string>
#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach {

// Formats a double the way messages show it: shortest round-trip-ish %.6g ("nan", "inf" too).
std::string formatNumber(double value);
// Appends the shortest text that reads back (strtod) to exactly `value` (std::to_chars), e.g.
// "0.00025" where %.17g writes "0.00025000000000000001"; "nan", "inf", "-inf" otherwise. For data
// files (CSV), where every digit must survive and none should be noise.
void appendRoundTrip(std::string& out, double value);

// value must be finite and > 0.
Result<void> requirePositive(std::string_view field, double value, std::string_view unit);
// value must be finite and >= 0.
Result<void> requireNonNegative(std::string_view field, double value, std::string_view unit);
// value must be finite.
Result<void> requireFinite(std::string_view field, double value, std::string_view unit);
// value must be finite and in [lo, hi].
Result<void> requireInRange(std::string_view field, double value, double lo, double hi,
                            std::string_view unit);

}  // namespace flexteach
