#pragma once
// Hosono's numerical inversion of the Laplace transform with the Euler transformation
// (docs/design.md §8, P2 §3, eq. 19–27 as corrected in §10):
//
//   f^(k,m)(t) = (e^a/t) [ Σ_{n=1}^{k−1} F_n + 2^(−m−1) Σ_{n=0}^{m} A_{m,n} F_{k+n} ],
//   F_n = (−1)^n Im F((a + j(n − ½)π)/t),  A_{m,m} = 1,  A_{m,n−1} = A_{m,n} + C(m+1, n).
//
// Assumptions: f is real, F is analytic for Re s ≥ a/t (remove right-half-plane poles first,
// see principal_parts.hpp), t > 0.
//
// Accuracy (double precision, measured in tests/core/laplace against exact pairs):
//  - discretisation: the exact identity f_ec = f(t) − e^(−2a) f(3t) + e^(−4a) f(5t) − …,
//    i.e. ≈ e^(−2a)|f(3t)| (4e−11·|f(3t)| at a = 12); reported as −e^(−2a) f(3t);
//  - round-off ≈ ε e^a (Σ|F(s_n)|)/t, i.e. ~1e−11…1e−10 at a = 12: a above ~15 buys nothing;
//  - truncation: for smooth transforms (1/s, 1/(s+1), ω/(s²+ω²), 1/√s, rational functions
//    with stable poles) the defaults a = 12, k = 20, m = 15 give |error| ≲ 1e−10·max(1,|f(3t)|),
//    provided the nodes (n − ½)π/t pass the poles before the Euler tail: k ≳ 20 + t·max|Im p|/π
//    (oscillating f at large t needs a larger k, e.g. 40 for t·|Im p| = 45, or adaptive);
//    transforms with delays or time functions with kinks (e^(−s)/s², bang-bang) converge only
//    algebraically in k (about 1e−6 at k = 20, 1e−8…1e−9 at k ≈ 1000); use the adaptive mode.
// Every value carries both estimates: truncation f^(k,m+1) − f^(k,m) and discretisation
// −e^(−2a) f(3t) (computed with the same a, m and the initial k at 3t), plus the round-off floor
// 8ε (e^a/t) Σ|F(s_n)|. In the adaptive mode k doubles from `k`; the truncation estimate is then
// the larger of f^(k,m+1) − f^(k,m) and f^(k,m) − f^(k/2,m) (the m+1 difference alone reads
// 2–4 times low for kinked functions), and k stops when it is <= tolerance (and the step
// before was <= 16·tolerance: one small step can be chance) or k = k_max.
// Measured rates (tests): e^(−s)/s² error ≈ 1e−6 at k = 1000, 1e−7 at k = 4000 (≈ k^−1.7);
// bang-bang ≈ 6e−9 at k = 1000 (≈ k^−3).
//
// Errors: kInvalidArgument (options out of range, t not finite or ≤ 0, naming the field, value
// and range); kNotConverged never (a missed tolerance is reported in the result, not an error);
// kInvalidArgument when F returns a non-finite value (the message names s); kCancelled.

#include <atomic>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/laplace/transform.hpp"

namespace flexteach::laplace {

// The ranges of the options: one truth for HosonoOptions::validate, the project file's "ilt"
// section (arm::IltSettings) and the options of `flexteach-cli ilt`. k_max bounds the work and
// the memory per time point (2·(k + m) evaluations of F).
inline constexpr double kHosonoMinA = 1.0;
inline constexpr double kHosonoMaxA = 40.0;
inline constexpr int kHosonoMaxM = 60;
inline constexpr int kHosonoMaxTerms = 65536;  // k and k_max

struct HosonoOptions {
  double a = 12.0;           // contour abscissa times t (dimensionless), in [1, 40]
  int k = 20;                // terms summed before the Euler tail, in [1, 65536]
  int m = 15;                // order of the Euler transformation, in [0, 60]
  bool adaptive = false;     // double k from `k` until |truncation| <= tolerance or k_max
  double tolerance = 1e-10;  // adaptive target for |truncation error| (unit of f), > 0
  int k_max = 8192;          // adaptive cap, in [k, 65536]
  bool estimate_discretisation = true;  // evaluate f(3t) (doubles the cost)
  // Return the corrected value f + e^(−2a) f(3t) (needs estimate_discretisation): the
  // discretisation error falls to ≈ e^(−4a)|f(5t)|, so a smaller a (8) with its lower round-off
  // floor ε·e^a reaches 1e−12-level errors on smooth transforms. discretisation_error then
  // reports e^(−4a)·f(3t) as the estimate of what is left.
  bool correct_discretisation = false;
  int threads = 2;                            // worker threads for many t, in [1, 64]
  const std::atomic<bool>* cancel = nullptr;  // checked between time points: kCancelled

  // Messages name the field with the prefix `ilt.` ("ilt.a must be in [1, 40], got 0").
  [[nodiscard]] Result<void> validate() const;
};

// Inverts F at every t (s, each finite and > 0). Vectorised over t on `threads` threads.
Result<IltResult> hosonoInvert(const Transform& F, const std::vector<double>& t,
                               const HosonoOptions& options = {});

// The Euler weights A_{m,n}, n = 0…m (exposed for tests: m = 2 gives 7, 4, 1).
std::vector<double> eulerWeights(int m);

}  // namespace flexteach::laplace
