#include "flexteach/arm/beam_model.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace flexteach::arm {

namespace {

// N, N', D, D' (derivatives in β) multiplied by S = e^(−β) e^(−|Im β|), for Re β >= 0.
struct Scaled {
  Complex N, Np, D, Dp;
};

// With β = x + jy, Y = |y|: e^(±jβ − Y) = e^(∓y − Y)(cos x ± j sin x), e^(−β) = e^(−x)(cos y −
// j sin y) and e^(−2β) = (e^(−β))²: two real exponentials and two sincos per evaluation (instead
// of four complex exponentials and one real one); the same values to a few ulps (tested against
// the unscaled closed form).
Scaled evalScaled(Complex beta, double mu, double J) {
  const double x = beta.real(), yi = beta.imag(), y = std::abs(yi);
  const double cx = std::cos(x), sx = std::sin(x), cy = std::cos(yi), sy = std::sin(yi);
  const double et = std::exp(-y), e2y = et * et;
  const Complex cis_x(cx, sx), cis_mx(cx, -sx);
  const Complex ep = yi >= 0 ? e2y * cis_x : cis_x;    // e^(jβ − |y|)
  const Complex em = yi >= 0 ? cis_mx : e2y * cis_mx;  // e^(−jβ − |y|)
  const Complex d = ep - em;
  const Complex st(0.5 * d.imag(), -0.5 * d.real()), ct = 0.5 * (ep + em);  // sin, cos · e^(−|y|)
  const Complex eh = std::exp(-x) * Complex(cy, -sy);                       // e^(−β)
  const Complex e2 = eh * eh;                                               // e^(−2β)
  const Complex sh = 0.5 * (1.0 - e2), ch = 0.5 * (1.0 + e2);  // sinh, cosh · e^(−β)
  const Complex sn = st * eh, cs_ = ct * eh, snh = sh * et, csh = ch * et, one = eh * et;
  const Complex cc = ct * ch, cs = ct * sh, sc = st * ch, ss = st * sh;
  const Complex b2 = beta * beta, b3 = b2 * beta, b4 = b2 * b2;
  Scaled r;
  r.N = sn + snh + J * b3 * (cs_ - csh);
  r.Np = cs_ + csh + 3.0 * J * b2 * (cs_ - csh) - J * b3 * (sn + snh);
  r.D = one + cc - J * b3 * (cs + sc) + mu * beta * (cs - sc) + mu * J * b4 * (one - cc);
  r.Dp = (cs - sc) - 3.0 * J * b2 * (cs + sc) - 2.0 * J * b3 * cc + mu * (cs - sc) -
         2.0 * mu * beta * ss + 4.0 * mu * J * b3 * (one - cc) - mu * J * b4 * (cs - sc);
  return r;
}

// Principal square root without hypot (|z|² is formed directly; outside 1e−290 … 1e290 the
// library's csqrt). A few ulps, like csqrt.
Complex principalSqrt(Complex z) {
  const double n = std::norm(z);
  if (!(n > 1e-290 && n < 1e290)) return std::sqrt(z);
  const double m = std::sqrt(n), x = z.real(), y = z.imag();
  if (x >= 0) {
    const double u = std::sqrt(0.5 * (m + x));
    return {u, y / (2.0 * u)};
  }
  const double v = std::copysign(std::sqrt(0.5 * (m - x)), y);
  return {y / (2.0 * v), v};
}

Complex principalFourthRoot(Complex lam) { return principalSqrt(principalSqrt(lam)); }

// x/y as x·conj(y)/|y|² (no __divdc3) when |y|² is a normal number.
Complex divide(Complex x, Complex y) {
  const double n = std::norm(y);
  return std::isnormal(n) ? x * std::conj(y) / n : x / y;
}

// Bisection of a sign change of f on [lo, hi] to full precision.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 4e-16 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0.0) return mid;
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// The first n positive roots of f, scanning from x0 with a step of at most 0.01 (geometric
// below 0.5, so that a root near 0 is not stepped over).
std::vector<double> roots(const std::function<double(double)>& f, double x0, int n) {
  std::vector<double> out;
  double x = x0, fx = f(x);
  while (static_cast<int>(out.size()) < n && x < 1e4) {
    const double step = std::min(0.01, 0.02 * x);
    const double x1 = x + step, f1 = f(x1);
    if (f1 == 0.0 || (f1 < 0) != (fx < 0)) out.push_back(f1 == 0.0 ? x1 : bisect(f, x, x1));
    x = x1;
    fx = f1;
  }
  return out;
}

}  // namespace

Result<BeamModel> BeamModel::make(const ArmParams& p) {
  if (auto r = p.validate(); !r) return fail(r.error());
  BeamModel m;
  m.params_ = p;
  const double A = p.b * p.h, I = p.b * p.h * p.h * p.h / 12.0;
  const double rhoA = p.rho * A;
  m.tau2_ = rhoA * std::pow(p.l, 4) / (p.E * I);
  m.mu_ = p.M_p / (rhoA * p.l);
  m.jp_ = p.J_p / (rhoA * p.l * p.l * p.l);
  m.c_ = p.c;
  const double mu = m.mu_, J = m.jp_;
  // Exact Taylor coefficients of G in λ (symbolic algebra, checked in tests against the
  // closed form).
  m.e_[1] = (60 * J + 40 * mu + 11) / 120.0;
  m.e_[2] = (181440 * J * J + 151200 * J * mu + 35784 * J + 40320 * mu * mu + 20592 * mu + 2701) /
            362880.0;
  m.e_[3] = (3113510400.0 * J * J * J + 3372969600.0 * J * J * mu + 769728960.0 * J * J +
             1383782400.0 * J * mu * mu + 653796000.0 * J * mu + 78148356.0 * J +
             230630400.0 * mu * mu * mu + 172149120.0 * mu * mu + 43583384.0 * mu + 3749591.0) /
            6227020800.0;
  m.e_[4] = (177843714048000.0 * std::pow(J, 4) + 237124952064000.0 * J * J * J * mu +
             52859103897600.0 * J * J * J + 130912733952000.0 * J * J * mu * mu +
             59945799513600.0 * J * J * mu + 6931141176960.0 * J * J +
             36227423232000.0 * J * mu * mu * mu + 25657170739200.0 * J * mu * mu +
             6122815608000.0 * J * mu + 492400556880.0 * J + 4391202816000.0 * std::pow(mu, 4) +
             4312788480000.0 * mu * mu * mu + 1609473199360.0 * mu * mu + 270676088416.0 * mu +
             17324938681.0) /
            355687428096000.0;
  return m;
}

Complex BeamModel::lambda(Complex s) const { return -tau2_ * s * s / (1.0 + c_ * s); }

Complex BeamModel::transferOfLambda(Complex lam) const {
  const double w = 1.0 + mu_ + jp_;
  if (std::norm(lam) * w * w < kSeriesLambda * kSeriesLambda) {  // |λ|(1 + μ + j) < 1e−3
    return 1.0 + lam * (e_[1] + lam * (e_[2] + lam * (e_[3] + lam * e_[4])));
  }
  const Complex beta = principalFourthRoot(lam);
  const Scaled v = evalScaled(beta, mu_, jp_);
  return divide(v.N, beta * v.D);
}

Complex BeamModel::transferOfLambdaDerivative(Complex lam) const {
  if (std::abs(lam) * (1.0 + mu_ + jp_) < kSeriesLambda) {
    return e_[1] + lam * (2.0 * e_[2] + lam * (3.0 * e_[3] + lam * 4.0 * e_[4]));
  }
  const Complex beta = principalFourthRoot(lam);
  const Scaled v = evalScaled(beta, mu_, jp_);
  const Complex bd = beta * v.D;
  const Complex dG_dbeta = v.Np / bd - v.N * (v.D + beta * v.Dp) / (bd * bd);
  return dG_dbeta / (4.0 * beta * beta * beta);
}

Complex BeamModel::tipTransfer(Complex s) const { return transferOfLambda(lambda(s)); }

Complex BeamModel::tipTransferDerivative(Complex s) const {
  const Complex q = 1.0 + c_ * s;
  const Complex dlam_ds = -tau2_ * s * (2.0 + c_ * s) / (q * q);
  return transferOfLambdaDerivative(lambda(s)) * dlam_ds;
}

Complex BeamModel::modalTransfer(Complex s, const std::vector<Mode>& modes) const {
  Complex g = 1.0;
  for (const Mode& m : modes) {
    const double w2 = m.omega * m.omega;
    g -= m.participation * s * s / (s * s + c_ * w2 * s + w2);
  }
  return g;
}

double BeamModel::h2() const { return tau2_ * e_[1]; }

std::vector<Mode> BeamModel::modes(int n) const {
  n = std::clamp(n, 1, 200);
  const auto D = [this](double b) { return evalScaled(Complex(b, 0.0), mu_, jp_).D.real(); };
  const std::vector<double> betas = roots(D, 1e-3, n);
  std::vector<Mode> out;
  const double tau = std::sqrt(tau2_);
  for (double b : betas) {
    Mode m;
    m.beta = b;
    m.omega = b * b / tau;
    m.zeta = 0.5 * c_ * m.omega;
    const Scaled v = evalScaled(Complex(b, 0.0), mu_, jp_);
    m.participation = (-4.0 * v.N / (b * b * v.Dp)).real();
    const double w2 = m.omega * m.omega;
    m.pole = 0.5 * (-c_ * w2 + std::sqrt(Complex(c_ * c_ * w2 * w2 - 4.0 * w2, 0.0)));
    out.push_back(m);
  }
  return out;
}

std::vector<RealZero> BeamModel::realZeros(int n) const {
  n = std::clamp(n, 1, 400);
  // N((1+j)u) = (1+j)[sin u cosh u + cos u sinh u + 4 j u³ sin u sinh u], divided by cosh u.
  const double J = jp_;
  const auto z = [J](double u) {
    const double th = std::tanh(u);
    return std::sin(u) + std::cos(u) * th + 4.0 * J * u * u * u * std::sin(u) * th;
  };
  std::vector<RealZero> out;
  for (double u : roots(z, 0.1, n)) {
    RealZero r;
    r.g = u * std::numbers::sqrt2;
    const double g4 = 4.0 * u * u * u * u;
    const double disc = std::sqrt(c_ * c_ * g4 * g4 + 4.0 * tau2_ * g4);
    r.positive = (c_ * g4 + disc) / (2.0 * tau2_);
    r.negative = -2.0 * g4 / (c_ * g4 + disc);  // = (c g⁴ − disc)/(2τ²) without cancellation
    out.push_back(r);
  }
  return out;
}

std::optional<double> BeamModel::imaginaryZero() const {
  if (!(jp_ > 0) || c_ != 0.0) return std::nullopt;
  const auto N = [this](double b) { return evalScaled(Complex(b, 0.0), mu_, jp_).N.real(); };
  const auto r = roots(N, 1e-2, 1);
  if (r.empty()) return std::nullopt;
  return r.front() * r.front() / std::sqrt(tau2_);
}

}  // namespace flexteach::arm
