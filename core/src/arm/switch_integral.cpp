#include "switch_integral.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace flexteach::arm {

namespace {

constexpr double kQuadEps = std::numeric_limits<double>::epsilon();
constexpr int kNodes = 16;

struct Gauss {
  std::array<double, kNodes> x{}, w{};
};

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P₁₆, to rounding).
const Gauss& gauss() {
  static const Gauss g = [] {
    Gauss r;
    for (int i = 0; i < kNodes; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (kNodes + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= kNodes; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = kNodes * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      r.x[static_cast<std::size_t>(i)] = z;
      r.w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    return r;
  }();
  return g;
}

double trig(int p, double arg) { return p % 2 == 0 ? std::cos(arg) : std::sin(arg); }

}  // namespace

SwitchIntegral::SwitchIntegral(const BeamModel& model, double tau_b, double beta_z, double pole_r)
    : model_(model),
      tau_b_(tau_b),
      beta_z_(beta_z),
      pole_r_(pole_r),
      mu_(model.mu()),
      jp_(model.jp()) {
  beta_series_ = std::pow(0.5 * BeamModel::kSeriesLambda / (1.0 + mu_ + jp_), 0.25);
  // The asymptotic form needs e^(−β) negligible and β well past the zero of 1 − J̄β³ and β_z.
  b0_ = std::max(50.0, jp_ > 0 ? 2.0 * std::cbrt(1.0 / jp_) : 0.0);
  b0_ = std::max(b0_, 2.0 * beta_z_);
}

double SwitchIntegral::qMinusT(int p, double beta) const {
  const double lam = beta * beta * beta * beta;
  const double e1 = model_.seriesCoefficient(1);
  if (beta < beta_series_) {
    const double e2 = model_.seriesCoefficient(2), e3 = model_.seriesCoefficient(3),
                 e4 = model_.seriesCoefficient(4);
    const double G = 1.0 + lam * (e1 + lam * (e2 + lam * (e3 + lam * e4)));
    if (p == 4) {  // Q − 1 + e₁λ without cancellation
      return lam * lam *
             ((e1 * e1 - e2) + lam * ((e1 * e2 - e3) + lam * ((e1 * e3 - e4) + lam * e1 * e4))) / G;
    }
    return -lam * (e1 + lam * (e2 + lam * (e3 + lam * e4))) / G;
  }
  const double Q = 1.0 / model_.transferOfLambda(Complex(lam, 0.0)).real();
  return p == 4 ? Q - 1.0 + e1 * lam : Q - 1.0;
}

SwitchIntegral::Value SwitchIntegral::quadratureBelow(int p, double kappa, double B) const {
  const Gauss& g = gauss();
  double sum = 0.0, err = 0.0;
  const double e1 = model_.seriesCoefficient(1);
  auto panel = [&](double a, double b, bool pv) {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    for (int i = 0; i < kNodes; ++i) {
      const double beta = c + h * g.x[static_cast<std::size_t>(i)];
      const double w = h * g.w[static_cast<std::size_t>(i)];
      const double wt = std::pow(beta, 1 - 2 * p) * trig(p, kappa * beta * beta);
      double f = qMinusT(p, beta) * wt;
      // Rounding of Q − T_p: |Q| + |T_p| times ε (a few ulps of G, hence the 4).
      const double lam = beta * beta * beta * beta;
      const double scale = beta < beta_series_
                               ? std::abs(f)
                               : (std::abs(f) + (1.0 + (p == 4 ? e1 * lam : 0.0)) * std::abs(wt));
      err += 4.0 * kQuadEps * std::abs(w) * scale;
      if (pv) {
        f -= pole_r_ * std::pow(beta_z_, 1 - 2 * p) * trig(p, kappa * beta_z_ * beta_z_) /
             (beta - beta_z_);
      }
      sum += w * f;
    }
  };
  auto walk = [&](double a, double b) {
    double s = a;
    while (s < b) {
      const double width = std::min(3.0 / (1.0 + 2.0 * kappa * s), s < 1.0 ? 0.5 : 3.0);
      const double e = std::min(b, s + width);
      panel(s, e, false);
      s = e;
    }
  };
  const double bs = std::min(beta_series_, B);
  panel(0.0, bs, false);
  if (beta_z_ > 0 && beta_z_ < B) {
    const double d = std::min(0.5, 0.5 * (beta_z_ - bs));
    walk(bs, beta_z_ - d);
    panel(beta_z_ - d, beta_z_ - 0.5 * d, true);
    panel(beta_z_ - 0.5 * d, beta_z_, true);
    panel(beta_z_, beta_z_ + 0.5 * d, true);
    panel(beta_z_ + 0.5 * d, beta_z_ + d, true);
    walk(beta_z_ + d, B);
  } else {
    walk(bs, B);
  }
  return {sum, err};
}

Complex SwitchIntegral::tailBeyond(int p, double kappa, double B) const {
  const Gauss& g = gauss();
  const double e1 = model_.seriesCoefficient(1);
  // Q's asymptotic form Q_as = c₊ e^(jβ) + c₋ e^(−jβ).
  const double mu = mu_, J = jp_;
  const Complex jj(0.0, 1.0);
  auto amplitudes = [&](Complex b, Complex& cp, Complex& cm) {
    const Complex b3 = b * b * b;
    const Complex Pc = 1.0 - J * b3 + mu * b - mu * J * b3 * b, Ps = -J * b3 - mu * b;
    const Complex f = b / (2.0 * (1.0 - J * b3));
    cp = f * (Pc - jj * Ps);
    cm = f * (Pc + jj * Ps);
  };
  Complex tail = 0.0;
  // The T_p part at κ = 0 in closed form: ∫_B^∞ T_p β^(1−2p) dβ.
  if (kappa == 0.0) {
    tail -= p == 4 ? 1.0 / (6.0 * std::pow(B, 6)) - e1 / (2.0 * B * B) : 1.0 / (2.0 * B * B);
  }
  for (int b = 1; b >= -1; b -= 2) {
    if (kappa == 0.0 && b == -1) break;  // κ = 0: trig = 1, one set of parts
    const Complex tw = kappa == 0.0 ? Complex(1.0)
                       : p % 2 == 0 ? Complex(0.5)
                                    : (b == 1 ? Complex(0.0, -0.5) : Complex(0.0, 0.5));
    for (int a = -1; a <= 1; ++a) {
      if (kappa == 0.0 && a == 0) continue;
      const double rate = a + 2.0 * b * kappa * B;
      const double delta = rate > 0 ? 1.0 : -1.0, L = 45.0 / std::abs(rate);
      const int panels = 12;
      Complex part = 0.0;
      for (int q = 0; q < panels; ++q) {
        const double t0 = L * q / panels, h = 0.5 * L / panels;
        for (int i = 0; i < kNodes; ++i) {
          const double t = t0 + h * (1.0 + g.x[static_cast<std::size_t>(i)]);
          const Complex beta(B, delta * t);
          Complex cp, cm;
          amplitudes(beta, cp, cm);
          const Complex amp = a == 1    ? cp
                              : a == -1 ? cm
                                        : -(1.0 - (p == 4 ? e1 : 0.0) * beta * beta * beta * beta);
          const Complex ph = std::exp(
              jj * (static_cast<double>(a) * beta + static_cast<double>(b) * kappa * beta * beta));
          part += h * g.w[static_cast<std::size_t>(i)] * amp * std::pow(beta, 1 - 2 * p) * ph;
        }
      }
      tail += tw * jj * delta * part;
    }
  }
  return tail;
}

SwitchIntegral::Value SwitchIntegral::evaluate(int p, double x) const {
  if (p % 2 == 1 && x == 0.0) return {};
  const double kappa = x / tau_b_;
  const double B = kappa > 0 ? std::max(b0_, 0.75 / kappa) : b0_;
  // About (B + κB²)/3 panels: refuse what would take seconds (the caller's series covers large
  // κ; this guards nonsensical parameters, e.g. E = 1e308).
  if (!((B + kappa * B * B) / 3.0 < 2e5)) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  }
  const auto [below, below_err] = quadratureBelow(p, kappa, B);
  double sum = below, err = below_err;
  const Complex tail = tailBeyond(p, kappa, B);
  sum += tail.real();
  err += 8.0 * kQuadEps * std::abs(tail) + std::exp(-B) * B * B * B * (1.0 + mu_ + jp_);
  const double pref = 2.0 * std::pow(tau_b_, p - 1) / std::numbers::pi;
  return {pref * sum, pref * (err + 8.0 * kQuadEps * std::abs(sum))};
}

}  // namespace flexteach::arm
