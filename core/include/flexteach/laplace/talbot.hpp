#pragma once
// The fixed Talbot method (Abate & Valkó 2004) for comparison with Hosono's FT:
//   r = 2M/(5t), θ_j = jπ/M, s_j = rθ_j(cot θ_j + i), σ_j = θ_j + (θ_j cot θ_j − 1) cot θ_j,
//   f(t) ≈ (r/M) [ ½ F(r) e^(rt) + Σ_{j=1}^{M−1} Re( e^(t s_j) F(s_j) (1 + iσ_j) ) ].
// The contour wraps around the negative real axis: F must be analytic outside it (poles and
// branch cuts on or near the negative real axis are fine). It is NOT suited to delays e^(−sτ)
// (they grow on the contour's left part) nor to poles with Re s > 0 beyond r.
// Poles off the real axis must lie inside the contour: for a pole p this needs roughly
// t·|Im p| <= M/3 (e.g. sin 3t with M = 24 is good to 5e−11 for t <= 2.7 s and wrong beyond).
// Accuracy in double precision: ~1e−10 relative for smooth transforms at the default M = 24;
// the round-off floor ε·e^(0.4M) grows with M (M = 32 gives ~1e−10…1e−11, M > 40 gets worse).
// truncation_error reports f_M − f_(M−8), roundoff_error ε·e^(rt)·max|F|·r; discretisation 0.
// Errors: kInvalidArgument (M outside [12, 80], t not finite or ≤ 0, F not finite), kCancelled.

#include <atomic>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

struct TalbotOptions {
  int M = 24;       // number of nodes, in [12, 80]
  int threads = 2;  // in [1, 64]
  const std::atomic<bool>* cancel = nullptr;
  [[nodiscard]] Result<void> validate() const;
};

Result<IltResult> talbotInvert(const Transform& F, const std::vector<double>& t,
                               const TalbotOptions& options = {});

}  // namespace flexteach::laplace
