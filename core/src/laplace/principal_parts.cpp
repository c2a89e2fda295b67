#include "flexteach/laplace/principal_parts.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "flexteach/common/validate.hpp"
#include "flexteach/laplace/hosono_pair.hpp"

namespace flexteach::laplace {

Transform removePrincipalParts(Transform F, std::vector<PrincipalPart> parts) {
  return [F = std::move(F), parts = std::move(parts)](Complex s) {
    Complex v = F(s);
    for (const PrincipalPart& p : parts) {
      // R/(s − p) as R·conj(d)/|d|² (no __divdc3; the contour stays well away from the poles,
      // so |d|² is a normal number, else the library division).
      const Complex d = s - p.pole;
      const double n = std::norm(d);
      v -= std::isnormal(n) ? p.residue * std::conj(d) / n : p.residue / d;
    }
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

namespace {

Result<void> checkParts(const std::vector<PrincipalPart>& parts) {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PrincipalPart& p = parts[i];
    auto text = [](Complex z) {
      return formatNumber(z.real()) + (z.imag() < 0 ? " - " : " + ") +
             formatNumber(std::abs(z.imag())) + "j";
    };
    const bool pole_ok = std::isfinite(p.pole.real()) && std::isfinite(p.pole.imag());
    const bool residue_ok = std::isfinite(p.residue.real()) && std::isfinite(p.residue.imag());
    // Say which of the two is not finite: a finite pole quoted as "must be finite" misleads.
    if (!pole_ok || !residue_ok) {
      return fail(ErrorCode::kInvalidArgument,
                  "removed pole " + std::to_string(i) + (pole_ok ? " = " : " is not finite: ") +
                      text(p.pole) +
                      (residue_ok ? ""
                                  : (pole_ok ? ", its residue is not finite: " : ", residue ") +
                                        text(p.residue)) +
                      " (the model's values overflow a double)");
    }
  }
  return {};
}

}  // namespace

Result<IltResult> hosonoInvertRemoving(const Transform& F, const std::vector<PrincipalPart>& parts,
                                       PoleInverse kind, const std::vector<double>& t,
                                       const HosonoOptions& options) {
  if (auto c = checkParts(parts); !c) return fail(c.error());
  auto r = hosonoInvert(removePrincipalParts(F, parts), t, options);
  if (!r) return r;
  for (IltPoint& p : r->points) p.f += principalPartsTime(parts, p.t, kind);
  // The discretisation estimate refers to the inverted F_r; the added terms are exact.
  return r;
}

Result<IltPairResult> hosonoInvertRemovingWithDerivative(
    const Transform& F, const std::vector<PrincipalPart>& parts, PoleInverse kind,
    const std::vector<double>& t, const std::vector<char>& want, const HosonoOptions& options,
    const HosonoOptions& derivative_options) {
  if (auto c = checkParts(parts); !c) return fail(c.error());
  auto r = hosonoInvertWithDerivative(removePrincipalParts(F, parts), t, want, options,
                                      derivative_options);
  if (!r) return r;
  std::vector<PrincipalPart> dparts = parts;
  for (PrincipalPart& p : dparts) p.residue *= p.pole;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char bits = want.empty() ? char{3} : want[i];
    if (bits & 1) r->value.points[i].f += principalPartsTime(parts, t[i], kind);
    if (bits & 2) r->derivative.points[i].f += principalPartsTime(dparts, t[i], kind);
  }
  return r;
}

}  // namespace flexteach::laplace
