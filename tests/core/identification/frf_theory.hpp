#pragma once
// Test helpers of fit_frf_test.cpp and fit_frf_errors_test.cpp: belt FRFs computed from theory,
// independently of the fit and of lti's matrix exponential. The ZOH-sampled response by partial
// fractions over the roots of Q (Eigen's companion-matrix eigenvalues),
//   G_d(z) = G(0) + (z − 1) Σ_k R_k/(z − e^{p_k T}),  R_k = N(p_k)/(p_k Q′(p_k)),
// which is (1 − z⁻¹)·Z{G(s)/s} for simple poles; the continuous one as N(jω)/Q(jω).

#include <cmath>
#include <complex>
#include <numbers>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "flexteach/belt/belt_params.hpp"
#include "flexteach/identification/fit_frf.hpp"

namespace flexteach::identification::frf_theory {

using belt::BeltParams;
using cd = std::complex<double>;
constexpr double kT = 0.25e-3;
constexpr double kPi = std::numbers::pi;

// A channel with H only (no noise model).
inline FrfChannelData channelOf(Eigen::VectorXcd H) {
  FrfChannelData c;
  c.H = std::move(H);
  return c;
}

inline BeltParams paperBelt() { return BeltParams{}; }
inline BeltParams softBelt() {
  BeltParams p;
  p.K_L /= 5.0;
  return p;
}
// The start: 20–30 % off the truth.
inline BeltParams startFrom(BeltParams p) {
  p.J_M *= 1.3;
  p.J_L *= 0.8;
  p.K_L *= 1.25;
  p.D_L *= 0.75;
  return p;
}

// Ascending coefficients a0 … a4 of Q (belt_model.hpp, P1 eq. 5–8).
inline Eigen::Matrix<double, 5, 1> qCoefficients(const BeltParams& b) {
  Eigen::Matrix<double, 5, 1> a;
  a << b.K_L * b.Kp * b.Kv, b.Kp * b.Kv * b.D_L + b.K_L * b.Kv + b.K_L * b.D_L,
      b.Kp * b.Kv * b.J_L + b.K_L * b.J_M + b.Kv * b.D_L + b.J_L * b.K_L,
      b.Kv * b.J_L + b.D_L * b.J_M, b.J_M * b.J_L;
  return a;
}
inline cd horner(const Eigen::VectorXd& c, cd s) {
  cd v = 0.0;
  for (Eigen::Index i = c.size() - 1; i >= 0; --i) v = v * s + c[i];
  return v;
}
// The roots of Q as the eigenvalues of its companion matrix.
inline Eigen::VectorXcd qRoots(const BeltParams& b) {
  const auto a = qCoefficients(b);
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  for (int i = 1; i < 4; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < 4; ++i) C(i, 3) = -a[i] / a[4];
  return Eigen::EigenSolver<Eigen::Matrix4d>(C).eigenvalues();
}
// Resonance (Hz, ζ) of the lightly damped pair of Q's roots.
inline std::pair<double, double> resonanceOf(const BeltParams& b) {
  double best_zeta = 2.0, f = 0.0;
  for (const cd& p : qRoots(b)) {
    if (p.imag() > 0 && -p.real() / std::abs(p) < best_zeta) {
      best_zeta = -p.real() / std::abs(p);
      f = std::abs(p) / (2 * kPi);
    }
  }
  return {f, best_zeta};
}

struct TrueFrf {
  Eigen::VectorXcd motor, load;
};
// Sampled (ZOH) or continuous motor and load FRFs, times e^{−jωτ}.
inline TrueFrf trueFrf(const BeltParams& b, const Eigen::VectorXd& f, double tau, bool sampled) {
  const Eigen::VectorXd a = qCoefficients(b);
  const Eigen::VectorXcd p = qRoots(b);
  const double kk = b.Kp * b.Kv;
  const Eigen::Vector3d nm(kk * b.K_L, kk * b.D_L, kk * b.J_L);
  const Eigen::VectorXd nl = Eigen::VectorXd::Constant(1, kk * b.K_L);
  Eigen::VectorXd da(4);
  for (int i = 0; i < 4; ++i) da[i] = (i + 1) * a[i + 1];  // Q′
  TrueFrf out{Eigen::VectorXcd(f.size()), Eigen::VectorXcd(f.size())};
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double w = 2 * kPi * f[i];
    const cd delay = std::polar(1.0, -w * tau);
    auto value = [&](const Eigen::VectorXd& num) {
      if (!sampled) return horner(num, cd(0, w)) / horner(a, cd(0, w));
      const cd z = std::polar(1.0, w * kT);
      cd sum = 0.0;
      for (Eigen::Index k = 0; k < 4; ++k) {
        const cd r = horner(num, p[k]) / (p[k] * horner(da, p[k]));
        sum += r / (z - std::exp(p[k] * kT));
      }
      return num[0] / a[0] + (z - 1.0) * sum;
    };
    out.motor[i] = value(nm) * delay;
    out.load[i] = value(nl) * delay;
  }
  return out;
}

inline Eigen::VectorXd logLines(Eigen::Index n = 200, double f0 = 1.0, double f1 = 0.45 / kT) {
  Eigen::VectorXd f(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    f[i] = f0 * std::pow(f1 / f0, static_cast<double>(i) / static_cast<double>(n - 1));
  }
  return f;
}

inline FrfData makeData(const BeltParams& truth, double delay_samples = 0.0, bool sampled = true) {
  FrfData d;
  d.T = kT;
  d.f_hz = logLines();
  const TrueFrf h = trueFrf(truth, d.f_hz, delay_samples * kT, sampled);
  d.motor = channelOf(h.motor);
  d.load = channelOf(h.load);
  return d;
}

}  // namespace flexteach::identification::frf_theory
