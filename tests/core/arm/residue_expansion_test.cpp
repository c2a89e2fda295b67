// The fast path of the hub inversion (arm/residue_expansion.hpp) against independent references:
// the residue series in long double with 200 zero pairs (zeros, C_n = τ²D(β)/(2u⁴N′(β)) and the
// imaginary pair written here from the closed forms of docs/design.md §9.1, not from BeamModel),
// Hosono's FT at tight settings near the switches, the time-reversal symmetry, and the two
// evaluations of S_k (series, imaginary-axis integral) where both converge.
#include "flexteach/arm/residue_expansion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "flexteach/arm/hub_inversion.hpp"

namespace {

using namespace flexteach;
using LD = long double;
using CLD = std::complex<long double>;

arm::ArmParams armOf(bool steel, double M_p, double J_p) {
  arm::ArmParams p;
  if (steel) {
    p.E = 210e9;
    p.rho = 7850.0;
  }
  p.M_p = M_p;
  p.J_p = J_p;
  return p;
}

// θ and θ̇ of P2's bang-bang target by the residue series in long double.
class LongDoubleSeries {
 public:
  explicit LongDoubleSeries(const arm::ArmParams& p) {
    const LD A = static_cast<LD>(p.b) * p.h, I = static_cast<LD>(p.b) * p.h * p.h * p.h / 12;
    tau2_ = p.rho * A * std::pow(static_cast<LD>(p.l), 4) / (p.E * I);
    mu_ = p.M_p / (p.rho * A * p.l);
    J_ = p.J_p / (p.rho * A * p.l * p.l * p.l);
    h2_ = tau2_ * (11.0L / 120 + mu_ / 3 + J_ / 2);
    const auto z = [this](LD u) {
      return std::sin(u) + std::cos(u) * std::tanh(u) +
             4 * J_ * u * u * u * std::sin(u) * std::tanh(u);
    };
    for (LD u = 0.1L; sigma_.size() < 200; u += 0.01L) {
      if ((z(u) < 0) == (z(u + 0.01L) < 0)) continue;
      const LD r = bisect(z, u, u + 0.01L);
      const CLD beta(r, r);
      sigma_.push_back(2 * r * r / std::sqrt(tau2_));
      coef_.push_back((tau2_ * D(beta) / (2.0L * std::pow(r, 4) * Np(beta))).real());
    }
    if (J_ > 0) {  // the real root β_z of N: the zero pair ±jω_z
      const auto n = [this](LD b) { return N(CLD(b, 0)).real(); };
      for (LD b = 0.01L;; b += 0.01L) {
        if ((n(b) < 0) != (n(b + 0.01L) < 0)) {
          const LD bz = bisect(n, b, b + 0.01L);
          omega_z_ = bz * bz / std::sqrt(tau2_);
          pair_ = (-2.0L * D(CLD(bz, 0)) / (omega_z_ * omega_z_ * Np(CLD(bz, 0)))).real();
          break;
        }
      }
    }
  }
  // ψ₄(τ) (order 4), ψ₃(τ) (order 3) or ψ₂(τ) = ψ₃′ (order 2).
  [[nodiscard]] LD psi(int order, LD tau) const {
    const LD x = std::abs(tau);
    LD s = 0;
    for (std::size_t n = 0; n < sigma_.size(); ++n) {
      s += std::pow(sigma_[n], order == 4   ? -1
                               : order == 3 ? 0
                                            : 1) *
           coef_[n] * std::exp(-sigma_[n] * x);
    }
    const LD wz = omega_z_, A = pair_;
    if (order == 4) {
      const LD causal =
          tau > 0 ? tau * tau * tau / 6 + h2_ * tau + (wz > 0 ? 2 * A / wz * std::sin(wz * tau) : 0)
                  : 0;
      return causal - s;
    }
    if (order == 3) {
      const LD causal = tau > 0 ? tau * tau / 2 + h2_ + 2 * A * std::cos(wz * tau) : 0;
      return causal + (tau > 0 ? s : -s);
    }
    const LD causal = tau > 0 ? tau - 2 * A * wz * std::sin(wz * tau) : 0;
    return causal - s;
  }
  // θ (derivative 0) or θ̇ (1) of a target with acceleration and jerk jumps.
  [[nodiscard]] double hub(const arm::TipTrajectory& tip, double t, int derivative = 0) const {
    LD th = 0;
    for (const auto& sw : tip.switches) {
      const LD tau = static_cast<LD>(t) - sw.t;
      if (sw.delta_a != 0) th += sw.delta_a * psi(3 - derivative, tau);
      if (sw.delta_j != 0) th += sw.delta_j * psi(4 - derivative, tau);
    }
    return static_cast<double>(th);
  }

 private:
  template <typename F>
  static LD bisect(const F& f, LD a, LD b) {
    for (int i = 0; i < 200 && b - a > 1e-18L * b; ++i) {
      const LD m = 0.5L * (a + b);
      ((f(a) < 0) == (f(m) < 0) ? a : b) = m;
    }
    return 0.5L * (a + b);
  }
  [[nodiscard]] CLD N(CLD b) const {
    return std::sin(b) + std::sinh(b) + J_ * b * b * b * (std::cos(b) - std::cosh(b));
  }
  [[nodiscard]] CLD Np(CLD b) const {
    return std::cos(b) + std::cosh(b) +
           J_ * (3.0L * b * b * (std::cos(b) - std::cosh(b)) -
                 b * b * b * (std::sin(b) + std::sinh(b)));
  }
  [[nodiscard]] CLD D(CLD b) const {
    const CLD c = std::cos(b), s = std::sin(b), ch = std::cosh(b), sh = std::sinh(b);
    return 1.0L + c * ch - J_ * b * b * b * (c * sh + ch * s) + mu_ * b * (c * sh - ch * s) +
           mu_ * J_ * b * b * b * b * (1.0L - c * ch);
  }
  LD tau2_ = 1, mu_ = 0, J_ = 0, h2_ = 0, omega_z_ = 0, pair_ = 0;
  std::vector<LD> sigma_, coef_;
};

struct Case {
  bool steel;
  double M_p, J_p;
};
const Case kCases[] = {{false, 0.0, 0.0},  {false, 0.1, 0.0}, {false, 0.1, 5e-4},
                       {false, 0.0, 2e-4}, {true, 0.0, 0.0},  {true, 0.1, 5e-4}};

bool nearSwitch(const arm::TipTrajectory& tip, double t, double margin) {
  for (const auto& sw : tip.switches) {
    if (std::abs(t - sw.t) < margin) return true;
  }
  return false;
}

TEST(ResidueExpansion, MatchesTheLongDoubleSeriesAwayFromTheSwitches) {
  const auto tip = *arm::bangBangTip(1.0, 0.5, 1.0);
  std::vector<double> t;
  for (int k = 0; k <= 500; ++k) t.push_back(0.005 * k);
  for (const Case& c : kCases) {
    const arm::ArmParams p = armOf(c.steel, c.M_p, c.J_p);
    const auto model = arm::BeamModel::make(p);
    ASSERT_TRUE(model);
    const auto e = arm::ResidueExpansion::make(*model);
    ASSERT_TRUE(e) << e.error().message;
    const auto f = arm::fastHubAngle(*e, tip, t);
    ASSERT_TRUE(f) << f.error().message;
    const LongDoubleSeries ref(p);
    double worst = 0.0, worst_v = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      EXPECT_LE(f->error_estimate[k], 1e-7) << t[i];
      if (nearSwitch(tip, t[i], 5e-3 - 1e-12)) continue;
      worst = std::max(worst, std::abs(f->theta[k] - ref.hub(tip, t[i])));
      worst_v = std::max(worst_v, std::abs(f->velocity[k] - ref.hub(tip, t[i], 1)));
    }
    EXPECT_LE(worst, 1e-9) << "steel " << c.steel << " M_p " << c.M_p << " J_p " << c.J_p;
    EXPECT_LE(worst_v, 1e-8) << "steel " << c.steel << " M_p " << c.M_p << " J_p " << c.J_p;
    EXPECT_EQ(f->switch_samples, 3);  // the three switch instants, nothing else
    EXPECT_GT(f->max_terms, 5);
  }
}

TEST(ResidueExpansion, OnTheSwitchesWithinTheErrorOfHosonoAtTightSettings) {
  const auto tip = *arm::bangBangTip(1.0, 0.5, 1.0);
  const std::vector<double> t = {0.5, 1.0, 1.5};
  for (const Case& c : {kCases[1], kCases[5]}) {
    const auto model = arm::BeamModel::make(armOf(c.steel, c.M_p, c.J_p));
    const auto e = arm::ResidueExpansion::make(*model);
    ASSERT_TRUE(e);
    const auto f = arm::fastHubAngle(*e, tip, t);
    arm::HubInversionOptions o;
    o.ilt.adaptive = true;
    o.ilt.tolerance = 1e-11;
    o.ilt.k_max = 65536;
    o.velocity = false;
    const auto h = arm::invertHubAngle(*model, tip, t, o);
    ASSERT_TRUE(f && h);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      EXPECT_LE(f->error_estimate[k], 1e-9) << t[i];
      EXPECT_LE(h->error_estimate[k], 1e-9) << t[i];  // the reference is tight enough to judge
      EXPECT_NEAR(f->theta[k], h->theta[k], f->error_estimate[k] + h->error_estimate[k] + 1e-11)
          << t[i] << " steel " << c.steel;
    }
  }
}

TEST(ResidueExpansion, OffTheGridNearASwitchAgainstTheSeriesAtOneHundredDigits) {
  // S_{−1}, S₀, S₁ at 0.3 ms and 1.2 ms from a switch, where the double series cannot be summed
  // (terms up to e^142): tests/core/arm/residue_expansion_reference.py (mpmath, 100 digits, 260
  // zero pairs). Off the grid Hosono's FT is no reference here: at 0.5003 s its estimate reads
  // 4e−9 while it is 3.6e−8 off.
  struct Ref {
    Case c;
    double x, s[3];
  };
  const Ref refs[] = {
      {kCases[1], 3e-4, {-0.000723035040755335894, -0.0171817970514751976, -0.213602605878150534}},
      {kCases[1],
       1.2e-3,
       {-0.000707660892312377341, -0.0169826983682042605, -0.224028966938014525}},
      {kCases[5], 3e-4, {-0.000360146677294626008, -0.00917910749243942879, -0.202343001892288593}},
      {kCases[5],
       1.2e-3,
       {-0.000351967661619905232, -0.00899615654998097671, -0.199161865389453716}},
  };
  for (const Ref& r : refs) {
    const auto model = arm::BeamModel::make(armOf(r.c.steel, r.c.M_p, r.c.J_p));
    const auto e = arm::ResidueExpansion::make(*model);
    ASSERT_TRUE(e);
    for (int k = -1; k <= 1; ++k) {
      const arm::BasisValue v = e->integral(k, r.x);
      EXPECT_LE(v.error, 1e-12);
      EXPECT_NEAR(v.value, r.s[k + 1], v.error + 1e-15) << r.x << " k " << k;
    }
    // basis() picks the integral there and adds the causal part: ψ₃(±x), ψ₂(±x).
    EXPECT_NEAR(e->basis(3, r.x).value, e->causal(3, r.x) + r.s[1], 1e-12);
    EXPECT_NEAR(e->basis(3, -r.x).value, -r.s[1], 1e-12);
    EXPECT_NEAR(e->basis(2, -r.x).value, -r.s[2], 1e-12);
    EXPECT_EQ(e->basis(2, r.x).terms, 0);
  }
}

TEST(ResidueExpansion, TimeReversalSymmetryOfTheSymmetricTarget) {
  const auto tip = *arm::bangBangTip(1.0, 0.5, 1.0);
  for (const Case& c : {kCases[0], kCases[1], kCases[4]}) {
    const auto model = arm::BeamModel::make(armOf(c.steel, c.M_p, c.J_p));
    const auto e = arm::ResidueExpansion::make(*model);
    std::vector<double> t;
    for (int k = -100; k <= 100; ++k) t.push_back(1.0 + 0.005 * k);
    const auto f = arm::fastHubAngle(*e, tip, t);
    ASSERT_TRUE(f);
    for (int k = 0; k <= 100; ++k) {
      EXPECT_NEAR(f->theta[100 + k] + f->theta[100 - k], 1.0, 1e-12) << k;
      EXPECT_NEAR(f->velocity[100 + k], f->velocity[100 - k], 1e-10) << k;
    }
  }
}

TEST(ResidueExpansion, SeriesAndIntegralAgreeWhereBothConverge) {
  for (const Case& c : kCases) {
    const auto model = arm::BeamModel::make(armOf(c.steel, c.M_p, c.J_p));
    const auto e = arm::ResidueExpansion::make(*model);
    ASSERT_TRUE(e);
    for (double x : {0.005, 0.02}) {
      for (int k = -1; k <= 1; ++k) {
        const arm::BasisValue s = e->series(k, x), i = e->integral(k, x);
        EXPECT_NEAR(s.value, i.value, s.error + i.error + 1e-13) << x << " " << k;
        EXPECT_LE(i.error, 1e-11);
      }
    }
    // The limit at the switch: S₀(0+) = −P₃(0)/2 (the odd part of ψ₃ vanishes).
    EXPECT_NEAR(e->integral(0, 0.0).value, -0.5 * e->causal(3, 0.0), 1e-15);
  }
}

// The jerk-limited tip target (the planner's S-curve, W = Σ Δj e^(−st_j)/s⁴): its switches are
// off the sample grid; θ, θ̇ against the long-double series (ψ₄, ψ₃) and the model's own
// residue series, and the oscillation of θ̇ near the switches against the bang-bang target's.
TEST(ResidueExpansion, JerkLimitedTargetAgainstTheLongDoubleSeries) {
  const auto sc = arm::restToRestTip(1.0, 2.0, 4.0, 0.5, 40.0);
  ASSERT_TRUE(sc) << sc.error().message;
  for (const auto& sw : sc->switches) EXPECT_EQ(sw.delta_a, 0.0);
  ASSERT_FALSE(sc->switches.empty());
  std::vector<double> t;
  for (int k = 0; k <= 500; ++k) t.push_back(0.005 * k);
  for (const Case& c : {kCases[1], kCases[2], kCases[4]}) {
    const arm::ArmParams p = armOf(c.steel, c.M_p, c.J_p);
    const auto model = arm::BeamModel::make(p);
    const auto e = arm::ResidueExpansion::make(*model);
    const auto f = arm::fastHubAngle(*e, *sc, t);
    ASSERT_TRUE(e && f);
    const LongDoubleSeries ref(p);
    double worst = 0.0, worst_v = 0.0, worst_r = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      EXPECT_LE(f->error_estimate[k], 1e-7) << t[i];
      if (nearSwitch(*sc, t[i], 5e-3)) continue;
      worst = std::max(worst, std::abs(f->theta[k] - ref.hub(*sc, t[i])));
      worst_v = std::max(worst_v, std::abs(f->velocity[k] - ref.hub(*sc, t[i], 1)));
      if (!nearSwitch(*sc, t[i], 0.02)) {
        worst_r = std::max(worst_r,
                           std::abs(f->theta[k] - arm::hubAngleResidueSeries(*model, *sc, t[i])));
      }
    }
    EXPECT_LE(worst, 1e-9);
    EXPECT_LE(worst_v, 1e-8);
    EXPECT_LE(worst_r, 1e-9);
    if (c.J_p == 0.0) {  // (with J_p > 0 the hub keeps oscillating at ω_z)
      EXPECT_NEAR(f->theta[static_cast<Eigen::Index>(t.size()) - 1], 1.0, 1e-9);
    }
  }
  // The S-curve removes the fast oscillation of θ̇ near the switches: the largest second
  // difference of θ̇ over the samples, P2's payload arm.
  const auto model = arm::BeamModel::make(armOf(false, 0.1, 0.0));
  const auto e = arm::ResidueExpansion::make(*model);
  const auto bb = arm::fastHubAngle(*e, *arm::bangBangTip(1.0, 0.5, 1.0), t);
  const auto js = arm::fastHubAngle(*e, *sc, t);
  auto wiggle = [](const Eigen::VectorXd& v) {
    double w = 0.0;
    for (Eigen::Index k = 1; k + 1 < v.size(); ++k)
      w = std::max(w, std::abs(v[k + 1] - 2 * v[k] + v[k - 1]));
    return w;
  };
  EXPECT_GT(wiggle(bb->velocity), 10.0 * wiggle(js->velocity));
}

TEST(ResidueExpansion, DampingAndBadInput) {
  arm::ArmParams p;
  p.c = 1e-4;
  const auto e = arm::ResidueExpansion::make(*arm::BeamModel::make(p));
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().code, ErrorCode::kUnsupported);
  const auto ok = arm::ResidueExpansion::make(*arm::BeamModel::make(arm::ArmParams{}));
  const auto tip = *arm::bangBangTip(1.0, 0.5, 1.0);
  EXPECT_FALSE(arm::fastHubAngle(*ok, tip, {0.1, NAN}));
  arm::FastHubOptions o;
  o.velocity_every = 0;
  EXPECT_FALSE(arm::fastHubAngle(*ok, tip, {0.1}, o));
}

}  // namespace
