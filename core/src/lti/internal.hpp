#pragma once
// Helpers shared by the lti sources; not part of the public API.

#include <string>
#include <string_view>

#include "flexteach/common/error.hpp"
#include "flexteach/lti/polynomial.hpp"

namespace flexteach::lti::detail {

// kInvalidArgument naming `what` unless every coefficient of p is finite.
Result<void> requireFiniteCoefficients(const Polynomial& p, std::string_view what);

// kInvalidArgument unless p is finite and not the zero polynomial.
Result<void> requireNonZeroPolynomial(const Polynomial& p, std::string_view what);

}  // namespace flexteach::lti::detail
