// G_tip at Hosono's nodes s_n = (a + j(n − ½)π)/t of the arm inversion against the unscaled
// closed form N(β)/(βD(β)) evaluated here with std::sin/std::sinh (independent of the library's
// scaled evaluation), where it does not overflow (|Re β|, |Im β| ≲ 40).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "flexteach/arm/beam_model.hpp"

namespace {

using flexteach::arm::BeamModel;
using C = std::complex<double>;

C closedForm(const BeamModel& m, C s) {
  const C lam = m.lambda(s);
  const C b = std::sqrt(std::sqrt(lam));
  const double mu = m.mu(), J = m.jp();
  const C sn = std::sin(b), cs = std::cos(b), sh = std::sinh(b), ch = std::cosh(b);
  const C b3 = b * b * b, b4 = b3 * b;
  const C N = sn + sh + J * b3 * (cs - ch);
  const C D = 1.0 + cs * ch - J * b3 * (cs * sh + ch * sn) + mu * b * (cs * sh - ch * sn) +
              mu * J * b4 * (1.0 - cs * ch);
  return N / (b * D);
}

TEST(BeamModelNodes, ScaledEvaluationMatchesTheClosedFormAtHosonoNodes) {
  for (auto [M_p, J_p, c] : {std::tuple{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.1, 1e-4, 2e-4}}) {
    flexteach::arm::ArmParams p;
    p.M_p = M_p;
    p.J_p = J_p;
    p.c = c;
    const BeamModel m = *BeamModel::make(p);
    double worst = 0.0;
    int checked = 0;
    for (double t : {0.05, 0.3, 1.0, 2.4}) {
      for (int n = 1; n <= 4096; n = n < 64 ? n + 1 : n * 2) {
        const C s(12.0 / t, (n - 0.5) * std::numbers::pi / t);
        const C b = std::sqrt(std::sqrt(m.lambda(s)));
        if (std::abs(b.real()) > 40 || std::abs(b.imag()) > 40) continue;
        const C ref = closedForm(m, s);
        worst = std::max(worst, std::abs(m.tipTransfer(s) - ref) / std::abs(ref));
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
    EXPECT_LT(worst, 1e-12) << "M_p " << M_p << " J_p " << J_p << " c " << c;
  }
}

}  // namespace
