#include "flexteach/laplace/principal_parts.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "flexteach/common/validate.hpp"

namespace flexteach::laplace {

Transform removePrincipalParts(Transform F, std::vector<PrincipalPart> parts) {
  return [F = std::move(F), parts = std::move(parts)](Complex s) {
    Complex v = F(s);
    for (const PrincipalPart& p : parts) v -= p.residue / (s - p.pole);
    return v;
  };
}

double principalPartsTime(const std::vector<PrincipalPart>& parts, double t, PoleInverse kind) {
  Complex sum = 0.0;
  for (const PrincipalPart& p : parts) {
    const Complex e = p.residue * std::exp(p.pole * t);
    if (kind == PoleInverse::kCausal) {
      if (t > 0) sum += e;
      if (t == 0) sum += 0.5 * e;
    } else {
      if (t < 0) sum -= e;
      if (t == 0) sum -= 0.5 * e;
    }
  }
  return sum.real();
}

Result<IltResult> hosonoInvertRemoving(const Transform& F, const std::vector<PrincipalPart>& parts,
                                       PoleInverse kind, const std::vector<double>& t,
                                       const HosonoOptions& options) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PrincipalPart& p = parts[i];
    if (!std::isfinite(p.pole.real()) || !std::isfinite(p.pole.imag()) ||
        !std::isfinite(p.residue.real()) || !std::isfinite(p.residue.imag())) {
      return fail(ErrorCode::kInvalidArgument,
                  "removed pole " + std::to_string(i) + " must be finite, got " +
                      formatNumber(p.pole.real()) + " + " + formatNumber(p.pole.imag()) + "j");
    }
  }
  auto r = hosonoInvert(removePrincipalParts(F, parts), t, options);
  if (!r) return r;
  for (IltPoint& p : r->points) p.f += principalPartsTime(parts, p.t, kind);
  // The discretisation estimate refers to the inverted F_r; the added terms are exact.
  return r;
}

}  // namespace flexteach::laplace
