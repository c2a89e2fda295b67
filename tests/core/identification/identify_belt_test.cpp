// identifyBelt on synthetic logs made by the project's simulator from a known parameter set
// (independent of the fit: the fit only ever sees the sampled positions), with and without
// seeded Gaussian noise and an integer time offset.

#include "flexteach/identification/identify_belt.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::identification {
namespace {

using belt::BeltParams;

BeltParams paperBelt() { return BeltParams{}; }  // the defaults are the paper's case

BeltParams softBelt() {  // resources/examples/soft-belt.json
  BeltParams p;
  p.K_L = 0.5;
  p.D_L = 2.0e-5;
  return p;
}

// The true axis: +30 % / −20 % from the starting values.
BeltParams perturbed(BeltParams p) {
  p.J_M *= 1.3;
  p.J_L *= 0.8;
  p.K_L *= 1.3;
  p.D_L *= 0.8;
  return p;
}

// The uncompensated trapezoid (u = r) of the paper's move, at T = 0.25 ms.
Eigen::VectorXd trapezoid(double settle = 0.3) {
  trajectory::MotionParams m;
  m.profile = trajectory::ProfileMode::kExact;
  m.settle_time = settle;
  auto r = trajectory::planTrajectory(m);
  EXPECT_TRUE(r.has_value());
  return r->pos;
}

struct LogOptions {
  bool motor = true, load = true;
  int offset_samples = 0;  // the log is late by this many samples
  double noise = 0.0;      // rad, σ of white noise on both channels
  unsigned seed = 1;
  int decimate = 1;  // log every n-th sample
};

IdentifyData makeLog(const BeltParams& truth, const Eigen::VectorXd& u, double T,
                     const LogOptions& o) {
  auto model = belt::makeBeltModel(truth);
  EXPECT_TRUE(model.has_value());
  auto r = simulation::simulateNumeric(*model, u, T);
  EXPECT_TRUE(r.has_value());
  std::mt19937 gen(o.seed);
  std::normal_distribution<double> noise(0.0, o.noise);
  const Eigen::Index n = u.size() / o.decimate;
  IdentifyData d;
  d.u = u;
  d.T = T;
  d.t.resize(n);
  Eigen::VectorXd mot(n), load(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index k = i * o.decimate - o.offset_samples;  // measured(t) = model(t − τ)
    d.t[i] = 1.5 + static_cast<double>(i * o.decimate) * T;    // the log's own clock
    mot[i] =
        (k >= 0 && k < u.size() ? r->motor_pos[k] : (k < 0 ? 0.0 : r->motor_pos[u.size() - 1]));
    load[i] = (k >= 0 && k < u.size() ? r->load_pos[k] : (k < 0 ? 0.0 : r->load_pos[u.size() - 1]));
    if (o.noise > 0) {
      mot[i] += noise(gen);
      load[i] += noise(gen);
    }
  }
  if (o.motor) d.motor = mot;
  if (o.load) d.load = load;
  return d;
}

std::string describe(const Result<IdentifyResult>& r) {
  if (!r) return r.error().message;
  std::string s;
  for (const auto& ip : r->identified) {
    s += std::string(beltParamName(ip.param)) + "=" + std::to_string(ip.value) + " ±" +
         std::to_string(ip.std_error) + (ip.at_bound ? " (at bound)" : "") + "; ";
  }
  s += "offset " + std::to_string(r->offset_s) + " cond " + std::to_string(r->condition_number);
  for (const auto& w : r->warnings) s += "; " + w.message;
  return s;
}

IdentifyParams startFrom(const BeltParams& p) {
  IdentifyParams ip;
  ip.initial = p;
  return ip;
}

void expectRecovered(const IdentifyResult& r, const BeltParams& truth, double rel) {
  for (const auto& ip : r.identified) {
    const double want = getParam(truth, ip.param);
    EXPECT_NEAR(ip.value, want, rel * want) << beltParamName(ip.param);
  }
}

TEST(IdentifyBelt, NoiseFreePaperBeltRecoversTruthWithOffset) {
  const Eigen::VectorXd u = trapezoid();
  const BeltParams truth = perturbed(paperBelt());
  const IdentifyData d = makeLog(truth, u, 2.5e-4, {.offset_samples = 3});
  auto r = identifyBelt(d, startFrom(paperBelt()));
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_TRUE(r->converged);
  expectRecovered(*r, truth, 1e-6);
  EXPECT_NEAR(r->offset_s, 3 * 2.5e-4, 1e-6 * 2.5e-4)
      << "initial " << r->offset_initial_s << " " << r->stop_reason << " it " << r->iterations;
  for (const auto& c : r->channels) EXPECT_LT(c.rms, 1e-9) << c.channel;
  // Fixed parameters untouched.
  EXPECT_EQ(r->params.Kp, paperBelt().Kp);
  EXPECT_EQ(r->params.Kv, paperBelt().Kv);
  EXPECT_EQ(r->names.size(), 5u);
  EXPECT_GT(r->condition_number, 1.0);
}

TEST(IdentifyBelt, NoiseFreeSoftBeltRecoversTruthLogLateAndEarly) {
  trajectory::MotionParams m;
  m.settle_time = 1.0;
  const Eigen::VectorXd u = trajectory::planTrajectory(m)->pos;
  const BeltParams truth = perturbed(softBelt());
  for (int off : {-2, 4}) {
    const IdentifyData d = makeLog(truth, u, 2.5e-4, {.offset_samples = off});
    auto r = identifyBelt(d, startFrom(softBelt()));
    ASSERT_TRUE(r.has_value()) << r.error().message;
    expectRecovered(*r, truth, 1e-6);
    EXPECT_NEAR(r->offset_s, off * 2.5e-4, 1e-6 * 2.5e-4);
  }
}

TEST(IdentifyBelt, NoisyLogTruthInside95PercentIntervals) {
  const Eigen::VectorXd u = trapezoid();
  const BeltParams truth = perturbed(paperBelt());
  int inside = 0, total = 0;
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const IdentifyData d =
        makeLog(truth, u, 2.5e-4, {.offset_samples = 2, .noise = 1e-5, .seed = seed});
    auto r = identifyBelt(d, startFrom(paperBelt()));
    ASSERT_TRUE(r.has_value()) << r.error().message;
    expectRecovered(*r, truth, 0.03);
    for (const auto& ip : r->identified) {
      const double want = getParam(truth, ip.param);
      EXPECT_GT(ip.std_error, 0.0);
      inside += (want >= ip.ci_low && want <= ip.ci_high) ? 1 : 0;
      worst = std::max(worst, std::abs(ip.value - want) / want);
      ++total;
    }
    // The residual reads the noise level.
    for (const auto& c : r->channels) EXPECT_NEAR(c.rms, 1e-5, 1e-6) << c.channel;
    EXPECT_NEAR(r->sigma, 1e-5, 1e-6);
  }
  // 95 % intervals: of 20 parameter estimates, expect ~19 inside; fewer than 17 would show
  // intervals too narrow (binomial P(X <= 16) < 2 %).
  EXPECT_GE(inside, 17) << inside << " of " << total;
  std::cout << "[ figures  ] " << inside << " of " << total
            << " true values inside the 95 % intervals; worst relative error " << worst << "\n";
}

// On the soft belt (38 Hz mode) either channel alone determines all four parameters.
TEST(IdentifyBelt, MotorOnlyAndLoadOnlySoftBelt) {
  const Eigen::VectorXd u = trapezoid(1.0);
  const BeltParams truth = perturbed(softBelt());
  for (bool motor : {true, false}) {
    const IdentifyData d = makeLog(
        truth, u, 2.5e-4, {.motor = motor, .load = !motor, .offset_samples = 1, .noise = 2e-5});
    auto r = identifyBelt(d, startFrom(softBelt()));
    ASSERT_TRUE(r.has_value()) << r.error().message;
    ASSERT_EQ(r->channels.size(), 1u) << describe(r);
    EXPECT_EQ(r->channels[0].channel, motor ? "motor" : "load");
    for (const auto& ip : r->identified) {
      const double want = getParam(truth, ip.param);
      EXPECT_NEAR(ip.value, want, 0.05 * want) << beltParamName(ip.param) << " motor=" << motor;
      EXPECT_LE(ip.ci_low, want) << beltParamName(ip.param);
      EXPECT_GE(ip.ci_high, want) << beltParamName(ip.param);
    }
  }
}

TEST(IdentifyBelt, DecimatedLogAndServoGainsFree) {
  const Eigen::VectorXd u = trapezoid();
  BeltParams truth = perturbed(paperBelt());
  truth.Kp *= 1.1;
  const IdentifyData d = makeLog(truth, u, 2.5e-4, {.decimate = 2});
  IdentifyParams ip = startFrom(paperBelt());
  ip.free = {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L, BeltParam::kD_L, BeltParam::kKp};
  auto r = identifyBelt(d, ip);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  expectRecovered(*r, truth, 1e-6);
  EXPECT_EQ(r->params.Kv, paperBelt().Kv);
}

TEST(IdentifyBelt, BoundsRespected) {
  const Eigen::VectorXd u = trapezoid();
  const BeltParams truth = perturbed(paperBelt());  // K_L = 66.69
  const IdentifyData d = makeLog(truth, u, 2.5e-4, {.noise = 1e-5});
  IdentifyParams ip = startFrom(paperBelt());
  ip.bounds = {{BeltParam::kK_L, ParamBounds{40.0, 60.0}}};
  auto r = identifyBelt(d, ip);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const auto& k = r->identified[2];
  ASSERT_EQ(k.param, BeltParam::kK_L);
  EXPECT_LE(k.value, 60.0);
  EXPECT_GE(k.value, 40.0);
  EXPECT_GT(k.value, 59.0);  // pressed against the upper bound
  EXPECT_TRUE(k.at_bound);
  bool warned = false;
  for (const auto& w : r->warnings) warned |= w.code == "parameter_at_bound";
  EXPECT_TRUE(warned);
  // A bound containing the optimum does not change the answer.
  auto free = identifyBelt(d, startFrom(paperBelt()));
  ASSERT_TRUE(free.has_value()) << free.error().message;
  ip.bounds = {{BeltParam::kK_L, ParamBounds{10.0, 100.0}}};
  auto r2 = identifyBelt(d, ip);
  ASSERT_TRUE(r2.has_value()) << r2.error().message;
  EXPECT_NEAR(r2->params.K_L, free->params.K_L, 1e-4 * truth.K_L);
  EXPECT_FALSE(r2->identified[2].at_bound);
}

TEST(IdentifyBelt, ScaleInvariantSetIsNotIdentifiable) {
  // J_M, J_L, K_L, D_L, Kv scaled together leave the dynamics unchanged (docs/design.md §4).
  const Eigen::VectorXd u = trapezoid();
  const IdentifyData d = makeLog(perturbed(paperBelt()), u, 2.5e-4, {.noise = 1e-5});
  IdentifyParams ip = startFrom(paperBelt());
  ip.free = {BeltParam::kJ_M, BeltParam::kJ_L, BeltParam::kK_L, BeltParam::kD_L, BeltParam::kKv};
  auto r = identifyBelt(d, ip);
  ASSERT_FALSE(r.has_value()) << describe(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(r.error().message.find("not identifiable"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("Kv"), std::string::npos) << r.error().message;
}

TEST(IdentifyBelt, StiffBeltMotorOnlyNamesTheUnidentifiableParameter) {
  BeltParams stiff = paperBelt();
  stiff.K_L = 5.13e6;  // the belt mode far above anything the servo excites
  const Eigen::VectorXd u = trapezoid();
  BeltParams truth = stiff;
  truth.J_M *= 1.2;
  const IdentifyData d = makeLog(truth, u, 2.5e-4, {.load = false, .noise = 1e-5});
  IdentifyParams ip = startFrom(stiff);
  ip.free = {BeltParam::kJ_M, BeltParam::kK_L};
  auto r = identifyBelt(d, ip);
  ASSERT_FALSE(r.has_value()) << describe(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(r.error().message.find("motor channel: K_L"), std::string::npos) << r.error().message;
}

TEST(IdentifyBelt, BadLogsGiveClearErrors) {
  const Eigen::VectorXd u = trapezoid();
  const IdentifyData good = makeLog(perturbed(paperBelt()), u, 2.5e-4, {});
  auto expectError = [&](IdentifyData d, const std::string& what) {
    auto r = identifyBelt(d, startFrom(paperBelt()));
    ASSERT_FALSE(r.has_value()) << what;
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().message;
  };
  {  // too short
    IdentifyData d = good;
    d.t = d.t.head(50).eval();
    d.motor = d.motor->head(50).eval();
    d.load = d.load->head(50).eval();
    expectError(d, "too short: 50 samples");
  }
  {  // not covering the move (half the move)
    IdentifyData d = good;
    const Eigen::Index n = 500;
    d.t = d.t.head(n).eval();
    d.motor = d.motor->head(n).eval();
    d.load = d.load->head(n).eval();
    expectError(d, "must cover the whole move");
  }
  {
    IdentifyData d = good;
    d.u.setConstant(0.5);
    expectError(d, "no excitation: the input u moves only 0 rad");
  }
  {
    IdentifyData d = good;
    (*d.load)[77] = std::nan("");
    expectError(d, "load[77] must be finite, got NaN");
  }
  {
    IdentifyData d = good;
    d.t[10] = d.t[9];
    expectError(d, "not strictly increasing at sample 10");
  }
  {
    IdentifyData d = good;
    d.t[10] += 0.3 * d.T;
    expectError(d, "not uniformly sampled at sample 10");
  }
  {
    IdentifyData d = good;
    d.motor.reset();
    d.load.reset();
    expectError(d, "no motor and no load channel");
  }
  {
    IdentifyData d = good;
    d.load->setConstant(0.0);
    expectError(d, "measured load position moves only 0 rad");
  }
}

TEST(IdentifyBelt, ParamsValidateAndNames) {
  IdentifyParams p;
  p.free = {BeltParam::kJ_M, BeltParam::kJ_M};
  EXPECT_FALSE(p.validate().has_value());
  p.free = defaultFreeParams();
  p.bounds = {{BeltParam::kK_L, ParamBounds{60.0, 70.0}}};  // initial 51.3 outside
  auto v = p.validate();
  ASSERT_FALSE(v.has_value());
  EXPECT_NE(v.error().message.find("outside its bounds"), std::string::npos);
  auto list = parseBeltParamList("J_M, k_l,Kv");
  ASSERT_TRUE(list.has_value());
  EXPECT_EQ(*list, (std::vector<BeltParam>{BeltParam::kJ_M, BeltParam::kK_L, BeltParam::kKv}));
  EXPECT_FALSE(parseBeltParamList("J_M,foo").has_value());
  EXPECT_FALSE(parseBeltParamList("").has_value());
}

TEST(IdentifyBelt, Cancel) {
  const Eigen::VectorXd u = trapezoid();
  const IdentifyData d = makeLog(perturbed(paperBelt()), u, 2.5e-4, {});
  std::atomic<bool> cancel{true};
  IdentifyParams ip = startFrom(paperBelt());
  ip.cancel = &cancel;
  auto r = identifyBelt(d, ip);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kCancelled);
}

}  // namespace
}  // namespace flexteach::identification
