#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {
namespace {

trajectory::Trajectory plan(double D, double v, double a, double T, double settle = 0.3) {
  trajectory::MotionParams p;
  p.distance = D;
  p.v_max = v;
  p.a_max = a;
  p.T = T;
  p.settle_time = settle;
  return *trajectory::planTrajectory(p);
}

belt::BeltModel paperModel() { return *belt::makeBeltModel(belt::BeltParams{}); }

// Hand-derived Taylor coefficients of F = (Q/a0)(1 + s/γ)⁻⁴ at 0, with (1+x)⁻⁴ = 1 − 4x + 10x².
TEST(ExactCompensation, TaylorCoefficientsAreHandDerived) {
  const auto m = paperModel();
  const double g = 130.0;
  const double a0 = m.Q.coefficient(0), a1 = m.Q.coefficient(1), a2 = m.Q.coefficient(2);
  auto resp =
      ExactResponse::make(makeCompensator(m, g, Target::kLoad), plan(6.28, 24, 4314, 2.5e-4).exact);
  ASSERT_TRUE(resp);
  EXPECT_NEAR(resp->taylor()[0], 1.0, 1e-15);
  const double f1 = a1 / a0 - 4 / g;
  const double f2 = a2 / a0 - 4 * a1 / (a0 * g) + 10 / (g * g);
  EXPECT_NEAR(resp->taylor()[1], f1, 1e-14 * std::abs(f1));
  EXPECT_NEAR(resp->taylor()[2], f2, 1e-12 * std::abs(f2));
  // Continuity of u and u̇ at a switch: f2 + φ(0) = 0 and f1 + φ'(0) = 0 (docs/design.md §5).
  EXPECT_NEAR(resp->taylor()[2] + resp->transient(0, 0), 0.0, 1e-12 * std::abs(f2));
  EXPECT_NEAR(resp->taylor()[1] + resp->transient(0, 1), 0.0, 1e-12 * std::abs(f1));
}

// During the cruise, long after the switch transients have decayed, r is a ramp and
// u = r + f1·v exactly (the ramp's value of F·r, derived by hand above).
TEST(ExactCompensation, RampValueIsHandDerived) {
  const auto m = paperModel();
  const double g = 130.0, v = 2.0;
  const auto r = plan(3.0, v, 50.0, 1e-3);  // t_a = 0.04 s, cruise 1.46 s
  const Compensator f = makeCompensator(m, g, Target::kLoad);
  auto resp = ExactResponse::make(f, r.exact);
  ASSERT_TRUE(resp);
  const double a0 = m.Q.coefficient(0), a1 = m.Q.coefficient(1);
  const double f1 = a1 / a0 - 4 / g;
  for (double t : {0.8, 1.0, 1.2}) {
    const auto y = resp->evaluate(t);
    const auto rs = r.exact.evaluate(t);
    EXPECT_NEAR(y.pos - rs.pos, f1 * v, 1e-12) << t;
    EXPECT_NEAR(y.vel, v, 1e-10) << t;
    EXPECT_NEAR(y.acc, 0.0, 1e-8) << t;
  }
  // During the constant acceleration A (long after t = 0): u − r = f1 ṙ + f2 A.
  const auto r2 = plan(100.0, 50.0, 20.0, 1e-3);  // t_a = 2.5 s
  auto resp2 = ExactResponse::make(f, r2.exact);
  const double f2 = resp2->taylor()[2];
  const auto rs = r2.exact.evaluate(1.5);
  EXPECT_NEAR(resp2->evaluate(1.5).pos - rs.pos, f1 * rs.vel + f2 * 20.0, 1e-11);
}

// Independent check: propagate the compensator's state equation (controllable canonical form of
// F, not the closed form) driven by the piecewise-quadratic r exactly, with the matrix
// exponential of the augmented system [x; r; ṙ; r̈] between sample and switch instants.
TEST(ExactCompensation, MatchesAugmentedMatrixExponential) {
  const auto m = paperModel();
  for (Target target : {Target::kLoad, Target::kMotor}) {
    const Compensator f = makeCompensator(m, 130.0, target);
    // The canonical form balanced at w, the geometric mean of the pole magnitudes (its plain
    // coefficients reach γ⁴ ≈ 3e8).
    const auto tf = f.transferFunction();
    const double w =
        std::pow(std::abs(tf.den.coefficient(0) / tf.den.leading()), 1.0 / tf.den.degree());
    auto ss = lti::toStateSpace(tf, w);
    ASSERT_TRUE(ss) << ss.error().message;
    const Eigen::Index n = ss->order();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 3, n + 3);
    M.topLeftCorner(n, n) = ss->A;
    M.block(0, n, n, 1) = ss->B;
    M(n, n + 1) = 1;
    M(n + 1, n + 2) = 1;
    const auto r = plan(6.28, 24, 4314, 2.5e-4, 0.05);
    auto exact = exactTaughtData(f, r);
    ASSERT_TRUE(exact);
    Eigen::VectorXd X = Eigen::VectorXd::Zero(n + 3);
    double t = 0.0;
    const auto sw = r.switches();
    std::size_t j = 0;
    double worst = 0.0;
    for (Eigen::Index k = 0; k < r.t.size(); ++k) {
      const double tk = r.t[k];
      while (j < sw.size() && sw[j].t <= tk) {
        X = (M * (sw[j].t - t)).exp() * X;
        t = sw[j].t;
        X[n + 2] += sw[j].delta_a;
        ++j;
      }
      X = (M * (tk - t)).exp() * X;
      t = tk;
      const double u = (ss->C.row(0) * X.head(n))(0) + ss->D[0] * X[n];
      worst = std::max(worst, std::abs(u - exact->u[k]));
    }
    EXPECT_LT(worst, 1e-9 * 6.28) << "target " << static_cast<int>(target);
  }
}

TEST(ExactCompensation, VelocityAndAccelerationAreDerivativesOfU) {
  const auto m = paperModel();
  const Compensator f = makeCompensator(m, 130.0, Target::kLoad);
  const auto r = plan(6.28, 24, 4314, 2.5e-4);
  auto resp = ExactResponse::make(f, r.exact);
  const double h = 1e-6;
  for (double t : {0.002, 0.01, 0.1, 0.27, 0.3}) {
    const auto y = resp->evaluate(t);
    const double dv = (resp->evaluate(t + h).pos - resp->evaluate(t - h).pos) / (2 * h);
    const double da = (resp->evaluate(t + h).vel - resp->evaluate(t - h).vel) / (2 * h);
    EXPECT_NEAR(y.vel, dv, 1e-6 * std::max(1.0, std::abs(dv))) << t;
    EXPECT_NEAR(y.acc, da, 1e-4 * std::max(1.0, std::abs(da))) << t;
  }
}

TEST(ExactCompensation, FilterAloneGivesHr) {
  // H·r for a ramp r = v t − v·4/γ once the transients decayed (H'(0) = −4/γ).
  const auto r = plan(3.0, 2.0, 50.0, 1e-3);
  auto resp = ExactResponse::make(makeFilter(130.0), r.exact);
  ASSERT_TRUE(resp);
  EXPECT_NEAR(resp->evaluate(1.0).pos - r.exact.evaluate(1.0).pos, -2.0 * 4 / 130.0, 1e-13);
  // Final value D with zero velocity long after the move.
  EXPECT_NEAR(resp->evaluate(r.move_time + 1.0).pos, 3.0, 1e-12);
}

// The sampled recursion (exactTaughtData, ExactResponse::sample) against evaluate() per sample:
// equal to rounding (1e-12 of the series' scale) for both targets and the filter alone, on the
// paper's T and on a fine grid (many recursion steps between reseeds and switches).
TEST(ExactCompensation, SampledRecursionMatchesEvaluate) {
  const auto m = paperModel();
  for (double T : {2.5e-4, 5.67e-6}) {
    const auto r = plan(6.28, 24, 4314, T);
    for (const Compensator& f :
         {makeCompensator(m, 130.0, Target::kLoad), makeCompensator(m, 130.0, Target::kMotor),
          makeFilter(130.0), makeIdealSpikeFilter(m.params, 130.0)}) {
      auto resp = ExactResponse::make(f, r.exact);
      ASSERT_TRUE(resp) << resp.error().message;
      auto sampled = exactTaughtData(f, r);
      ASSERT_TRUE(sampled);
      auto positions = exactResponseSamples(f, r);
      ASSERT_TRUE(positions);
      ASSERT_EQ(sampled->u.size(), r.t.size());
      double scale[3] = {sampled->u.cwiseAbs().maxCoeff(), sampled->u_vel.cwiseAbs().maxCoeff(),
                         sampled->u_acc.cwiseAbs().maxCoeff()};
      double worst[3] = {0, 0, 0};
      for (Eigen::Index k = 0; k < r.t.size(); ++k) {
        const auto y = resp->evaluate(r.t[k]);
        worst[0] = std::max(worst[0], std::abs(y.pos - sampled->u[k]));
        worst[1] = std::max(worst[1], std::abs(y.vel - sampled->u_vel[k]));
        worst[2] = std::max(worst[2], std::abs(y.acc - sampled->u_acc[k]));
        ASSERT_EQ((*positions)[k], sampled->u[k]) << k;
      }
      for (int d = 0; d < 3; ++d) EXPECT_LE(worst[d], 1e-12 * scale[d]) << "T " << T << " d " << d;
    }
  }
}

// Discrete variants converge to the exact u: ZOH to first order in T, FOH and Tustin to second.
TEST(DiscreteCompensation, ConvergenceOrders) {
  const auto m = paperModel();
  const Compensator f = makeCompensator(m, 130.0, Target::kLoad);
  auto error = [&](double T, lti::Hold hold) {
    const auto r = plan(6.28, 24, 4314, T);
    const auto exact = *exactTaughtData(f, r);
    const auto u = *discreteTaughtData(f, r, hold);
    return (u - exact.u).cwiseAbs().maxCoeff();
  };
  const double zoh1 = error(2.5e-4, lti::Hold::kZoh), zoh2 = error(1.25e-4, lti::Hold::kZoh);
  EXPECT_NEAR(zoh1 / zoh2, 2.0, 0.3);
  for (lti::Hold hold : {lti::Hold::kFoh, lti::Hold::kTustin}) {
    const double e1 = error(2.5e-4, hold), e2 = error(1.25e-4, hold);
    EXPECT_GT(e1 / e2, 3.0) << static_cast<int>(hold);
    EXPECT_LT(e1, zoh1);
  }
}

}  // namespace
}  // namespace flexteach::compensation

namespace flexteach::compensation {
namespace {

trajectory::Trajectory planSCurve(double j_max, double settle = 0.05) {
  trajectory::MotionParams p;  // the paper's move
  p.j_max = j_max;
  p.settle_time = settle;
  return *trajectory::planTrajectory(p);
}

// Continuity of u, u̇, ü at a jerk jump: f3 + ψ(0) = 0, f2 + ψ'(0) = 0, f1 + ψ''(0) = 0.
TEST(ExactCompensation, JerkTransientMakesUContinuous) {
  const auto m = *belt::makeBeltModel(belt::BeltParams{});
  for (Target target : {Target::kLoad, Target::kMotor}) {
    auto resp = ExactResponse::make(makeCompensator(m, 130.0, target), planSCurve(2e6).exact);
    ASSERT_TRUE(resp);
    const auto& f = resp->taylor();
    EXPECT_NEAR(f[3] + resp->jerkTransient(0, 0), 0.0, 1e-11 * std::abs(f[3]));
    EXPECT_NEAR(f[2] + resp->jerkTransient(0, 1), 0.0, 1e-11 * std::abs(f[2]));
    EXPECT_NEAR(f[1] + resp->jerkTransient(0, 2), 0.0, 1e-11 * std::abs(f[1]));
  }
}

// The closed form for a piecewise-cubic r against the compensator's state equation driven by
// r exactly: the augmented system [x; r; ṙ; r̈; r⃛] with jerk jumps, as for the trapezoid.
TEST(ExactCompensation, SCurveMatchesAugmentedMatrixExponential) {
  const auto m = *belt::makeBeltModel(belt::BeltParams{});
  const auto r = planSCurve(2e6);
  ASSERT_EQ(r.kind, trajectory::ProfileKind::kSCurve);
  const Compensator filters[3] = {makeCompensator(m, 130.0, Target::kLoad),
                                  makeCompensator(m, 130.0, Target::kMotor), makeFilter(130.0)};
  for (int which = 0; which < 3; ++which) {
    const Compensator& f = filters[which];
    const auto tf = f.transferFunction();
    const double w =
        std::pow(std::abs(tf.den.coefficient(0) / tf.den.leading()), 1.0 / tf.den.degree());
    auto ss = lti::toStateSpace(tf, w);
    ASSERT_TRUE(ss) << ss.error().message;
    const Eigen::Index n = ss->order();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 4, n + 4);
    M.topLeftCorner(n, n) = ss->A;
    M.block(0, n, n, 1) = ss->B;
    M(n, n + 1) = 1;
    M(n + 1, n + 2) = 1;
    M(n + 2, n + 3) = 1;
    auto exact = exactTaughtData(f, r);
    ASSERT_TRUE(exact);
    Eigen::VectorXd X = Eigen::VectorXd::Zero(n + 4);
    double t = 0.0;
    const auto sw = r.switches();
    ASSERT_EQ(sw.size(), 8u);
    std::size_t j = 0;
    double worst = 0.0, worst_vel = 0.0;
    for (Eigen::Index k = 0; k < r.t.size(); ++k) {
      const double tk = r.t[k];
      while (j < sw.size() && sw[j].t <= tk) {
        X = (M * (sw[j].t - t)).exp() * X;
        t = sw[j].t;
        X[n + 2] += sw[j].delta_a;
        X[n + 3] += sw[j].delta_j;
        ++j;
      }
      X = (M * (tk - t)).exp() * X;
      t = tk;
      const double u = (ss->C.row(0) * X.head(n))(0) + ss->D[0] * X[n];
      // u̇ = C ẋ + D ṙ with ẋ = A x + B r.
      const double du =
          (ss->C.row(0) * (ss->A * X.head(n) + ss->B * X[n]))(0) + ss->D[0] * X[n + 1];
      worst = std::max(worst, std::abs(u - exact->u[k]));
      worst_vel = std::max(worst_vel, std::abs(du - exact->u_vel[k]));
    }
    EXPECT_LT(worst, 1e-9 * 6.28) << "filter " << which;
    EXPECT_LT(worst_vel, 1e-7 * 24.0) << "filter " << which;
  }
}

TEST(ExactCompensation, SCurveVelocityAndAccelerationAreDerivativesOfU) {
  const auto m = *belt::makeBeltModel(belt::BeltParams{});
  const auto r = planSCurve(2e6);
  auto resp = ExactResponse::make(makeCompensator(m, 130.0, Target::kLoad), r.exact);
  ASSERT_TRUE(resp);
  const double h = 1e-6;
  for (double t : {0.001, 0.004, 0.01, 0.1, 0.268, 0.3}) {
    const auto y = resp->evaluate(t);
    const double dv = (resp->evaluate(t + h).pos - resp->evaluate(t - h).pos) / (2 * h);
    const double da = (resp->evaluate(t + h).vel - resp->evaluate(t - h).vel) / (2 * h);
    EXPECT_NEAR(y.vel, dv, 1e-6 * std::max(1.0, std::abs(dv))) << t;
    EXPECT_NEAR(y.acc, da, 1e-4 * std::max(1.0, std::abs(da))) << t;
  }
}

}  // namespace
}  // namespace flexteach::compensation
