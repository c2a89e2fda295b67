// designExcitation against an independent check of the limits on the returned signal.

#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/excitation/signals.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::excitation {
namespace {

belt::BeltModel paperModel() { return belt::makeBeltModel(belt::BeltParams{}).value(); }

TEST(DefaultBand, IsAFifthToThreeTimesTheResonanceBelowPointFourOverT) {
  const auto m = paperModel();
  auto b = defaultBand(m, 0.00025);
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_DOUBLE_EQ(b->f_low_hz, m.resonance_hz / 5.0);
  EXPECT_DOUBLE_EQ(b->f_high_hz, std::min(3.0 * m.resonance_hz, 1600.0));
  auto slow = defaultBand(m, 0.002);  // 0.4/T = 200 Hz caps the band
  ASSERT_TRUE(slow);
  EXPECT_DOUBLE_EQ(slow->f_high_hz, 200.0);
  auto too_slow = defaultBand(m, 0.1);
  ASSERT_FALSE(too_slow);
  EXPECT_NE(too_slow.error().message.find("excitation.T"), std::string::npos);
}

// Peaks of a signal recomputed here: held 0.1 s at the end, at rest at 0 before.
struct Peaks {
  double vel = 0, acc = 0, torque = 0;
};
Peaks peaksOf(const belt::BeltModel& m, const Eigen::VectorXd& e, double T) {
  const auto tail = static_cast<Eigen::Index>(std::ceil(0.1 / T));
  Eigen::VectorXd u(e.size() + tail);
  u << e, Eigen::VectorXd::Constant(tail, e[e.size() - 1]);
  const auto sim = simulation::simulateNumeric(m, u, T).value();
  Peaks p;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double u1 = k >= 1 ? u[k - 1] : 0.0, u2 = k >= 2 ? u[k - 2] : 0.0;
    p.vel = std::max({p.vel, std::abs(u[k] - u1) / T, std::abs(sim.motor_vel[k])});
    p.acc = std::max({p.acc, std::abs(u[k] - 2 * u1 + u2) / (T * T), std::abs(sim.motor_acc[k])});
    const double Kp = m.params.Kp, Kv = m.params.Kv;
    p.torque =
        std::max(p.torque, std::abs(Kp * Kv * (u[k] - sim.motor_pos[k]) - Kv * sim.motor_vel[k]));
  }
  return p;
}

DesignParams multisine() {
  DesignParams d;
  d.signal.kind = SignalKind::kMultisine;
  d.signal.period_samples = 4096;
  d.signal.periods = 2;
  d.signal.f_low_hz = 80.0;
  d.signal.f_high_hz = 1200.0;
  d.signal.fade_s = 0.05;
  d.signal.amplitude = 0.0;
  d.margin = 0.8;
  return d;
}

TEST(DesignExcitation, LargestAmplitudeMeetsTheBindingLimitWithTheMargin) {
  const auto m = paperModel();
  trajectory::MotorLimits lim;
  lim.velocity = 50.0;
  lim.acceleration = 1e6;
  lim.torque = 0.5;
  auto d = designExcitation(m, lim, multisine());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_GT(d->amplitude, 0.0);
  const Peaks p = peaksOf(m, d->signal.e, 0.00025);
  EXPECT_LE(p.vel, 0.8 * 50.0 * (1 + 1e-12));
  EXPECT_LE(p.acc, 0.8 * 1e6 * (1 + 1e-12));
  EXPECT_LE(p.torque, 0.8 * 0.5 * (1 + 1e-12));
  // The binding one is met with equality (largest amplitude).
  const double used = d->binding_limit == "motor_limits.velocity"       ? p.vel / 50.0
                      : d->binding_limit == "motor_limits.acceleration" ? p.acc / 1e6
                                                                        : p.torque / 0.5;
  ASSERT_FALSE(d->binding_limit.empty());
  EXPECT_NEAR(used, 0.8, 1e-9) << d->binding_limit;
  EXPECT_NEAR(d->peaks.motor_torque, p.torque, 1e-9 * p.torque);
  EXPECT_NEAR(d->signal.e.cwiseAbs().maxCoeff(), d->amplitude, 1e-12 * d->amplitude);
  EXPECT_TRUE(d->warnings.empty());
  // Spectrum of one period: equal line amplitudes A·(peak-normalised line amplitude).
  const auto& s = d->spectrum;
  ASSERT_EQ(s.f_hz.size(), 2049);
  EXPECT_NEAR(s.f_hz[1], 1.0 / (4096 * 0.00025), 1e-12);
  EXPECT_NEAR(s.amplitude[d->signal.lines.front()], s.amplitude[d->signal.lines.back()],
              1e-9 * s.amplitude[d->signal.lines.front()]);
}

TEST(DesignExcitation, KeepsASmallRequestAndReducesALargeOneWithAWarning) {
  const auto m = paperModel();
  trajectory::MotorLimits lim;
  lim.torque = 0.01;
  DesignParams p = multisine();
  p.signal.amplitude = 1e-6;
  auto small = designExcitation(m, lim, p);
  ASSERT_TRUE(small) << small.error().message;
  EXPECT_EQ(small->amplitude, 1e-6);
  EXPECT_TRUE(small->binding_limit.empty());
  p.signal.amplitude = 10.0;
  auto large = designExcitation(m, lim, p);
  ASSERT_TRUE(large);
  EXPECT_LT(large->amplitude, 10.0);
  EXPECT_EQ(large->binding_limit, "motor_limits.torque");
  ASSERT_EQ(large->warnings.size(), 1u);
  EXPECT_EQ(large->warnings[0].code, "excitation_amplitude_reduced");
}

TEST(DesignExcitation, ErrorsNameTheFieldOrTheLimit) {
  const auto m = paperModel();
  auto none = designExcitation(m, {}, multisine());
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(none.error().message.find("excitation.amplitude"), std::string::npos);
  trajectory::MotorLimits tiny;
  tiny.torque = 1e-16;
  auto infeasible = designExcitation(m, tiny, multisine());
  ASSERT_FALSE(infeasible);
  EXPECT_EQ(infeasible.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(infeasible.error().message.find("motor_limits.torque"), std::string::npos);
  trajectory::MotorLimits negative;
  negative.velocity = -1.0;
  auto bad = designExcitation(m, negative, multisine());
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("motor_limits.velocity"), std::string::npos);
  DesignParams p = multisine();
  p.margin = 1.5;
  auto margin = designExcitation(m, tiny, p);
  ASSERT_FALSE(margin);
  EXPECT_NE(margin.error().message.find("excitation.margin"), std::string::npos);
}

// A ramp x_k = a·k: commanded velocity a/T, acceleration a/T² at the start (and at the held
// end); the motor and load positions are the simulation's over x only.
TEST(SimulatePeaks, ARampHasItsAnalyticCommandedPeaksAndThePreviewCoversTheSignal) {
  const auto m = paperModel();
  const double T = 0.00025, a = 1e-4;
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(400, 0.0, 399 * a);
  auto s = simulatePeaks(m, x, T);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(s->peaks.command_velocity, a / T, 1e-9 * a / T);
  EXPECT_NEAR(s->peaks.command_acceleration, a / (T * T), 1e-9 * a / (T * T));
  ASSERT_EQ(s->motor_pos.size(), x.size());
  ASSERT_EQ(s->load_pos.size(), x.size());
  const auto sim = simulation::simulateNumeric(m, x, T).value();
  EXPECT_NEAR((s->motor_pos - sim.motor_pos).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  EXPECT_GT(s->peaks.motor_torque, 0.0);
}

}  // namespace
}  // namespace flexteach::excitation
