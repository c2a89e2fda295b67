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

struct CompensationParams {
  Method method = Method::kExact;
  double gamma = 130.0;  // rad/s, the four coincident poles of H lie at −gamma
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
