#pragma once
// Parameters of the feed-forward compensator F = H/G (P1 eq. 11–12, docs/design.md §5).

#include <string_view>

#include "flexteach/common/error.hpp"

namespace flexteach::compensation {

// kExact: closed form of F applied to the piecewise-quadratic objective (default).
// kZoh, kFoh, kTustin: F discretised and run on the samples r(kT). kNone: u = r.
enum class Method { kExact, kZoh, kFoh, kTustin, kNone };
// Which output the compensator inverts: the load (F = H/G_L) or the motor (F = H/G_M).
enum class Target { kLoad, kMotor };

// γ, rad/s: the default (the paper's) and the range a project may give. Above kMaxGamma the filter
// is faster than any servo period could represent.
inline constexpr double kDefaultGamma = 130.0;
inline constexpr double kMinGamma = 1e-3;
inline constexpr double kMaxGamma = 1e6;

struct CompensationParams {
  Method method = Method::kExact;
  double gamma = kDefaultGamma;  // rad/s, the four coincident poles of H lie at −gamma
  Target target = Target::kLoad;
  // Spike window W = spike_window_gamma / gamma (docs/design.md §7).
  double spike_window_gamma = 12.0;

  [[nodiscard]] Result<void> validate() const;
};

std::string_view methodName(Method method);
Result<Method> parseMethod(std::string_view text);
std::string_view targetName(Target target);
Result<Target> parseTarget(std::string_view text);

}  // namespace flexteach::compensation
