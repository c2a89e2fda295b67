#include "flexteach/belt/belt_params.hpp"

#include <cmath>

#include "flexteach/common/validate.hpp"

namespace flexteach::belt {

Result<void> BeltParams::validate() const {
  if (auto r = requirePositive("drive.Kp", Kp, "1/s"); !r) return r;
  if (auto r = requirePositive("drive.Kv", Kv, "N·m·s/rad"); !r) return r;
  if (auto r = requirePositive("drive.J_M", J_M, "kg·m²"); !r) return r;
  if (auto r = requirePositive("drive.J_L", J_L, "kg·m²"); !r) return r;
  if (auto r = requirePositive("drive.K_L", K_L, "N·m/rad"); !r) return r;
  if (auto r = requireNonNegative("drive.D_L", D_L, "N·m·s/rad"); !r) return r;
  return {};
}

double freeBeltFrequency(const BeltParams& p) {
  return std::sqrt(p.K_L * (1.0 / p.J_M + 1.0 / p.J_L));
}

}  // namespace flexteach::belt
