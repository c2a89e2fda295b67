#pragma once
// Input shapers (Singer–Seering ZV/ZVD, Singhose EI, and MZV as Klipper uses it), designed on one
// vibration mode and applied to the exact objective, for comparison with FlexTeach's
// feed-forward (issue 9). A shaper is a sequence of impulses (t_i >= 0, a_i > 0, Σ a_i = 1); the
// shaped reference is r_s(t) = Σ a_i r(t − t_i).
//
// Designs for a mode of natural frequency f (Hz) and damping ζ, ω_d = 2πf√(1−ζ²), T_d = 2π/ω_d,
// K = exp(−ζπ/√(1−ζ²)):
//   ZV:  a ∝ [1, K],            t = [0, T_d/2]
//   ZVD: a ∝ [1, 2K, K²],       t = [0, T_d/2, T_d]
//   EI:  a ∝ [(1+V)/4, (1−V)K/2, (1+V)K²/4], t = [0, T_d/2, T_d]   (V: vibration tolerance)
//   MZV: a ∝ [1−1/√2, (√2−1)K', (1−1/√2)K'²] with K' = exp(−0.75ζπ/√(1−ζ²)),
//        t = [0, 0.375 T_d, 0.75 T_d]
// ZV and ZVD leave no residual vibration at the design mode (exactly, for any ζ < 1); EI leaves
// V (relative) at the design mode of an undamped plant and widens the band where it stays below V.

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::tuning {

enum class ShaperType { kZv, kZvd, kEi, kMzv };
std::string_view shaperName(ShaperType type);  // "ZV", "ZVD", "EI", "MZV"
inline constexpr ShaperType kAllShapers[] = {ShaperType::kZv, ShaperType::kZvd, ShaperType::kEi,
                                             ShaperType::kMzv};

struct Impulse {
  double t = 0.0;  // s
  double a = 0.0;  // weight, > 0; the weights sum to 1
};

struct InputShaper {
  ShaperType type = ShaperType::kZv;
  double frequency_hz = 0.0;  // design mode: natural frequency
  double damping = 0.0;       // design mode: damping ratio
  std::vector<Impulse> impulses;
  [[nodiscard]] double duration() const { return impulses.empty() ? 0.0 : impulses.back().t; }
};

struct ShaperParams {
  ShaperType type = ShaperType::kZv;
  double frequency_hz = 0.0;                    // Hz, finite > 0
  double damping = 0.0;                         // [0, 1)
  double vibration_tolerance = 0.05;            // EI's V, in (0, 1)
  [[nodiscard]] Result<void> validate() const;  // kInvalidArgument naming the field and value
};

Result<InputShaper> designShaper(const ShaperParams& params);

// Residual vibration left by the shaper on a mode (f, ζ), relative to the unshaped input
// (Singer–Seering): V = e^{−ζω t_n} |Σ a_i e^{ζω t_i} e^{jω_d t_i}|, ω = 2πf; 1 for a single
// impulse, 0 for a perfect cancellation. Accuracy: rounding (~1e-15).
double residualVibrationRatio(const InputShaper& shaper, double frequency_hz, double damping);

// Samples k = 0 … n−1 at t = kT of r_s = Σ a_i r(t − t_i), with r evaluated exactly from its
// piecewise-quadratic form (r(t) = r(0) for t < 0, the final position after the end).
Eigen::VectorXd shapeObjective(const InputShaper& shaper, const trajectory::PiecewiseQuadratic& r,
                               double T, Eigen::Index n);

}  // namespace flexteach::tuning
