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

Result<HubInversion> invertHubAngle(const BeamModel& model, const TipTrajectory& tip,
                                    const std::vector<double>& t,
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
  const int removed = options.removed_poles;
  const auto zeros = model.realZeros(removed + 1);
  // Residues of Θ at the RHP poles σ₊ for the caller's time axis.
  auto residueAt = [&](double sigma, double shift) {
    const Complex s(sigma, 0.0);
    return std::exp(-s * shift) * tip.laplace(s) / model.tipTransferDerivative(s);
  };
  HubInversion out;
  if (removed > 0 && static_cast<int>(zeros.size()) > removed) {
    const double sig = zeros[static_cast<std::size_t>(removed)].positive;
    const double R = std::abs(residueAt(sig, 0.0));
    const double need = std::log(R * std::exp(options.ilt.a) / (0.02 * options.ilt.tolerance));
    out.shift = std::max(0.0, need / sig);
  }
  std::vector<PrincipalPart> parts, vparts;
  for (int n = 0; n < removed && n < static_cast<int>(zeros.size()); ++n) {
    const double sig = zeros[static_cast<std::size_t>(n)].positive;
    const Complex R = residueAt(sig, out.shift);
    parts.push_back({Complex(sig, 0.0), R});
    vparts.push_back({Complex(sig, 0.0), sig * R});
    out.removed.push_back({Complex(sig, 0.0), residueAt(sig, 0.0)});
  }
  const double shift = out.shift;
  // W(s) e^(−s·shift) = Σ_j Δa_j e^(−s(t_j + shift))/s³: the shift folded into the switch times
  // (one complex exponential per switch, none for the shift).
  std::vector<trajectory::Switch> shifted = tip.switches;
  for (trajectory::Switch& sw : shifted) sw.t += shift;
  const laplace::Transform theta = [&model, shifted = std::move(shifted)](Complex s) {
    Complex w = 0.0;
    for (const trajectory::Switch& sw : shifted) {
      w += (sw.delta_j == 0.0 ? Complex(sw.delta_a) : sw.delta_a + sw.delta_j / s) *
           std::exp(-s * sw.t);
    }
    const Complex den = s * s * s * model.tipTransfer(s);
    const double n = std::norm(den);  // w/den without __divdc3 when |den|² is normal
    return std::isnormal(n) ? w * std::conj(den) / n : w / den;
  };
  std::vector<double> ti;  // internal times > 0
  std::vector<std::size_t> where;
  std::vector<char> want;  // 1: θ, 2: θ̇
  const auto every = static_cast<std::size_t>(options.velocity_every);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] + shift > 0) {
      const char bits =
          static_cast<char>((options.angle ? 1 : 0) | (options.velocity && i % every == 0 ? 2 : 0));
      if (bits == 0) continue;
      ti.push_back(t[i] + shift);
      where.push_back(i);
      want.push_back(bits);
    }
  }
  const auto n = static_cast<Eigen::Index>(t.size());
  out.theta = Eigen::VectorXd::Zero(n);
  out.velocity = Eigen::VectorXd::Zero(n);
  out.error_estimate = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < t.size(); ++i) {  // t + shift <= 0: anti-causal parts only
    if (t[i] + shift <= 0) {
      // θ is continuous here (the tip starts later): the left limit −Σ R_n e^(σ_n t).
      Complex th = 0.0, v = 0.0;
      for (std::size_t q = 0; q < parts.size(); ++q) {
        th -= parts[q].residue * std::exp(parts[q].pole * (t[i] + shift));
        v -= vparts[q].residue * std::exp(vparts[q].pole * (t[i] + shift));
      }
      if (options.angle) out.theta[static_cast<Eigen::Index>(i)] = th.real();
      if (options.velocity && i % every == 0) out.velocity[static_cast<Eigen::Index>(i)] = v.real();
    }
  }
  if (ti.empty()) return out;
  // θ and θ̇ = L⁻¹{sΘ} from the same evaluations of Θ (the transcendental G_tip dominates).
  // The velocity converges more slowly in k (Θ·s ~ s^−1.5 at high frequency); rad/s errors of
  // velocity_tolerance are plenty for the swing-back and the accelerations.
  laplace::HosonoOptions vo = options.ilt;
  vo.tolerance = options.velocity_tolerance;
  vo.estimate_discretisation = false;
  auto r = laplace::hosonoInvertRemovingWithDerivative(
      theta, parts, laplace::PoleInverse::kAntiCausal, ti, want, options.ilt, vo);
  if (!r) return fail(r.error());
  const laplace::IltResult& rt = r->value;
  const laplace::IltResult& rv = r->derivative;
  for (std::size_t j = 0; j < ti.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(where[j]);
    if (want[j] & 1) {
      out.theta[i] = rt.points[j].f;
      out.error_estimate[i] = rt.points[j].error_estimate;
    }
    if (want[j] & 2) out.velocity[i] = rv.points[j].f;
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
