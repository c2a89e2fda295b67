#include "flexteach/belt/servo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/belt/belt_params.hpp"

namespace flexteach::belt {
namespace {

TEST(Servo, TorqueAtAHandComputedState) {
  BeltParams p;
  p.Kp = 20.0;
  p.Kv = 0.5;
  // θ_M = θ_L + stretch = 1.0 + 0.25 = 1.25, u = 2, θ̇_M = 3:
  // τ = Kp·Kv·(u − θ_M) − Kv·θ̇_M = 10·0.75 − 0.5·3 = 6.
  EXPECT_DOUBLE_EQ(servoTorque(servoGains(p), 2.0, 1.0, 0.25, 3.0), 6.0);
  // At rest on the command: no torque.
  EXPECT_DOUBLE_EQ(servoTorque(servoGains(p), 1.25, 1.0, 0.25, 0.0), 0.0);
}

TEST(Servo, TorqueKeepsTheStretchAgainstALargeAngle) {
  BeltParams p;
  p.Kp = 1.0;
  p.Kv = 1.0;
  // θ_L = 1e8 rad, stretch 1e-9 rad, u = θ_L: θ_M = θ_L + 1e-9 would round to θ_L, the torque
  // −Kp·Kv·stretch must not.
  EXPECT_DOUBLE_EQ(servoTorque(servoGains(p), 1e8, 1e8, 1e-9, 0.0), -1e-9);
}

TEST(Servo, StateRelativeToRest) {
  const Eigen::Vector4d x = stateRelativeTo(3.0, 0.5, 2.0, 1.5, 1.0);
  // [θ_M − 1, θ̇_M, θ_L − 1, θ̇_L] with θ_M = 3.5.
  EXPECT_DOUBLE_EQ(x[0], 2.5);
  EXPECT_DOUBLE_EQ(x[1], 2.0);
  EXPECT_DOUBLE_EQ(x[2], 2.0);
  EXPECT_DOUBLE_EQ(x[3], 1.5);
}

// The paper's drive: Ω² = 51.3 · (1/1.5e-5 + 1/2e-5) = 51.3 · 116666.6… = 5.985e6 rad²/s².
TEST(FreeBeltFrequency, IsTheTwoInertiaModeWithoutTheServo) {
  const BeltParams p;
  EXPECT_NEAR(freeBeltFrequency(p), std::sqrt(5.985e6), 1e-9 * std::sqrt(5.985e6));
  BeltParams stiff = p;
  stiff.K_L *= 4.0;  // Ω ∝ √K_L
  EXPECT_NEAR(freeBeltFrequency(stiff), 2.0 * freeBeltFrequency(p), 1e-12 * freeBeltFrequency(p));
}

}  // namespace
}  // namespace flexteach::belt
