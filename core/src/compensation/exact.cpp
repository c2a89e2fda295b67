#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {

namespace {

using lti::Complex;
using lti::Polynomial;

// Taylor coefficients of a polynomial at s0: p(s0 + ε) = Σ c_k ε^k (repeated synthetic division).
std::vector<Complex> taylorAt(const Polynomial& p, Complex s0) {
  std::vector<Complex> c(p.coefficients().begin(), p.coefficients().end());
  const std::size_t n = c.size();
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = n - 1; i > k; --i) c[i - 1] += s0 * c[i];
  }
  return c;
}

// First `order` coefficients of the power series num/den (den[0] != 0).
std::vector<Complex> seriesDivide(const std::vector<Complex>& num, const std::vector<Complex>& den,
                                  std::size_t order) {
  std::vector<Complex> q(order, Complex(0));
  for (std::size_t k = 0; k < order; ++k) {
    Complex acc = k < num.size() ? num[k] : Complex(0);
    for (std::size_t i = 1; i <= k && i < den.size(); ++i) acc -= den[i] * q[k - i];
    q[k] = acc / den[0];
  }
  return q;
}

Polynomial powGammaFactor(double gamma) {  // (s+γ)⁴
  const Polynomial lin({gamma, 1.0});
  return lin * lin * lin * lin;
}

// The pole terms of γ⁴ P(s) / ((s+γ)⁴ s^n R(s)), n = 3 (acceleration jumps) or 4 (jerk); num =
// γ⁴ P, roots those of R (distinct).
std::vector<lti::PoleTerm> poleTerms(const Polynomial& num, const Polynomial& R,
                                     const std::vector<Complex>& roots, double g, int n) {
  std::vector<lti::PoleTerm> terms;
  // The 4-fold pole at −γ: coefficients of γ⁴ P(s) / (s^n R(s)) expanded at −γ.
  std::vector<double> sn(static_cast<std::size_t>(n) + 1, 0.0);
  sn.back() = 1.0;
  const Polynomial snR = Polynomial(sn) * R;
  const auto g_series = seriesDivide(taylorAt(num, Complex(-g)), taylorAt(snR, Complex(-g)), 4);
  lti::PoleTerm t;
  t.pole = Complex(-g);
  t.multiplicity = 4;
  t.coeffs.resize(4);
  for (int i = 0; i < 4; ++i) t.coeffs[static_cast<std::size_t>(i)] = g_series[3 - i];
  terms.push_back(t);
  // Simple poles at the roots of R (motor target): residue γ⁴P(p) / ((p+γ)⁴ p^n R'(p)).
  const Polynomial dR = R.derivative();
  for (const Complex p : roots) {
    if (p.imag() < 0) continue;  // its conjugate is counted through 2 Re
    const Complex pg = p + g;
    Complex pn = p * p * p;
    if (n == 4) pn *= p;
    const Complex res = num.evaluate(p) / (pg * pg * pg * pg * pn * dR.evaluate(p));
    terms.push_back(lti::PoleTerm{p, 1, {res}});
  }
  return terms;
}

}  // namespace

lti::TransferFunction Compensator::transferFunction() const {
  const double g4 = gamma * gamma * gamma * gamma;
  return lti::TransferFunction{g4 * P, powGammaFactor(gamma) * R};
}

Compensator makeFilter(double gamma) {
  Compensator f;  // P = R = 1
  f.gamma = gamma;
  return f;
}

Compensator makeIdealSpikeFilter(const belt::BeltParams& p, double gamma) {
  Compensator f;
  f.gamma = gamma;
  f.P = Polynomial({0.0, 0.0, p.D_L / p.K_L, p.J_L / p.K_L});
  return f;
}

Compensator makeCompensator(const belt::BeltModel& model, double gamma, Target target) {
  Compensator f;
  f.gamma = gamma;
  const double a0 = model.Q.coefficient(0);
  f.P = (1.0 / a0) * model.Q;
  if (target == Target::kMotor) {
    const belt::BeltParams& p = model.params;
    f.R = Polynomial({1.0, p.D_L / p.K_L, p.J_L / p.K_L});
  }
  return f;
}

Result<ExactResponse> ExactResponse::make(const Compensator& f,
                                          const trajectory::PiecewiseQuadratic& r) {
  if (f.P.degree() < 0 || f.R.degree() < 0 || !(f.gamma > 0)) {
    return fail(ErrorCode::kInvalidArgument,
                "compensator needs non-zero P and R and gamma > 0 rad/s");
  }
  ExactResponse out;
  out.r_ = r;
  out.switches_ = r.switches();
  const double g = f.gamma;
  const double g4 = g * g * g * g;
  const Polynomial num = g4 * f.P;
  const Polynomial den = powGammaFactor(g) * f.R;
  // Taylor coefficients of F at 0.
  {
    std::vector<Complex> n0(num.coefficients().begin(), num.coefficients().end());
    std::vector<Complex> d0(den.coefficients().begin(), den.coefficients().end());
    const auto q = seriesDivide(n0, d0, 4);
    out.f_ << q[0].real(), q[1].real(), q[2].real(), q[3].real();
  }
  auto roots =
      f.R.degree() > 0 ? f.R.roots() : Result<std::vector<Complex>>(std::vector<Complex>{});
  if (!roots) return fail(roots.error());
  for (std::size_t i = 0; i < roots->size(); ++i) {
    for (std::size_t j = i + 1; j < roots->size(); ++j) {
      if (std::abs((*roots)[j] - (*roots)[i]) <= 1e-9 * std::abs((*roots)[i])) {
        return failAt(ErrorCode::kUnsupported, "compensation.target",
                      "compensation.target = motor needs distinct zeros of G_M; the load is "
                      "critically damped (D_L² = 4 J_L K_L)");
      }
    }
  }
  // The derivative coefficients c^(d), exactly as transient() forms them.
  auto derivatives = [](const std::vector<lti::PoleTerm>& terms) {
    std::vector<DerivativeCoeffs> out_d;
    for (const auto& term : terms) {
      DerivativeCoeffs dc{term.pole, {term.coeffs, term.coeffs, term.coeffs}};
      const std::size_t m = term.coeffs.size();
      for (int d = 1; d < 3; ++d) {
        std::vector<Complex>& c = dc.c[d];
        c = dc.c[d - 1];
        for (std::size_t i = 0; i < m; ++i) {
          c[i] = term.pole * c[i] + (i + 1 < m ? c[i + 1] : Complex(0));
        }
      }
      out_d.push_back(std::move(dc));
    }
    return out_d;
  };
  out.terms_ = poleTerms(num, f.R, *roots, g, 3);
  out.derivatives_ = derivatives(out.terms_);
  out.jerk_terms_ = poleTerms(num, f.R, *roots, g, 4);
  out.jerk_derivatives_ = derivatives(out.jerk_terms_);
  return out;
}

double ExactResponse::transient(double tau, int derivative) const {
  return transientOf(terms_, tau, derivative);
}

double ExactResponse::jerkTransient(double tau, int derivative) const {
  return transientOf(jerk_terms_, tau, derivative);
}

double ExactResponse::transientOf(const std::vector<lti::PoleTerm>& terms, double tau,
                                  int derivative) {
  double sum = 0.0;
  for (const auto& term : terms) {
    // d^k/dt^k [e^{pt} Σ c_i t^i/i!] = e^{pt} Σ c^{(k)}_i t^i/i!, c^{(k+1)}_i = p c^{(k)}_i +
    // c^{(k)}_{i+1}.
    std::vector<Complex> c = term.coeffs;
    for (int k = 0; k < derivative; ++k) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        c[i] = term.pole * c[i] + (i + 1 < c.size() ? c[i + 1] : Complex(0));
      }
    }
    Complex poly(0), pow_term(1);
    double fact = 1.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (i > 0) {
        pow_term *= tau;
        fact *= static_cast<double>(i);
      }
      poly += c[i] * pow_term / fact;
    }
    const Complex v = std::exp(term.pole * tau) * poly;
    sum += term.pole.imag() > 0 ? 2.0 * v.real() : v.real();
  }
  return sum;
}

void ExactResponse::accumulate(const std::vector<DerivativeCoeffs>& terms, double tau,
                               double phi[3]) {
  // transient(tau, 0 … 2) with the same operations in the same order (bit-identical), one
  // exponential per term instead of three, the coefficients precomputed, no allocation, and
  // the divisions by 0! = 1! = 1 and 2! = 2 replaced by their exact equivalents (the per-call
  // std::vector copy and the repeated work cost most of exactTaughtData's time,
  // bench/README.md).
  for (const auto& term : terms) {
    const std::size_t m = term.c[0].size();
    Complex poly[3] = {Complex(0), Complex(0), Complex(0)};
    Complex pow_term(1);
    double fact = 1.0;
    for (std::size_t i = 0; i < m; ++i) {
      if (i > 0) {
        pow_term *= tau;
        fact *= static_cast<double>(i);
      }
      for (int d = 0; d < 3; ++d) {
        const Complex x = term.c[d][i] * pow_term;
        poly[d] += fact == 1.0 ? x : fact == 2.0 ? x * 0.5 : x / fact;
      }
    }
    const Complex e = std::exp(term.pole * tau);
    for (int d = 0; d < 3; ++d) {
      const Complex v = e * poly[d];
      phi[d] += term.pole.imag() > 0 ? 2.0 * v.real() : v.real();
    }
  }
}

trajectory::State ExactResponse::evaluate(double t) const {
  const trajectory::State r = r_.evaluate(t);
  trajectory::State y{f_[0] * r.pos + f_[1] * r.vel + f_[2] * r.acc, f_[0] * r.vel + f_[1] * r.acc,
                      f_[0] * r.acc, 0.0};
  if (r.jerk != 0.0) {
    y.pos += f_[3] * r.jerk;
    y.vel += f_[2] * r.jerk;
    y.acc += f_[1] * r.jerk;
  }
  for (const auto& s : switches_) {
    if (s.t > t) break;
    const double tau = t - s.t;
    if (s.delta_a != 0.0) {
      double phi[3] = {0.0, 0.0, 0.0};
      accumulate(derivatives_, tau, phi);
      y.pos += s.delta_a * phi[0];
      y.vel += s.delta_a * phi[1];
      y.acc += s.delta_a * phi[2];
    }
    if (s.delta_j != 0.0) {
      double psi[3] = {0.0, 0.0, 0.0};
      accumulate(jerk_derivatives_, tau, psi);
      y.pos += s.delta_j * psi[0];
      y.vel += s.delta_j * psi[1];
      y.acc += s.delta_j * psi[2];
    }
  }
  return y;
}

}  // namespace flexteach::compensation
