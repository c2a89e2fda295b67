#pragma once
// f and f′ by Hosono's FT from one set of evaluations of F (docs/design.md §8): the nodes
// s_n = (a + j(n − ½)π)/t are the same for F and for sF (whose inverse is f′ at t > 0), so the
// (expensive, e.g. transcendental) F is evaluated once per node and time, up to the larger k
// that the two series need. Used by the arm's hub inversion (θ and θ̇).
//
// Time points are handed out to the threads dynamically here and in hosonoInvert (their cost
// varies by two orders of magnitude in the adaptive mode, k from 20 to k_max).
//
// Accuracy: each series exactly as hosonoInvert of F and of sF (identical k sequence; the terms
// agree up to the rounding of s·F(s_n), ≲ 1 ulp each). Errors: those of hosonoInvert;
// kInvalidArgument when the two options' a differ, or `want` has the wrong size or an entry
// outside 0…3.

#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/principal_parts.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

struct IltPairResult {
  IltResult value;       // f, unit of f
  IltResult derivative;  // f′ (the inverse of sF at t > 0), unit of f per s
};

// Inverts F and sF at every t (s, each finite and > 0). want[i] selects what is computed at
// t[i]: 1 = f, 2 = f′, 3 = both, 0 = nothing (empty: both everywhere); points not wanted stay
// default (0) and do not enter k_reached, tolerance_met, max_error_estimate.
// `derivative_options` give f′'s k, m, adaptive, tolerance, k_max and estimates (a must equal
// options.a; threads and cancel are taken from `options`).
Result<IltPairResult> hosonoInvertWithDerivative(const Transform& F, const std::vector<double>& t,
                                                 const std::vector<char>& want,
                                                 const HosonoOptions& options,
                                                 const HosonoOptions& derivative_options);

// As hosonoInvertRemoving, for f and f′ together: s·F_r(s) differs from
// sF(s) − Σ p_n R_n/(s − p_n) by the constant Σ R_n, which is real for real poles and for
// conjugate pairs given together and so adds nothing to Im(·) at the nodes; the derivative's
// time function is that of the parts {p_n, p_n R_n}. Errors: those of hosonoInvertRemoving and
// hosonoInvertWithDerivative.
Result<IltPairResult> hosonoInvertRemovingWithDerivative(
    const Transform& F, const std::vector<PrincipalPart>& parts, PoleInverse kind,
    const std::vector<double>& t, const std::vector<char>& want, const HosonoOptions& options,
    const HosonoOptions& derivative_options);

}  // namespace flexteach::laplace
