#pragma once
// Removal of right-half-plane poles before a numerical inversion (docs/design.md §8, §9.3).
//
// Hosono's contour for time t is Re s = a/t: every singularity of F must lie to its left, for
// every t. A pole p with Re p > 0 crosses it for small t. Write
//   F(s) = F_r(s) + Σ_n R_n/(s − p_n),
// invert F_r (analytic at the p_n) and add back the time function of the principal parts that
// belongs to the inverse you want:
//   causal      (region of convergence right of every p_n):  + Σ R_n e^(p_n t) for t > 0;
//   anti-causal (region of convergence left of the p_n, the stable non-causal inverse):
//               − Σ R_n e^(p_n t) for t < 0, nothing for t > 0.
// Conjugate pairs must be given together (the sum is then real); the real part is returned.
// Accuracy: the subtraction is exact up to rounding (|R_n/(s − p_n)| relative to |F|); the
// added back terms are exact.

#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/hosono.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

struct PrincipalPart {
  Complex pole;     // p_n, 1/s
  Complex residue;  // R_n = lim (s − p_n) F(s), unit of f times 1/s
};

enum class PoleInverse { kCausal, kAntiCausal };

// F_r(s) = F(s) − Σ R_n/(s − p_n). The returned callable copies F and the parts.
Transform removePrincipalParts(Transform F, std::vector<PrincipalPart> parts);

// The time function of Σ R_n/(s − p_n) for the chosen inverse, at t (s); see above. At t = 0
// the mean of the left and right limits.
double principalPartsTime(const std::vector<PrincipalPart>& parts, double t, PoleInverse kind);

// Inverts F (with the parts removed and their time functions added back) at t > 0 by Hosono's
// FT. Errors: those of hosonoInvert; kInvalidArgument when a pole is not finite.
Result<IltResult> hosonoInvertRemoving(const Transform& F, const std::vector<PrincipalPart>& parts,
                                       PoleInverse kind, const std::vector<double>& t,
                                       const HosonoOptions& options = {});

}  // namespace flexteach::laplace
