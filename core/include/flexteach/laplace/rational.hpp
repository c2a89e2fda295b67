#pragma once
// A rational transform with an optional delay, F(s) = e^(−sτ) N(s)/D(s), as the CLI's `ilt`
// command takes it: coefficients highest power first.

#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

struct RationalParams {
  std::vector<double> num;  // c_n … c_0, highest power first
  std::vector<double> den;  // d_m … d_0, highest power first
  double delay = 0.0;       // s, τ >= 0
  // Errors (kInvalidArgument, naming the field): empty or non-finite coefficients, a zero
  // denominator ("den must not be the zero polynomial"), a negative or non-finite delay, and an
  // improper function (degree of num >= degree of den: its inverse holds impulses).
  [[nodiscard]] Result<void> validate() const;
};

// The callable F(s) (Horner in complex arithmetic). Call validate() first.
Transform rationalTransform(const RationalParams& params);

}  // namespace flexteach::laplace
