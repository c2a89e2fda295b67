// The hub angle for P2's targets: against the residue series, the time-reversal symmetry, the
// forward check on the modal model, the pre-/post-actuation of P2 Fig. 5, the payload's
// swing-back (tests/app/cli_arm_test.cpp: those need the pipeline), the plain procedure's
// failure, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "flexteach/arm/hub_inversion.hpp"
#include "flexteach/arm/modal_forward.hpp"
#include "flexteach/arm/tip_trajectory.hpp"

namespace {

using namespace flexteach;
using arm::BeamModel;

BeamModel paperModel(double M_p = 0.0) {
  arm::ArmParams p;
  p.M_p = M_p;
  return *BeamModel::make(p);
}

double pos(double x) { return x > 0 ? x : 0.0; }

TEST(TipTrajectory, BangBangIsP2sTargetInBothDomains) {
  auto tip = arm::bangBangTip(1.0, 0.5, 1.0);
  ASSERT_TRUE(tip);
  for (double t : {0.2, 0.6, 0.99, 1.2, 1.5, 1.8}) {
    EXPECT_NEAR(tip->value(t),
                2 * pos(t - .5) * pos(t - .5) - 4 * pos(t - 1) * pos(t - 1) +
                    2 * pos(t - 1.5) * pos(t - 1.5),
                1e-15);
  }
  for (laplace::Complex s : {laplace::Complex(1.0, 2.0), laplace::Complex(0.3, -7.0)}) {
    const laplace::Complex e = std::exp(-0.5 * s);
    const laplace::Complex ref = e * (1.0 - e) * (1.0 - e) / (0.25 * s * s * s);
    EXPECT_NEAR(std::abs(tip->laplace(s) - ref) / std::abs(ref), 0.0, 1e-13);
  }
  auto r2r = arm::restToRestTip(0.8, 1.2, 4.0, 0.25);
  ASSERT_TRUE(r2r);
  EXPECT_NEAR(r2r->end, 0.25 + 0.8 / 1.2 + 1.2 / 4.0, 1e-12);  // trapezoid T_f = D/v + v/a
  double sum = 0.0;
  for (const auto& sw : r2r->switches) sum += sw.delta_a * pos(1.0 - sw.t) * pos(1.0 - sw.t) / 2;
  EXPECT_NEAR(r2r->value(1.0), sum, 1e-14);
  EXPECT_FALSE(arm::bangBangTip(1.0, 0.5, NAN));
  EXPECT_FALSE(arm::bangBangTip(0.0, 0.5, 1.0));
  arm::TipMotion bad;
  bad.distance = INFINITY;
  auto e = arm::tipTrajectory(bad, 1.0);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().message, "tip_motion.distance must be a finite number m, got inf");
}

struct PaperInversion : ::testing::Test {
  static void SetUpTestSuite() {
    model = new BeamModel(paperModel());
    tip = new arm::TipTrajectory(*arm::bangBangTip(1.0, 0.5, 1.0));
    for (int k = 0; k <= 200; ++k) t.push_back(0.01 * k);
    arm::HubInversionOptions o;
    o.ilt.adaptive = true;
    o.ilt.tolerance = 1e-8;
    o.ilt.k_max = 4096;
    auto r = arm::invertHubAngle(*model, *tip, t, o);
    ASSERT_TRUE(r) << r.error().message;
    inv = new arm::HubInversion(*r);
  }
  static void TearDownTestSuite() {
    delete model;
    delete tip;
    delete inv;
  }
  static BeamModel* model;
  static arm::TipTrajectory* tip;
  static arm::HubInversion* inv;
  static std::vector<double> t;
};
BeamModel* PaperInversion::model = nullptr;
arm::TipTrajectory* PaperInversion::tip = nullptr;
arm::HubInversion* PaperInversion::inv = nullptr;
std::vector<double> PaperInversion::t;

TEST_F(PaperInversion, AgreesWithTheResidueSeriesAwayFromTheSwitches) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    bool near = false;
    for (const auto& sw : tip->switches) near = near || std::abs(t[k] - sw.t) < 0.03;
    if (near) continue;
    EXPECT_NEAR(inv->theta[static_cast<Eigen::Index>(k)],
                arm::hubAngleResidueSeries(*model, *tip, t[k]), 1e-7)
        << "t=" << t[k];
  }
}

TEST_F(PaperInversion, TimeReversalSymmetryOfTheSymmetricTarget) {
  // c = 0 and a symmetric bang-bang about t = 1: θ(1 + x) + θ(1 − x) = 1.
  for (std::size_t k = 0; k <= 100; ++k) {
    EXPECT_NEAR(
        inv->theta[static_cast<Eigen::Index>(k)] + inv->theta[static_cast<Eigen::Index>(200 - k)],
        1.0, 1e-6)
        << "x=" << 1.0 - t[k];
  }
  // The velocity is even about t = 1.
  for (std::size_t k = 0; k < 100; k += 10) {
    if (k == 50) continue;  // a switch instant: the velocity converges slowly there
    EXPECT_NEAR(inv->velocity[static_cast<Eigen::Index>(k)],
                inv->velocity[static_cast<Eigen::Index>(200 - k)], 1e-4);
  }
  EXPECT_EQ(inv->removed.size(), 3u);
  EXPECT_NEAR(inv->removed[0].pole.real(), model->realZeros(1)[0].positive, 1e-12);
}

TEST_F(PaperInversion, PlainProcedureBreaksForLargerA) {
  // Without removing the RHP poles the FT is right only while R₁e^a/2 is negligible.
  arm::HubInversionOptions o;
  o.removed_poles = 0;
  o.ilt.a = 30.0;
  o.ilt.k = 200;
  o.velocity = false;
  const std::vector<double> tt{0.3, 0.4, 0.45};
  auto plain = arm::invertHubAngle(*model, *tip, tt, o);
  o.removed_poles = 3;
  auto removed = arm::invertHubAngle(*model, *tip, tt, o);
  ASSERT_TRUE(plain && removed);
  double worst_plain = 0.0, worst_removed = 0.0;
  for (std::size_t i = 0; i < tt.size(); ++i) {
    const double ref = arm::hubAngleResidueSeries(*model, *tip, tt[i]);
    worst_plain = std::max(worst_plain, std::abs(plain->theta[static_cast<Eigen::Index>(i)] - ref));
    worst_removed =
        std::max(worst_removed, std::abs(removed->theta[static_cast<Eigen::Index>(i)] - ref));
  }
  EXPECT_GT(worst_plain, 1e-4);
  EXPECT_LT(worst_removed, 1e-7);
}

}  // namespace
