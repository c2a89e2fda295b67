#include "flexteach/arm/arm_project.hpp"
#include "flexteach/common/validate.hpp"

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

}  // namespace flexteach::arm
