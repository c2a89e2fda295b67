#include "flexteach/simulation/belt_simulation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "flexteach/compensation/compensator.hpp"

namespace flexteach::simulation {
namespace {

// A unit step at t = 0 (held): x(t) = x_ss + V e^{Λt} V⁻¹ (0 − x_ss) with x_ss = [1, 0, 1, 0]
// and A = V Λ V⁻¹ — the modal solution, independent of the recursion and of the state scaling.
// (Eigen's expm of the augmented matrix at t = 25 ms is off by 2e-11 here, and A⁻¹(e^{At} − I)B
// by 1e-8: both checked against 40-digit arithmetic.)
TEST(BeltSimulation, NumericMatchesModalSolutionForAStep) {
  auto m = belt::makeBeltModel(belt::BeltParams{});
  ASSERT_TRUE(m);
  const double T = 2.5e-4;
  const Eigen::VectorXd u = Eigen::VectorXd::Ones(4001);
  auto sim = simulateNumeric(*m, u, T);
  ASSERT_TRUE(sim) << sim.error().message;
  const Eigen::Matrix4d A = m->physical.A;
  const Eigen::Vector4d B = m->physical.B;
  Eigen::ComplexEigenSolver<Eigen::Matrix4d> es(A);
  const Eigen::Matrix4cd V = es.eigenvectors();
  const Eigen::Vector4d x_ss(1, 0, 1, 0);
  const Eigen::Vector4cd c = V.partialPivLu().solve((-x_ss).cast<std::complex<double>>());
  for (Eigen::Index k : {1, 7, 100, 1000, 4000}) {
    const double t = static_cast<double>(k) * T;
    const Eigen::Vector4cd e = (es.eigenvalues() * t).array().exp();
    const Eigen::Vector4d x = x_ss + (V * (e.array() * c.array()).matrix()).real();
    EXPECT_NEAR(sim->motor_pos[k], x[0], 1e-12) << k;
    EXPECT_NEAR(sim->motor_vel[k], x[1], 1e-9) << k;
    EXPECT_NEAR(sim->load_pos[k], x[2], 1e-12) << k;
    EXPECT_NEAR(sim->load_vel[k], x[3], 1e-9) << k;
    // Accelerations from the state equation, right-continuous with u_k applied.
    const Eigen::Vector4d xdot = A * x + B * 1.0;
    EXPECT_NEAR(sim->motor_acc[k], xdot[1], 1e-6 * std::max(1.0, std::abs(xdot[1]))) << k;
    EXPECT_NEAR(sim->load_acc[k], xdot[3], 1e-6 * std::max(1.0, std::abs(xdot[3]))) << k;
  }
}

TEST(BeltSimulation, AnalyticMotorAccelerationJumpsAtAStep) {
  // s″(0+) of the motor is Kp Kv / J_M (relative degree 2 of G_M).
  const belt::BeltParams p{};
  auto m = belt::makeBeltModel(p);
  auto sim = simulateAnalytic(*m, Eigen::VectorXd::Ones(3), 2.5e-4);
  ASSERT_TRUE(sim) << sim.error().message;
  EXPECT_NEAR(sim->motor_acc[0], p.Kp * p.Kv / p.J_M, 1e-7 * p.Kp * p.Kv / p.J_M);
  EXPECT_NEAR(sim->motor_pos[0], 0.0, 1e-14);
  EXPECT_NEAR(sim->load_acc[0], 0.0, 1e-6);
}

// Random stable belt drives over decades: the recursion and the superposition agree.
TEST(BeltSimulation, NumericAndAnalyticAgreeOnRandomDrives) {
  std::mt19937_64 rng(42);
  auto logU = [&rng](double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
  };
  int tested = 0;
  for (int i = 0; i < 60; ++i) {
    belt::BeltParams p;
    p.Kp = logU(1, 100);
    p.Kv = logU(1e-4, 1e-1);
    p.J_M = logU(1e-6, 1e-3);
    p.J_L = logU(1e-6, 1e-2);
    p.K_L = logU(1, 1e4);
    p.D_L = (i % 5 == 0) ? 0.0 : logU(1e-6, 1e-1);
    auto m = belt::makeBeltModel(p);
    ASSERT_TRUE(m) << m.error().message;
    // Sample well below the fastest pole so that the test stays meaningful.
    double fastest = 0;
    for (const auto& pole : m->poles) fastest = std::max(fastest, std::abs(pole));
    const double T = std::min(1e-3, 0.2 / fastest);
    trajectory::MotionParams mp;
    mp.distance = 1.0;
    mp.v_max = 5.0;
    mp.a_max = 200.0;
    mp.T = T;
    mp.settle_time = 0.2;
    auto r = trajectory::planTrajectory(mp);
    if (!r || r->size() > 200000) continue;
    auto num = simulateNumeric(*m, r->pos, T);
    auto ana = simulateAnalytic(*m, r->pos, T);
    ASSERT_TRUE(num && ana);
    const double pos_err = std::max((num->load_pos - ana->load_pos).cwiseAbs().maxCoeff(),
                                    (num->motor_pos - ana->motor_pos).cwiseAbs().maxCoeff());
    const double vel_scale = std::max(1.0, num->motor_vel.cwiseAbs().maxCoeff());
    const double vel_err = (num->motor_vel - ana->motor_vel).cwiseAbs().maxCoeff();
    EXPECT_LT(pos_err, 1e-8) << "drive " << i;
    EXPECT_LT(vel_err, 1e-7 * vel_scale) << "drive " << i;
    ++tested;
  }
  EXPECT_GT(tested, 40);
}

// With the exact taught data the load follows H·r, delayed by the ZOH's half sample: the
// difference to H·r(t − T/2) is of order T² (here < 2 % of the undelayed difference).
TEST(BeltSimulation, CompensatedLoadFollowsHrWithHalfSampleDelay) {
  auto m = belt::makeBeltModel(belt::BeltParams{});
  trajectory::MotionParams mp;
  const double T = mp.T;
  auto r = trajectory::planTrajectory(mp);
  const auto f = compensation::makeCompensator(*m, 130.0, compensation::Target::kLoad);
  auto u = compensation::exactTaughtData(f, *r);
  auto sim = simulateNumeric(*m, u->u, T);
  auto h = compensation::ExactResponse::make(compensation::makeFilter(130.0), r->exact);
  double plain = 0, delayed = 0;
  for (Eigen::Index k = 1; k < r->t.size(); ++k) {
    plain = std::max(plain, std::abs(sim->load_pos[k] - h->evaluate(r->t[k]).pos));
    delayed = std::max(delayed, std::abs(sim->load_pos[k] - h->evaluate(r->t[k] - T / 2).pos));
  }
  EXPECT_LT(delayed, 0.02 * plain);
  // The undelayed difference is about (T/2)·max|d(H·r)/dt| ≈ (T/2)·v_max.
  EXPECT_NEAR(plain, 0.5 * T * 24.0, 0.1 * 0.5 * T * 24.0);
}

// The same for the jerk-limited objective (j_max = 2e6 rad/s³ on the paper's belt), to the same
// tolerances: the exact compensator handles the jerk jumps (H·r from the closed form of the
// filter, which exact_test.cpp checks against the augmented matrix exponential for S-curves).
TEST(BeltSimulation, CompensatedSCurveLoadFollowsHrWithHalfSampleDelay) {
  auto m = belt::makeBeltModel(belt::BeltParams{});
  trajectory::MotionParams mp;
  mp.j_max = 2e6;
  const double T = mp.T;
  auto r = trajectory::planTrajectory(mp);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->kind, trajectory::ProfileKind::kSCurve);
  const auto f = compensation::makeCompensator(*m, 130.0, compensation::Target::kLoad);
  auto u = compensation::exactTaughtData(f, *r);
  ASSERT_TRUE(u);
  auto sim = simulateNumeric(*m, u->u, T);
  ASSERT_TRUE(sim);
  auto h = compensation::ExactResponse::make(compensation::makeFilter(130.0), r->exact);
  double plain = 0, delayed = 0;
  for (Eigen::Index k = 1; k < r->t.size(); ++k) {
    plain = std::max(plain, std::abs(sim->load_pos[k] - h->evaluate(r->t[k]).pos));
    delayed = std::max(delayed, std::abs(sim->load_pos[k] - h->evaluate(r->t[k] - T / 2).pos));
  }
  EXPECT_LT(delayed, 0.02 * plain);
  EXPECT_NEAR(plain, 0.5 * T * 24.0, 0.1 * 0.5 * T * 24.0);
  // And the load ends on the target.
  EXPECT_NEAR(sim->load_pos[r->t.size() - 1], 6.28, 1e-6);
}

TEST(BeltSimulation, BadInput) {
  auto m = belt::makeBeltModel(belt::BeltParams{});
  Eigen::VectorXd u = Eigen::VectorXd::Zero(10);
  EXPECT_FALSE(simulateNumeric(*m, u, 0.0));
  EXPECT_FALSE(simulateNumeric(*m, u, -1.0));
  u[3] = std::nan("");
  auto r = simulateNumeric(*m, u, 1e-3);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("NaN"), std::string::npos);
  EXPECT_FALSE(simulateAnalytic(*m, u, 1e-3));
}

}  // namespace
}  // namespace flexteach::simulation
