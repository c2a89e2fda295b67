#include "flexteach/arm/residue_expansion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flexteach/common/validate.hpp"
#include "switch_integral.hpp"

namespace flexteach::arm {

namespace {

constexpr double kSeriesEps = std::numeric_limits<double>::epsilon();
constexpr int kZeros = 80;  // u_n up to ~250: the series reaches x ≈ 2 ms at 1e−12

}  // namespace

Result<ResidueExpansion> ResidueExpansion::make(const BeamModel& model) {
  if (model.c() != 0.0) {
    return fail(ErrorCode::kUnsupported,
                "the residue expansion needs arm.c = 0 (got " + formatNumber(model.c()) +
                    " s): with damping the real zeros accumulate at −1/c and the series diverges");
  }
  ResidueExpansion e;
  e.model_ = model;
  e.tau_b_ = std::sqrt(model.tau2());
  e.h2_ = model.h2();
  e.mu_ = model.mu();
  e.jp_ = model.jp();
  for (const RealZero& z : model.realZeros(kZeros)) {
    const Complex s(z.positive, 0.0);
    const double c = (1.0 / (s * s * s * model.tipTransferDerivative(s))).real();
    e.sigma_.push_back(z.positive);
    e.log_c_.push_back(std::log(std::abs(c)));
    e.sign_c_.push_back(c < 0 ? -1.0 : 1.0);
  }
  if (auto wz = model.imaginaryZero()) {
    const Complex s(0.0, *wz);
    e.omega_z_ = *wz;
    e.pair_a_ = (1.0 / (s * s * s * model.tipTransferDerivative(s))).real();
    e.beta_z_ = std::sqrt(e.tau_b_ * *wz);
    const double lam = std::pow(e.beta_z_, 4);
    e.pole_r_ =
        1.0 / (model.transferOfLambdaDerivative(Complex(lam, 0.0)).real() * 4.0 * lam / e.beta_z_);
  }
  const SwitchIntegral si(e.model_, e.tau_b_, e.beta_z_, e.pole_r_);
  const SwitchIntegral::Value i2 = si.evaluate(2, 0.0), i4 = si.evaluate(4, 0.0);
  e.s1_zero_ = i2.value;
  e.s1_zero_err_ = i2.error;
  e.sm1_zero_ = -i4.value;
  e.sm1_zero_err_ = i4.error;
  // Parameters far outside an arm's range (e.g. E = 1e308, J_p = 1e−300) can leave the switch
  // constants unevaluable: the caller then uses Hosono's FT.
  if (!std::isfinite(e.s1_zero_ + e.s1_zero_err_ + e.sm1_zero_ + e.sm1_zero_err_) ||
      !std::isfinite(e.tau_b_) || !(e.tau_b_ > 0) || e.sigma_.empty()) {
    return fail(ErrorCode::kUnsupported,
                "the residue expansion's switch constants are not finite for these arm "
                "parameters");
  }
  return e;
}

double ResidueExpansion::causal(int m, double tau) const {
  const double wz = omega_z_, A = pair_a_;
  const double cz = wz > 0 ? std::cos(wz * tau) : 1.0, sz = wz > 0 ? std::sin(wz * tau) : 0.0;
  switch (m) {
    case 4:
      return tau * tau * tau / 6.0 + h2_ * tau + (wz > 0 ? 2.0 * A / wz * sz : 0.0);
    case 3:
      return 0.5 * tau * tau + h2_ + 2.0 * A * cz;
    case 2:
      return tau - 2.0 * A * wz * sz;
    default:
      return 1.0 - 2.0 * A * wz * wz * cz;
  }
}

BasisValue ResidueExpansion::series(int k, double x) const {
  BasisValue out;
  long double sum = 0.0L;
  double abs_sum = 0.0, prev_lg = -std::numeric_limits<double>::infinity();
  const auto n = sigma_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double lg = log_c_[i] + k * std::log(sigma_[i]) - sigma_[i] * x;
    const double mag = std::exp(lg);
    sum += static_cast<long double>(sign_c_[i] * mag);
    abs_sum += mag;
    out.terms = static_cast<int>(i + 1);
    // Past the peak the terms are log-concave in n (exponent u − 2u²x/τ_b + …): with the ratio
    // r of the last two, the tail is below |t| r/(1 − r). (Ratios in logarithms: the terms may
    // all underflow, e.g. for a very stiff beam.)
    if (i > 0 && lg < prev_lg - std::numbers::ln2) {
      const double r = std::exp(lg - prev_lg);
      const double tail = mag * r / (1.0 - r);
      if (tail <= 1e-3 * kSeriesEps * abs_sum || tail < 1e-300) {
        out.tail = tail;
        break;
      }
    }
    prev_lg = lg;
    if (i + 1 == n) out.tail = std::numeric_limits<double>::infinity();
  }
  out.value = static_cast<double>(sum);
  out.error = out.tail + 8.0 * kSeriesEps * abs_sum;
  if (!std::isfinite(out.value)) out.error = std::numeric_limits<double>::infinity();
  return out;
}

BasisValue ResidueExpansion::integral(int k, double x) const {
  const SwitchIntegral si(model_, tau_b_, beta_z_, pole_r_);
  const double wz = omega_z_, A = pair_a_;
  BasisValue out;
  SwitchIntegral::Value v;
  if (k == 0) {
    v = si.evaluate(3, x);
    out.value = -0.5 * h2_ - A * (wz > 0 ? std::cos(wz * x) : 1.0) - v.value;
  } else if (k == 1) {
    v = x == 0.0 ? SwitchIntegral::Value{s1_zero_, s1_zero_err_} : si.evaluate(2, x);
    out.value = (wz > 0 ? -A * wz * std::sin(wz * x) : 0.0) + v.value;
  } else {
    v = x == 0.0 ? SwitchIntegral::Value{-sm1_zero_, sm1_zero_err_} : si.evaluate(4, x);
    out.value = (wz > 0 ? A / wz * std::sin(wz * x) : 0.0) - v.value;
  }
  out.error = v.error;
  // With J_p > 0: β_z, its residue and A, ω_z come from root finding to ~1e−14 relative; their
  // effect on the principal value and the pair terms measured ≲ 1e−12 relative (tests).
  if (wz > 0) out.error += 2e-12 * std::abs(out.value);
  return out;
}

BasisValue ResidueExpansion::basis(int m, double tau, double series_tolerance) const {
  const int k = 3 - m;
  const double x = std::abs(tau);
  const double sgn = tau > 0 ? 1.0 : -1.0;
  const double s = (m % 2 == 1) ? sgn : -1.0;
  auto atZero = [&]() -> BasisValue {
    if (m == 3) return {0.5 * causal(3, 0.0), 0.0, 0, 0.0};
    if (m == 2) return {-s1_zero_, s1_zero_err_, 0, 0.0};
    return {-sm1_zero_, sm1_zero_err_, 0, 0.0};
  };
  if (x == 0.0) return atZero();
  BasisValue r = series(k, x);
  if (!(r.error <= series_tolerance)) {
    BasisValue q;
    q.error = std::numeric_limits<double>::infinity();
    if (x >= kMinFourierX) q = integral(k, x);
    if (std::isfinite(q.error)) {
      r = q;
    } else {
      // Rare (a switch within 10 µs of a sample, off the grid; or an integral too long to
      // evaluate): the value at the switch, with a bound on the change over x (ψ_{m−1} is
      // bounded for m >= 3, ψ₁ ~ |τ|^(−1/2) or, with a payload, a chirp whose integral grows
      // like √|τ|).
      BasisValue z = atZero();
      const double slope = m >= 3 ? std::abs(basis(m - 1, 0.0).value) + 1.0 : 0.0;
      z.error += m >= 3 ? 2.0 * x * slope : 10.0 * std::sqrt(x * tau_b_) * (1.0 + mu_ + jp_);
      return z;
    }
  }
  const double pc = tau > 0 ? causal(m, tau) : 0.0;
  return {pc + s * r.value, r.error + 4.0 * kSeriesEps * std::abs(pc), r.terms, r.tail};
}

}  // namespace flexteach::arm

namespace flexteach::arm {

Result<FastHub> fastHubAngle(const ResidueExpansion& expansion, const TipTrajectory& tip,
                             const std::vector<double>& t, const FastHubOptions& options) {
  if (options.velocity_every < 1) {
    return fail(ErrorCode::kInvalidArgument,
                "velocity_every must be >= 1, got " + std::to_string(options.velocity_every));
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      return fail(ErrorCode::kInvalidArgument,
                  "t[" + std::to_string(i) + "] must be finite, got " + formatNumber(t[i]));
    }
  }
  for (const auto& sw : tip.switches) {
    if (!std::isfinite(sw.t) || !std::isfinite(sw.delta_a) || !std::isfinite(sw.delta_j)) {
      return fail(
          ErrorCode::kInvalidArgument,
          "the tip target must be finite, got a switch at t = " + formatNumber(sw.t) + " s");
    }
  }
  const auto n = static_cast<Eigen::Index>(t.size());
  FastHub out;
  out.theta = Eigen::VectorXd::Zero(n);
  out.velocity = Eigen::VectorXd::Zero(n);
  out.error_estimate = Eigen::VectorXd::Zero(n);
  out.velocity_error = Eigen::VectorXd::Zero(n);
  out.near_switch.assign(t.size(), 0);
  const auto every = static_cast<std::size_t>(options.velocity_every);
  const double tol = options.series_tolerance;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const bool vel = options.velocity && i % every == 0;
    bool near = false;
    auto add = [&](double c, int m, double tau, double& value, double& error) {
      if (c == 0.0) return;
      const BasisValue b = expansion.basis(m, tau, tol);
      value += c * b.value;
      error += std::abs(c) * b.error;
      if (b.terms == 0) near = true;
      out.max_terms = std::max(out.max_terms, b.terms);
      if (b.terms > 0) out.max_tail = std::max(out.max_tail, b.tail);
    };
    double th = 0.0, the = 0.0, v = 0.0, ve = 0.0;
    for (const trajectory::Switch& sw : tip.switches) {
      const double tau = t[i] - sw.t;
      add(sw.delta_a, 3, tau, th, the);
      add(sw.delta_j, 4, tau, th, the);
      if (vel) {
        add(sw.delta_a, 2, tau, v, ve);
        add(sw.delta_j, 3, tau, v, ve);
      }
    }
    out.theta[k] = th;
    out.error_estimate[k] = the;
    out.velocity[k] = v;
    out.velocity_error[k] = ve;
    out.near_switch[i] = near ? 1 : 0;
    (near ? out.switch_samples : out.series_samples) += 1;
    out.max_error_estimate = std::max(out.max_error_estimate, the);
    out.max_velocity_error = std::max(out.max_velocity_error, ve);
  }
  return out;
}

}  // namespace flexteach::arm
