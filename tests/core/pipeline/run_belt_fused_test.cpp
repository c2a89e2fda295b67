// runBelt computes its series and metrics in fused passes (issue 8, run_belt.cpp): checks that
// the full run equals what the separate building blocks give (simulateNumeric,
// simulateAnalytic, the exact closed forms, residualEnvelope: the way runBelt computed them
// before), and that the skip options (BeltRunOptions::uncompensated, analytic_check) change
// nothing else.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline {
namespace {

struct Case {
  std::string name;
  io::Project project;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"paper", io::defaultProject()});
  {
    io::Project p = io::defaultProject();
    p.belt.compensation.target = compensation::Target::kMotor;  // F has R's poles too
    out.push_back({"motor target", p});
  }
  {
    io::Project p = io::defaultProject();
    p.belt.compensation.method = compensation::Method::kNone;
    out.push_back({"none", p});
  }
  {
    io::Project p = io::defaultProject();
    p.belt.compensation.method = compensation::Method::kZoh;
    out.push_back({"zoh", p});
  }
  {
    io::Project p = io::defaultProject();
    p.belt.motion.j_max = 2.0e6;  // S-curve: the closed forms sample by evaluate()
    out.push_back({"s-curve", p});
  }
  {
    io::Project p = io::defaultProject();
    p.belt.drive.D_L = 3.0 * p.belt.drive.D_L;
    p.belt.motion.T = 1e-4;
    out.push_back({"damped, T = 0.1 ms", p});
  }
  return out;
}

double maxAbs(const Eigen::VectorXd& x) { return x.cwiseAbs().maxCoeff(); }
double maxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

void expectSame(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    if (a[k] != b[k]) {
      ADD_FAILURE() << what << " differs at sample " << k << ": " << a[k] << " vs " << b[k];
      return;
    }
  }
}

// The series of a numeric run and the torque and load error, formed as runBelt formed them
// before the fused passes (makeSeries).
void expectSeriesOf(const BeltSeries& s, const simulation::BeltResponse& y,
                    const belt::BeltParams& p, double D) {
  expectSame(s.motor_pos, y.motor_pos, "motor_pos");
  expectSame(s.motor_vel, y.motor_vel, "motor_vel");
  expectSame(s.motor_acc, y.motor_acc, "motor_acc");
  expectSame(s.load_pos, y.load_pos, "load_pos");
  expectSame(s.load_vel, y.load_vel, "load_vel");
  expectSame(s.load_acc, y.load_acc, "load_acc");
  const Eigen::VectorXd torque =
      p.Kp * p.Kv * ((s.u - y.load_pos) - y.stretch) - p.Kv * y.motor_vel;
  expectSame(s.motor_torque, torque, "motor_torque");
  const Eigen::VectorXd error = y.load_pos.array() - D;
  expectSame(s.load_error, error, "load_error");
}

TEST(RunBeltFused, FullRunEqualsTheBuildingBlocks) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    auto run = runBelt(c.project);
    ASSERT_TRUE(run) << run.error().message;
    const trajectory::Trajectory& r = run->objective;
    const belt::BeltModel& model = run->model;
    const belt::BeltParams& p = run->project.drive;
    const auto& cp = run->project.compensation;
    const analysis::BeltMetrics& m = run->metrics;
    const double T = r.T;
    const double D = r.exact.finalPosition();
    const Eigen::Index n = r.t.size();
    const auto n_motion = static_cast<Eigen::Index>(std::min<std::size_t>(r.motion_samples, n - 1));
    const BeltSeries& s = run->compensated;

    // The closed forms: H·r and the exact u sample by sample as exactResponseSamples and
    // exactTaughtData give them, and within 1e-12 of their maxima of evaluate().
    auto hr = compensation::exactResponseSamples(compensation::makeFilter(cp.gamma), r);
    ASSERT_TRUE(hr);
    expectSame(run->load_ideal, *hr, "load_ideal");
    auto h = compensation::ExactResponse::make(compensation::makeFilter(cp.gamma), r.exact);
    ASSERT_TRUE(h);
    double worst_h = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      worst_h = std::max(
          worst_h, std::abs(run->load_ideal[k] - h->evaluate(static_cast<double>(k) * T).pos));
    }
    EXPECT_LE(worst_h, 1e-12 * maxAbs(run->load_ideal));
    const compensation::Compensator f = compensation::makeCompensator(model, cp.gamma, cp.target);
    if (cp.method == compensation::Method::kExact) {
      auto exact = compensation::exactTaughtData(f, r);
      ASSERT_TRUE(exact);
      expectSame(s.u, exact->u, "u");
      EXPECT_EQ(m.taught_max_abs_velocity, maxAbs(exact->u_vel));
      EXPECT_EQ(m.taught_max_abs_acceleration, maxAbs(exact->u_acc));
      auto fr = compensation::ExactResponse::make(f, r.exact);
      ASSERT_TRUE(fr);
      double wu = 0.0, wv = 0.0, wa = 0.0, pv = 0.0, pa = 0.0;
      for (Eigen::Index k = 0; k < n; ++k) {
        const trajectory::State y = fr->evaluate(static_cast<double>(k) * T);
        wu = std::max(wu, std::abs(s.u[k] - y.pos));
        wv = std::max(wv, std::abs(exact->u_vel[k] - y.vel));
        wa = std::max(wa, std::abs(exact->u_acc[k] - y.acc));
        pv = std::max(pv, std::abs(y.vel));
        pa = std::max(pa, std::abs(y.acc));
      }
      EXPECT_LE(wu, 1e-12 * maxAbs(s.u));
      EXPECT_LE(wv, 1e-12 * pv);
      EXPECT_LE(wa, 1e-12 * pa);
      EXPECT_NEAR(m.taught_max_abs_velocity, pv, 1e-12 * pv);
      EXPECT_NEAR(m.taught_max_abs_acceleration, pa, 1e-12 * pa);
    }

    // The numeric runs, bit for bit.
    auto y = simulation::simulateNumeric(model, s.u, T);
    ASSERT_TRUE(y);
    expectSeriesOf(s, *y, p, D);
    auto plain = simulation::simulateNumeric(model, r.pos, T);
    ASSERT_TRUE(plain);
    expectSame(run->uncompensated.u, r.pos, "uncompensated u");
    expectSeriesOf(run->uncompensated, *plain, p, D);

    // The metrics as the separate passes gave them.
    EXPECT_EQ(m.taught_min, s.u.minCoeff());
    EXPECT_EQ(m.taught_max, s.u.maxCoeff());
    EXPECT_EQ(m.motor_max_velocity, maxAbs(y->motor_vel));
    EXPECT_EQ(m.motor_max_abs_acceleration, maxAbs(y->motor_acc));
    EXPECT_EQ(m.motor_max_abs_torque, maxAbs(s.motor_torque));
    EXPECT_EQ(m.load_max_tracking_error_vs_r, maxAbsDiff(y->load_pos, r.pos));
    EXPECT_EQ(m.load_max_tracking_error_vs_Hr, maxAbsDiff(y->load_pos, *hr));
    EXPECT_EQ(m.load_error_at_end_of_motion, y->load_pos[n_motion] - D);
    EXPECT_EQ(m.load_final_error, y->load_pos[n - 1] - D);
    auto a = simulation::simulateAnalytic(model, s.u, T);
    ASSERT_TRUE(a);
    EXPECT_EQ(m.numerical_vs_analytical_position, std::max(maxAbsDiff(y->load_pos, a->load_pos),
                                                           maxAbsDiff(y->motor_pos, a->motor_pos)));
    EXPECT_EQ(m.numerical_vs_analytical_velocity, std::max(maxAbsDiff(y->load_vel, a->load_vel),
                                                           maxAbsDiff(y->motor_vel, a->motor_vel)));
    const Eigen::Index hold = analysis::holdIndex(s.u, D);
    EXPECT_EQ(m.t_hold, r.t[hold]);
    EXPECT_EQ(m.residual_vibration_compensated,
              analysis::residualEnvelope(model, y->stateRelativeTo(hold, s.u[n - 1])));
    EXPECT_EQ(m.residual_vibration_uncompensated,
              analysis::residualEnvelope(model, plain->stateRelativeTo(n_motion, D)));
    const auto spikes =
        analysis::findSpikes(r.t, y->stretch_rate, r.switches(), cp.spike_window_gamma / cp.gamma);
    ASSERT_EQ(m.spikes.size(), spikes.size());
    for (std::size_t i = 0; i < spikes.size(); ++i) {
      EXPECT_EQ(m.spikes[i].peak, spikes[i].peak);
      EXPECT_EQ(m.spikes[i].t_peak, spikes[i].t_peak);
      EXPECT_EQ(m.spikes[i].peak_to_peak, spikes[i].peak_to_peak);
    }
  }
}

void expectSameMetrics(const analysis::BeltMetrics& a, const analysis::BeltMetrics& b) {
  EXPECT_EQ(a.move_time, b.move_time);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.taught_min, b.taught_min);
  EXPECT_EQ(a.taught_max, b.taught_max);
  EXPECT_EQ(a.taught_max_abs_velocity, b.taught_max_abs_velocity);
  EXPECT_EQ(a.taught_max_abs_acceleration, b.taught_max_abs_acceleration);
  EXPECT_EQ(a.motor_max_velocity, b.motor_max_velocity);
  EXPECT_EQ(a.motor_max_abs_acceleration, b.motor_max_abs_acceleration);
  EXPECT_EQ(a.motor_max_abs_torque, b.motor_max_abs_torque);
  EXPECT_EQ(a.load_error_at_end_of_motion, b.load_error_at_end_of_motion);
  EXPECT_EQ(a.load_final_error, b.load_final_error);
  EXPECT_EQ(a.load_max_tracking_error_vs_r, b.load_max_tracking_error_vs_r);
  EXPECT_EQ(a.load_max_tracking_error_vs_Hr, b.load_max_tracking_error_vs_Hr);
  ASSERT_EQ(a.spikes.size(), b.spikes.size());
  for (std::size_t i = 0; i < a.spikes.size(); ++i) {
    EXPECT_EQ(a.spikes[i].peak, b.spikes[i].peak);
    EXPECT_EQ(a.spikes[i].t_peak, b.spikes[i].t_peak);
    EXPECT_EQ(a.spikes[i].min, b.spikes[i].min);
    EXPECT_EQ(a.spikes[i].max, b.spikes[i].max);
    EXPECT_EQ(a.spikes[i].predicted_peak, b.spikes[i].predicted_peak);
  }
  EXPECT_EQ(a.residual_vibration_compensated, b.residual_vibration_compensated);
  EXPECT_EQ(a.t_hold, b.t_hold);
  ASSERT_EQ(a.settling.size(), b.settling.size());
  for (std::size_t i = 0; i < a.settling.size(); ++i) {
    EXPECT_EQ(a.settling[i].time, b.settling[i].time);
  }
  EXPECT_EQ(a.compensation_vs_exact, b.compensation_vs_exact);
}

TEST(RunBeltFused, SkipOptionsChangeNothingElse) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    auto full = runBelt(c.project);
    ASSERT_TRUE(full) << full.error().message;
    for (int mask = 0; mask < 3; ++mask) {
      BeltRunOptions o;
      o.uncompensated = (mask & 1) != 0;
      o.analytic_check = (mask & 2) != 0;
      SCOPED_TRACE("uncompensated " + std::to_string(o.uncompensated) + ", analytic " +
                   std::to_string(o.analytic_check));
      auto lean = runBelt(c.project, o);
      ASSERT_TRUE(lean) << lean.error().message;
      expectSameMetrics(lean->metrics, full->metrics);
      expectSame(lean->compensated.u, full->compensated.u, "u");
      expectSame(lean->compensated.load_pos, full->compensated.load_pos, "load_pos");
      expectSame(lean->compensated.motor_torque, full->compensated.motor_torque, "torque");
      expectSame(lean->load_ideal, full->load_ideal, "load_ideal");
      EXPECT_EQ(lean->warnings.size(), full->warnings.size());
      if (o.uncompensated) {
        EXPECT_EQ(lean->metrics.residual_vibration_uncompensated,
                  full->metrics.residual_vibration_uncompensated);
        expectSame(lean->uncompensated.load_pos, full->uncompensated.load_pos, "uncomp load");
      } else {
        EXPECT_TRUE(std::isnan(lean->metrics.residual_vibration_uncompensated));
        EXPECT_EQ(lean->uncompensated.load_pos.size(), 0);
      }
      if (o.analytic_check) {
        EXPECT_EQ(lean->metrics.numerical_vs_analytical_position,
                  full->metrics.numerical_vs_analytical_position);
        EXPECT_EQ(lean->metrics.numerical_vs_analytical_velocity,
                  full->metrics.numerical_vs_analytical_velocity);
      } else {
        EXPECT_TRUE(std::isnan(lean->metrics.numerical_vs_analytical_position));
        EXPECT_TRUE(std::isnan(lean->metrics.numerical_vs_analytical_velocity));
      }
    }
  }
}

// The steppers that runBelt fuses give simulateNumeric's and simulateAnalytic's values.
TEST(RunBeltFused, SteppersMatchTheSimulations) {
  const io::Project p = io::defaultProject();
  auto r = trajectory::planTrajectory(p.belt.motion);
  ASSERT_TRUE(r);
  auto model = belt::makeBeltModel(p.belt.drive);
  ASSERT_TRUE(model);
  const Eigen::VectorXd& u = r->pos;
  auto num = simulation::simulateNumeric(*model, u, r->T);
  auto ana = simulation::simulateAnalytic(*model, u, r->T);
  ASSERT_TRUE(num && ana);
  auto step = simulation::AnalyticStepper::make(*model, r->T);
  ASSERT_TRUE(step);
  ASSERT_TRUE(step->has_value());
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    double y[2][2];
    (*step)->step(u[k], y);
    ASSERT_EQ(y[0][0], ana->motor_pos[k]) << k;
    ASSERT_EQ(y[0][1], ana->motor_vel[k]) << k;
    ASSERT_EQ(y[1][0], ana->load_pos[k]) << k;
    ASSERT_EQ(y[1][1], ana->load_vel[k]) << k;
  }
  const auto proj = analysis::ResidualProjector::make(*model);
  const Eigen::Vector4d x = num->stateRelativeTo(100, 1.0);
  EXPECT_EQ(proj.envelope(x), analysis::residualEnvelope(*model, x));
}

}  // namespace
}  // namespace flexteach::pipeline
