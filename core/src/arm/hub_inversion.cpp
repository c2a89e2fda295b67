#include "flexteach/arm/hub_inversion.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "flexteach/common/validate.hpp"

namespace flexteach::arm {

using laplace::Complex;
using laplace::PrincipalPart;

namespace {

// Residue of e^(sτ)/(s^order G(s)) at a simple zero z of G (order 3 or 4).
Complex zeroResidue(const BeamModel& model, Complex z, double tau, int order = 3) {
  const Complex zp = order == 4 ? z * z * z * z : z * z * z;
  return std::exp(z * tau) / (zp * model.tipTransferDerivative(z));
}

}  // namespace

namespace {

Result<void> validateInversion(const TipTrajectory& tip, const std::vector<double>& t,
                               const HubInversionOptions& options) {
  if (auto r = options.ilt.validate(); !r) return fail(r.error());
  if (!(options.velocity_tolerance > 0) || !std::isfinite(options.velocity_tolerance)) {
    return fail(ErrorCode::kInvalidArgument, "velocity tolerance must be > 0 rad/s, got " +
                                                 formatNumber(options.velocity_tolerance));
  }
  if (options.velocity_every < 1) {
    return fail(ErrorCode::kInvalidArgument,
                "velocity_every must be >= 1, got " + std::to_string(options.velocity_every));
  }
  if (options.removed_poles < 0 || options.removed_poles > 40) {
    return failAt(
        ErrorCode::kInvalidArgument, "ilt.removed_poles",
        "ilt.removed_poles must be in [0, 40], got " + std::to_string(options.removed_poles));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || t[i] < 0) {
      return fail(ErrorCode::kInvalidArgument,
                  "t[" + std::to_string(i) + "] must be >= 0 s, got " + formatNumber(t[i]));
    }
  }
  for (const auto& sw : tip.switches) {
    if (!std::isfinite(sw.t) || !std::isfinite(sw.delta_a) || !std::isfinite(sw.delta_j) ||
        sw.t < 0) {
      return fail(ErrorCode::kInvalidArgument,
                  "the tip target must be finite and start at t >= 0, got a switch at t = " +
                      formatNumber(sw.t) + " s of " + formatNumber(sw.delta_a) + " 1/s²");
    }
  }
  return {};
}

// The principal parts of Θ at the removed right-half-plane poles σ (and of sΘ for θ̇), for the
// time axis shifted by out.shift, which is chosen here: far enough that the first pole kept is
// below the tolerance. Also fills out.removed (the residues on the caller's axis).
struct RemovedParts {
  std::vector<PrincipalPart> angle, velocity;
};
RemovedParts removePoles(const BeamModel& model, const TipTrajectory& tip,
                         const HubInversionOptions& options, HubInversion& out) {
  const int removed = options.removed_poles;
  const auto zeros = model.realZeros(removed + 1);
  auto residueAt = [&](double sigma, double shift) {
    const Complex s(sigma, 0.0);
    return std::exp(-s * shift) * tip.laplace(s) / model.tipTransferDerivative(s);
  };
  if (removed > 0 && static_cast<int>(zeros.size()) > removed) {
    const double sig = zeros[static_cast<std::size_t>(removed)].positive;
    const double R = std::abs(residueAt(sig, 0.0));
    const double need = std::log(R * std::exp(options.ilt.a) / (0.02 * options.ilt.tolerance));
    out.shift = std::max(0.0, need / sig);
  }
  RemovedParts parts;
  for (int n = 0; n < removed && n < static_cast<int>(zeros.size()); ++n) {
    const double sig = zeros[static_cast<std::size_t>(n)].positive;
    const Complex R = residueAt(sig, out.shift);
    parts.angle.push_back({Complex(sig, 0.0), R});
    parts.velocity.push_back({Complex(sig, 0.0), sig * R});
    out.removed.push_back({Complex(sig, 0.0), residueAt(sig, 0.0)});
  }
  return parts;
}

// Θ(s) e^(−s·shift) = Σ_j Δa_j e^(−s(t_j + shift))/(s³ G_tip(s)): the shift folded into the
// switch times (one complex exponential per switch, none for the shift).
laplace::Transform shiftedTheta(const BeamModel& model, const TipTrajectory& tip, double shift) {
  std::vector<trajectory::Switch> shifted = tip.switches;
  for (trajectory::Switch& sw : shifted) sw.t += shift;
  return [&model, shifted = std::move(shifted)](Complex s) {
    Complex w = 0.0;
    for (const trajectory::Switch& sw : shifted) {
      w += (sw.delta_j == 0.0 ? Complex(sw.delta_a) : sw.delta_a + sw.delta_j / s) *
           std::exp(-s * sw.t);
    }
    const Complex den = s * s * s * model.tipTransfer(s);
    const double n = std::norm(den);  // w/den without __divdc3 when |den|² is normal
    return std::isnormal(n) ? w * std::conj(den) / n : w / den;
  };
}

// The samples Hosono inverts: internal times t + shift > 0, with what each wants (1: θ, 2: θ̇).
struct InternalTimes {
  std::vector<double> t;
  std::vector<std::size_t> where;
  std::vector<char> want;
};
InternalTimes internalTimes(const std::vector<double>& t, double shift,
                            const HubInversionOptions& options) {
  InternalTimes it;
  const auto every = static_cast<std::size_t>(options.velocity_every);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] + shift > 0) {
      const char bits =
          static_cast<char>((options.angle ? 1 : 0) | (options.velocity && i % every == 0 ? 2 : 0));
      if (bits == 0) continue;
      it.t.push_back(t[i] + shift);
      it.where.push_back(i);
      it.want.push_back(bits);
    }
  }
  return it;
}

// t + shift <= 0: the anti-causal parts only. θ is continuous there (the tip starts later): the
// left limit −Σ R_n e^(σ_n t).
void fillAntiCausal(const std::vector<double>& t, const RemovedParts& parts,
                    const HubInversionOptions& options, HubInversion& out) {
  const auto every = static_cast<std::size_t>(options.velocity_every);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] + out.shift > 0) continue;
    Complex th = 0.0, v = 0.0;
    for (std::size_t q = 0; q < parts.angle.size(); ++q) {
      th -= parts.angle[q].residue * std::exp(parts.angle[q].pole * (t[i] + out.shift));
      v -= parts.velocity[q].residue * std::exp(parts.velocity[q].pole * (t[i] + out.shift));
    }
    if (options.angle) out.theta[static_cast<Eigen::Index>(i)] = th.real();
    if (options.velocity && i % every == 0) out.velocity[static_cast<Eigen::Index>(i)] = v.real();
  }
}

}  // namespace

Result<HubInversion> invertHubAngle(const BeamModel& model, const TipTrajectory& tip,
                                    const std::vector<double>& t,
                                    const HubInversionOptions& options) {
  if (auto v = validateInversion(tip, t, options); !v) return fail(v.error());
  HubInversion out;
  const RemovedParts parts = removePoles(model, tip, options, out);
  const laplace::Transform theta = shiftedTheta(model, tip, out.shift);
  const InternalTimes it = internalTimes(t, out.shift, options);
  const auto n = static_cast<Eigen::Index>(t.size());
  out.theta = Eigen::VectorXd::Zero(n);
  out.velocity = Eigen::VectorXd::Zero(n);
  out.error_estimate = Eigen::VectorXd::Zero(n);
  fillAntiCausal(t, parts, options, out);
  if (it.t.empty()) return out;
  // θ and θ̇ = L⁻¹{sΘ} from the same evaluations of Θ (the transcendental G_tip dominates).
  // The velocity converges more slowly in k (Θ·s ~ s^−1.5 at high frequency); rad/s errors of
  // velocity_tolerance are plenty for the swing-back and the accelerations.
  laplace::HosonoOptions vo = options.ilt;
  vo.tolerance = options.velocity_tolerance;
  vo.estimate_discretisation = false;
  auto r = laplace::hosonoInvertRemovingWithDerivative(
      theta, parts.angle, laplace::PoleInverse::kAntiCausal, it.t, it.want, options.ilt, vo);
  if (!r) return fail(r.error());
  const laplace::IltResult& rt = r->value;
  const laplace::IltResult& rv = r->derivative;
  for (std::size_t j = 0; j < it.t.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(it.where[j]);
    if (it.want[j] & 1) {
      out.theta[i] = rt.points[j].f;
      out.error_estimate[i] = rt.points[j].error_estimate;
    }
    if (it.want[j] & 2) out.velocity[i] = rv.points[j].f;
  }
  out.k_reached = std::max(rt.k_reached, rv.k_reached);
  out.tolerance_met = options.angle ? rt.tolerance_met : rv.tolerance_met;
  out.max_error_estimate = rt.max_error_estimate;
  return out;
}

double hubAngleResidueSeries(const BeamModel& model, const TipTrajectory& tip, double t,
                             int zeros) {
  const auto z = model.realZeros(zeros);
  const auto wz = model.imaginaryZero();
  double theta = 0.0;
  // p₃ for the acceleration jumps; p₄ (1/(s⁴G_tip): τ³/6 + h₂τ + …) for the jerk jumps.
  auto p = [&](double tau, int order) {
    Complex v = 0.0;
    if (tau > 0) {
      v = order == 3 ? 0.5 * tau * tau + model.h2() : tau * tau * tau / 6.0 + model.h2() * tau;
      for (const RealZero& r : z) v += zeroResidue(model, Complex(r.negative, 0.0), tau, order);
      if (wz) v += 2.0 * zeroResidue(model, Complex(0.0, *wz), tau, order).real();
    } else if (tau < 0) {
      for (const RealZero& r : z) v -= zeroResidue(model, Complex(r.positive, 0.0), tau, order);
    }
    return v.real();
  };
  for (const auto& sw : tip.switches) {
    const double tau = t - sw.t;
    if (sw.delta_a != 0.0) theta += sw.delta_a * p(tau, 3);
    if (sw.delta_j != 0.0) theta += sw.delta_j * p(tau, 4);
  }
  return theta;
}

}  // namespace flexteach::arm
