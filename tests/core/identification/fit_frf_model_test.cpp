// fitFrf's model at the fitted parameters (one Schur decomposition per model, then a triangular
// solve per line) against lti::discreteResponse and lti::continuousResponse (a pivoted LU solve
// per line) of the same system, and both against an LU solve in long double.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "core/identification/frf_theory.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/lti/state_space.hpp"

namespace flexteach::identification {
namespace {

using namespace frf_theory;
using cld = std::complex<long double>;

// 200 log-spaced lines 1 Hz … 0.45/T, then up to the Nyquist frequency 1/(2T) (z = −1).
Eigen::VectorXd testLines() {
  const Eigen::VectorXd f = logLines();
  Eigen::VectorXd out(f.size() + 3);
  out << f, 0.47 / kT, 0.49 / kT, 0.5 / kT;
  return out;
}

// The paper's and the soft belt (fit_frf_test.cpp's cases, to 1e-12 up to 0.45/T), and harder
// ones (to 5e-12: there lti's own LU is 3e-12 off the long-double solve): an overdamped belt
// (ζ_a = 1.5: real load poles), a stiff belt (its resonance near the Nyquist frequency) and a
// slow servo (Kp/10).
struct Case {
  BeltParams b;
  double tol;
};
std::vector<Case> cases() {
  BeltParams over = paperBelt(), stiff = paperBelt(), slow = paperBelt();
  over.D_L = 3.0 * std::sqrt(over.K_L * over.J_L);
  stiff.K_L *= 15.0;
  slow.Kp /= 10.0;
  return {{paperBelt(), 1e-12}, {softBelt(), 1e-12}, {over, 5e-12}, {stiff, 5e-12}, {slow, 5e-12}};
}

// Fits D_L alone (delay fixed at τ) to the noise-free FRF of b, with the three channels.
FitFrfResult fitAt(const BeltParams& b, FrfModel model, double tau) {
  FrfData d;
  d.T = kT;
  d.f_hz = testLines();
  const TrueFrf h = trueFrf(b, d.f_hz, tau, model == FrfModel::kSampled);
  d.motor = channelOf(h.motor);
  d.load = channelOf(h.load);
  FitFrfParams p;
  p.initial = b;
  p.initial.D_L *= 1.1;
  p.free = {BeltParam::kD_L};
  p.channels = {FrfChannel::kMotor, FrfChannel::kLoad, FrfChannel::kRatio};
  p.model = model;
  p.fit_delay = false;
  p.delay_initial_s = tau;
  auto r = fitFrf(d, p);
  EXPECT_TRUE(r) << r.error().message;
  return r ? *r : FitFrfResult{};
}

// (zI − A_d)⁻¹ B0 (or (jωI − A)⁻¹ B) in long double: the outputs θ_M, θ_L.
std::pair<cd, cd> extendedResponse(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, cld s) {
  Eigen::Matrix<cld, 4, 4> A = -M.cast<long double>().cast<cld>();
  A.diagonal().array() += s;
  const Eigen::Matrix<cld, 4, 1> x =
      Eigen::PartialPivLU<Eigen::Matrix<cld, 4, 4>>(A).solve(b.cast<long double>().cast<cld>());
  return {cd(static_cast<double>(x[0].real()), static_cast<double>(x[0].imag())),
          cd(static_cast<double>(x[2].real()), static_cast<double>(x[2].imag()))};
}

double rel(cd a, cd b) { return std::abs(a / b - 1.0); }

struct Worst {
  double fit_lti = 0.0, fit_ext = 0.0, lti_ext = 0.0;
};

// The largest relative differences of the fit's model from lti's and from the long-double
// solve, and of lti's from the latter.
void expectModelMatchesLti(FrfModel model) {
  const bool sampled = model == FrfModel::kSampled;
  for (const auto& [truth, tol] : cases()) {
    const double tau = 1.5 * kT;
    const FitFrfResult r = fitAt(truth, model, tau);
    ASSERT_EQ(r.channels.size(), 3u);
    auto m = belt::makeBeltModel(r.params);
    ASSERT_TRUE(m);
    auto d = lti::discretize(m->physical, kT, lti::Hold::kZoh);
    ASSERT_TRUE(d);
    const Eigen::MatrixXd& M = sampled ? d->Ad : m->physical.A;
    const Eigen::VectorXd& b = sampled ? d->B0 : m->physical.B;
    Worst grid, top;  // the 200 lines up to 0.45/T; the three above
    for (Eigen::Index i = 0; i < r.f_hz.size(); ++i) {
      const double w = 2 * kPi * r.f_hz[i];
      auto y = sampled ? lti::discreteResponse(*d, w) : lti::continuousResponse(m->physical, w);
      ASSERT_TRUE(y);
      const cd delay = std::polar(1.0, -w * tau);
      const cd s = sampled ? std::polar(1.0, w * kT) : cd(0.0, w);
      const auto [xm, xl] = extendedResponse(M, b, cld(s.real(), s.imag()));
      const cd fm = r.channels[0].model[i], fl = r.channels[1].model[i];
      const cd fr = r.channels[2].model[i];
      Worst& at = r.f_hz[i] <= 0.45 / kT * (1 + 1e-12) ? grid : top;
      at.fit_lti = std::max({at.fit_lti, rel(fm, (*y)[0] * delay), rel(fl, (*y)[2] * delay),
                             rel(fr, (*y)[2] / (*y)[0])});
      at.fit_ext = std::max({at.fit_ext, rel(fm, xm * delay), rel(fl, xl * delay)});
      at.lti_ext = std::max({at.lti_ext, rel((*y)[0], xm), rel((*y)[2], xl)});
    }
    const std::string what = "K_L " + std::to_string(truth.K_L) + ", D_L " +
                             std::to_string(truth.D_L) + ", Kp " + std::to_string(truth.Kp);
    EXPECT_LT(grid.fit_lti, tol) << what;
    EXPECT_LT(grid.fit_ext, tol) << what;
    // Above 0.45/T the sampled load nears its sampling zero at z ≈ −1 (|G_L| ~1e-8 of its DC
    // value at 1/(2T)): a few digits fewer for any solve of the state equations.
    EXPECT_LT(top.fit_lti, 1e-10) << what;
    EXPECT_LT(top.fit_ext, 1e-10) << what;
    std::cout << "[ figures  ] " << (sampled ? "sampled" : "continuous") << " " << what
              << ": to 0.45/T fit vs lti " << grid.fit_lti << ", vs long double " << grid.fit_ext
              << " (lti " << grid.lti_ext << "); above: " << top.fit_lti << ", " << top.fit_ext
              << " (" << top.lti_ext << ")\n";
  }
}

TEST(FitFrfModel, SampledMatchesLtiDiscreteResponse) { expectModelMatchesLti(FrfModel::kSampled); }

TEST(FitFrfModel, ContinuousMatchesLtiContinuousResponse) {
  expectModelMatchesLti(FrfModel::kContinuous);
}

}  // namespace
}  // namespace flexteach::identification
