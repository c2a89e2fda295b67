#include "flexteach/compensation/compensation_params.hpp"

#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::compensation {

Result<void> CompensationParams::validate() const {
  if (auto r = requirePositive("compensation.gamma", gamma, "rad/s"); !r) return r;
  if (auto r = requireInRange("compensation.gamma", gamma, kMinGamma, kMaxGamma, "rad/s"); !r)
    return r;
  if (auto r =
          requireInRange("compensation.spike_window_gamma", spike_window_gamma, 1.0, 1000.0, "");
      !r) {
    return r;
  }
  return {};
}

std::string_view methodName(Method method) {
  switch (method) {
    case Method::kExact:
      return "exact";
    case Method::kZoh:
      return "zoh";
    case Method::kFoh:
      return "foh";
    case Method::kTustin:
      return "tustin";
    case Method::kNone:
      return "none";
  }
  return "exact";
}

Result<Method> parseMethod(std::string_view text) {
  for (Method m : {Method::kExact, Method::kZoh, Method::kFoh, Method::kTustin, Method::kNone}) {
    if (text == methodName(m)) return m;
  }
  return failAt(ErrorCode::kInvalidArgument, "compensation.method",
                "compensation.method must be one of exact, zoh, foh, tustin, none, got \"" +
                    std::string(text) + "\"");
}

std::string_view targetName(Target target) { return target == Target::kMotor ? "motor" : "load"; }

Result<Target> parseTarget(std::string_view text) {
  if (text == "load") return Target::kLoad;
  if (text == "motor") return Target::kMotor;
  return failAt(
      ErrorCode::kInvalidArgument, "compensation.target",
      "compensation.target must be \"load\" or \"motor\", got \"" + std::string(text) + "\"");
}

}  // namespace flexteach::compensation
