#include <string>

#include "flexteach/arm/arm_project.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/laplace/hosono.hpp"

namespace flexteach::arm {

Result<void> ArmParams::validate() const {
  if (auto r = requirePositive("arm.E", E, "Pa"); !r) return r;
  if (auto r = requirePositive("arm.rho", rho, "kg/m³"); !r) return r;
  if (auto r = requirePositive("arm.b", b, "m"); !r) return r;
  if (auto r = requirePositive("arm.h", h, "m"); !r) return r;
  if (auto r = requirePositive("arm.l", l, "m"); !r) return r;
  if (auto r = requireNonNegative("arm.c", c, "s"); !r) return r;
  if (auto r = requireNonNegative("arm.M_p", M_p, "kg"); !r) return r;
  if (auto r = requireNonNegative("arm.J_p", J_p, "kg·m²"); !r) return r;
  if (auto r = requirePositive("arm.gear_ratio", gear_ratio, ""); !r) return r;
  return {};
}

std::string_view tipProfileName(TipProfile profile) {
  return profile == TipProfile::kRestToRest ? "rest_to_rest" : "bang_bang";
}

Result<TipProfile> parseTipProfile(std::string_view text) {
  if (text == "bang_bang") return TipProfile::kBangBang;
  if (text == "rest_to_rest") return TipProfile::kRestToRest;
  return failAt(ErrorCode::kParse, "tip_motion.profile",
                "tip_motion.profile must be \"bang_bang\" or \"rest_to_rest\", "
                "got \"" +
                    std::string(text) + "\"");
}

Result<void> TipMotion::validate() const {
  if (auto r = requirePositive("tip_motion.duration", duration, "s"); !r) return r;
  if (auto r = requireNonNegative("tip_motion.delay", delay, "s"); !r) return r;
  if (distance) {
    if (auto r = requireFinite("tip_motion.distance", *distance, "m"); !r) return r;
    if (*distance == 0.0) {
      return failAt(ErrorCode::kInvalidArgument, "tip_motion.distance",
                    "tip_motion.distance must be non-zero m (or null for the normalised target), "
                    "got 0");
    }
  }
  if (auto r = requirePositive("tip_motion.v_max", v_max, "m/s"); !r) return r;
  if (auto r = requirePositive("tip_motion.a_max", a_max, "m/s²"); !r) return r;
  if (j_max) {
    if (auto r = requirePositive("tip_motion.j_max", *j_max, "m/s³"); !r) return r;
    if (profile != TipProfile::kRestToRest) {
      return failAt(ErrorCode::kInvalidArgument, "tip_motion.j_max",
                    "tip_motion.j_max needs profile \"rest_to_rest\" (the planner's S-curve), got "
                    "profile \"" +
                        std::string(tipProfileName(profile)) + "\"");
    }
  }
  if (auto r = requirePositive("tip_motion.T", T, "s"); !r) return r;
  if (auto r = requireNonNegative("tip_motion.settle_time", settle_time, "s"); !r) return r;
  return {};
}

Result<void> IltSettings::validate() const {
  using laplace::kHosonoMaxTerms;
  if (auto r = requireInRange("ilt.a", a, laplace::kHosonoMinA, laplace::kHosonoMaxA, ""); !r) {
    return r;
  }
  if (auto r = requireIntInRange("ilt.k", k, 1, kHosonoMaxTerms); !r) return r;
  if (auto r = requireIntInRange("ilt.m", m, 0, laplace::kHosonoMaxM); !r) return r;
  if (auto r = requirePositive("ilt.tolerance", tolerance, "rad"); !r) return r;
  if (auto r = requireIntInRange("ilt.k_max", k_max, k, kHosonoMaxTerms); !r) return r;
  if (auto r = requireIntInRange("ilt.removed_poles", removed_poles, 0, kMaxRemovedPoles); !r)
    return r;
  if (auto r = requireIntInRange("ilt.modes", modes, 1, kMaxModes); !r) return r;
  return {};
}

Result<void> ArmProject::validate() const {
  if (auto r = arm.validate(); !r) return r;
  if (auto r = tip_motion.validate(); !r) return r;
  return ilt.validate();
}

}  // namespace flexteach::arm
