// runExcitation on the soft belt: every motor limit holds on an independent simulation of the
// taught data (at rest and on the move), the record round trip through the experiment log
// reproduces the signal, field-named errors; frfOfMeasurement on a noise-free simulated
// measurement against lti::discreteResponse of the ZOH model, and its alignment errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"
#include "flexteach/simulation/belt_simulation.hpp"
#include "flexteach/storage/experiment_log.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::pipeline {
namespace {

io::Project example() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "soft-belt-excitation.json") {
      auto p = io::parseProject(e.json);
      if (p) return *p;
    }
  }
  ADD_FAILURE() << "soft-belt-excitation.json is not embedded";
  return io::defaultProject();
}

// Peaks of u − start recomputed here: central-free backward differences of the command, and the
// simulated motor (numeric recursion) with the torque Kp Kv (u − θ_M) − Kv ω_M, 0.1 s held.
void expectWithinLimits(const io::Project& p, const ExcitationRun& run) {
  const auto model = belt::makeBeltModel(p.belt.drive).value();
  const double T = run.T, start = p.belt.excitation->start_position;
  const auto tail = static_cast<Eigen::Index>(std::ceil(0.1 / T));
  Eigen::VectorXd u(run.u.size() + tail);
  u.head(run.u.size()) = run.u.array() - start;
  u.tail(tail).setConstant(u[run.u.size() - 1]);
  const auto sim = simulation::simulateNumeric(model, u, T).value();
  const auto& lim = p.belt.motion.motor_limits;
  const auto& d = p.belt.drive;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double prev = k > 0 ? u[k - 1] : 0.0;
    EXPECT_LE(std::abs(u[k] - prev) / T, *lim.velocity) << k;
    EXPECT_LE(std::abs(sim.motor_vel[k]), *lim.velocity) << k;
    const double tau = d.Kp * d.Kv * (u[k] - sim.motor_pos[k]) - d.Kv * sim.motor_vel[k];
    ASSERT_LE(std::abs(tau), *lim.torque) << k;
  }
  EXPECT_LE(run.peaks.motor_torque, *lim.torque);
  EXPECT_LE(run.peaks.motor_velocity, *lim.velocity);
  EXPECT_LE(run.peaks.command_velocity, *lim.velocity);
}

TEST(ExcitationRun, ExampleUsesTheLimitsAndRespectsEveryOneInSimulation) {
  const io::Project p = example();
  auto run = runExcitation(p);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->section.kind, excitation::SignalKind::kMultisine);
  EXPECT_EQ(run->signal_samples, 4 * 8192);
  EXPECT_EQ(run->u.size(), 4 * 8192);
  EXPECT_FALSE(run->design.binding_limit.empty());
  EXPECT_GT(run->design.amplitude, 0.0);
  // The binding limit is used to the margin (0.9) by the design's own peaks.
  const double torque_use = run->peaks.motor_torque / *p.belt.motion.motor_limits.torque;
  const double vel_use = std::max(run->peaks.motor_velocity, run->peaks.command_velocity) /
                         *p.belt.motion.motor_limits.velocity;
  EXPECT_NEAR(std::max(torque_use, vel_use), 0.9, 1e-9);
  expectWithinLimits(p, *run);
}

TEST(ExcitationRun, OnTheMoveTheSumStaysWithinTheLimits) {
  io::Project p = example();
  p.belt.excitation->base = io::ExcitationBase::kMove;
  p.belt.excitation->start_position = 0.5;
  auto run = runExcitation(p);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_DOUBLE_EQ(run->base[0], 0.5);
  EXPECT_NEAR(run->base[run->base.size() - 1], 0.5 + p.belt.motion.distance, 1e-12);
  expectWithinLimits(p, *run);
  // The move lasts longer than the one discarded period (2.048 s)? 6.28 rad at 24 rad/s + 1 s.
  EXPECT_EQ(run->warnings.empty(), true) << run->warnings.front().message;
}

TEST(ExcitationRun, OptionsOverrideTheSection) {
  ExcitationOptions o;
  o.kind = excitation::SignalKind::kChirpLinear;
  o.band = excitation::Band{10.0, 100.0};
  o.duration_s = 1.5;
  o.amplitude = 1e-4;
  auto run = runExcitation(example(), o);
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->section.kind, excitation::SignalKind::kChirpLinear);
  EXPECT_EQ(run->section.f_low_hz, 10.0);
  EXPECT_EQ(run->signal_samples, 6001);
  EXPECT_DOUBLE_EQ(run->design.amplitude, 1e-4);
  EXPECT_FALSE(run->design.signal.periodic);
  ExcitationOptions periods;
  periods.duration_s = 5.0;  // multisine: ⌈5 / 2.048⌉ = 3 periods
  auto ms = runExcitation(example(), periods);
  ASSERT_TRUE(ms) << ms.error().message;
  EXPECT_EQ(ms->section.periods, 3);
}

TEST(ExcitationRun, ErrorsNameTheField) {
  ExcitationOptions nyquist;
  nyquist.band = excitation::Band{10.0, 2500.0};
  auto a = runExcitation(example(), nyquist);
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message.find("excitation.f_high_hz"), std::string::npos);
  EXPECT_NE(a.error().message.find("2000"), std::string::npos) << a.error().message;

  ExcitationOptions shortChirp;
  shortChirp.kind = excitation::SignalKind::kChirpLog;
  shortChirp.band = excitation::Band{2.0, 100.0};
  shortChirp.duration_s = 0.2;
  auto b = runExcitation(example(), shortChirp);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("excitation.duration_s"), std::string::npos)
      << b.error().message;

  io::Project tight = example();
  tight.belt.motion.motor_limits.torque = 1e-14;
  auto c = runExcitation(tight);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(c.error().message.find("motor_limits.torque"), std::string::npos) << c.error().message;

  io::Project used = example();
  used.belt.excitation->base = io::ExcitationBase::kMove;
  used.belt.motion.motor_limits.velocity = 20.0;  // the move alone reaches 24 rad/s
  auto d = runExcitation(used);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("motion.motor_limits.velocity"), std::string::npos)
      << d.error().message;

  io::Project arm = example();
  arm.kind = io::ProjectKind::kArm;
  EXPECT_FALSE(runExcitation(arm));
}

TEST(ExcitationRun, RecordRoundTripReproducesTheSignal) {
  const io::Project p = example();
  auto run = runExcitation(p);
  ASSERT_TRUE(run);
  const storage::RunRecord rec = excitationRunRecord(p, *run);
  EXPECT_EQ(rec.kind, "excitation");
  ASSERT_TRUE(rec.validate()) << rec.validate().error().message;
  const test::TempDir dir;
  auto log = storage::ExperimentLog::open(dir / "log.sqlite");
  ASSERT_TRUE(log) << log.error().message;
  auto id = log->addRun(rec);
  ASSERT_TRUE(id) << id.error().message;
  auto back = log->loadRun(*id, true);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->parameters, rec.parameters);
  EXPECT_EQ(back->parameters["period_samples"], 8192);
  EXPECT_EQ(back->parameters["discard_periods"], 1);
  ASSERT_EQ(back->series.size(), rec.series.size());
  for (std::size_t i = 0; i < rec.series.size(); ++i) {
    EXPECT_EQ(back->series[i].name, rec.series[i].name);
    EXPECT_EQ(back->series[i].values, rec.series[i].values);
    EXPECT_EQ(back->series[i].dt, rec.series[i].dt);
  }
  const auto& spec = rec.series.back();
  EXPECT_EQ(spec.name, "spectrum");
  EXPECT_DOUBLE_EQ(spec.dt, 1.0 / (8192 * 0.00025));  // Δf in Hz
  EXPECT_EQ(spec.values.size(), 4097u);
  // The stored project (with the effective section) designs the same signal bit for bit.
  auto stored = io::parseProject(*back->project_json);
  ASSERT_TRUE(stored) << stored.error().message;
  auto again = runExcitation(*stored);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->u, run->u);
  // Exporter input: u, with every series on its grid.
  auto data = excitationExportData(*run, io::exporting::SignalKind::kTaught);
  ASSERT_TRUE(data) << data.error().message;
  EXPECT_TRUE(data->validate());
  EXPECT_EQ(data->signal.values, run->u);
  EXPECT_EQ(data->meta.project_hash, io::projectHash(*stored));
}

// A measurement of the run's simulated motor and load, starting `late` samples after u.
storage::MeasurementRecord measure(const ExcitationRun& run, std::int64_t run_id, int late,
                                   double dt_scale = 1.0) {
  storage::MeasurementRecord m;
  m.run_id = run_id;
  m.source_name = "sim.csv";
  const Eigen::Index n = run.u.size() - late;
  std::vector<double> t(static_cast<std::size_t>(n)), mp(t.size()), lp(t.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    t[j] = static_cast<double>(j + late) * run.T;
    mp[j] = run.motor_pos[j + late];
    lp[j] = run.load_pos[j + late];
  }
  const double dt = run.T * dt_scale;
  m.series = {{"t", "s", dt, t[0], t},
              {"motor_pos", "rad", dt, t[0], mp},
              {"load_pos", "rad", dt, t[0], lp}};
  return m;
}

TEST(FrfMeasurement, NoiseFreeMeasurementGivesTheZohModel) {
  const io::Project p = example();
  auto run = runExcitation(p);
  ASSERT_TRUE(run);
  storage::RunRecord rec = excitationRunRecord(p, *run);
  rec.id = 7;
  // Late by 100 samples: the first whole period starts at 8192, so no period is discarded.
  auto frf = frfOfMeasurement(rec, measure(*run, 7, 100));
  ASSERT_TRUE(frf) << frf.error().message;
  EXPECT_EQ(frf->method, FrfMethod::kPeriodic);
  EXPECT_EQ(frf->first_sample, 8192);
  EXPECT_EQ(frf->discard_periods, 0);
  EXPECT_EQ(frf->frf.averages, 3);
  ASSERT_EQ(frf->channels.size(), 3u);
  const auto model = belt::makeBeltModel(p.belt.drive).value();
  const auto zoh = lti::discretize(model.physical, run->T, lti::Hold::kZoh).value();
  ASSERT_EQ(static_cast<std::size_t>(frf->frf.f_hz.size()), run->design.signal.lines.size());
  double worst = 0.0;
  for (Eigen::Index k = 0; k < frf->frf.f_hz.size(); ++k) {
    const auto g = lti::discreteResponse(zoh, 2 * std::numbers::pi * frf->frf.f_hz[k]).value();
    const std::complex<double> want[3] = {g[0], g[2], g[2] / g[0]};
    for (int c = 0; c < 3; ++c) {
      const auto& H = c < 2 ? frf->frf.channels[c].H : frf->frf.ratio->H;
      worst = std::max(worst, std::abs(H[k] - want[c]) / std::abs(want[c]));
    }
  }
  EXPECT_LT(worst, 1e-6);
  // Welch on request, with the period as segment.
  FrfMeasurementParams w;
  w.method = FrfMethod::kWelch;
  auto welch = frfOfMeasurement(rec, measure(*run, 7, 0), w);
  ASSERT_TRUE(welch) << welch.error().message;
  EXPECT_EQ(welch->segment_samples, 8192);
}

TEST(FrfMeasurement, AlignmentErrorsNameTheValues) {
  const io::Project p = example();
  auto run = runExcitation(p);
  ASSERT_TRUE(run);
  storage::RunRecord rec = excitationRunRecord(p, *run);
  rec.id = 3;
  auto dt = frfOfMeasurement(rec, measure(*run, 3, 0, 2.0));
  ASSERT_FALSE(dt);
  EXPECT_NE(dt.error().message.find("0.0005"), std::string::npos) << dt.error().message;
  EXPECT_NE(dt.error().message.find("0.00025"), std::string::npos) << dt.error().message;
  auto m = measure(*run, 3, 0);
  for (auto& s : m.series) s.t0 = 0.4 * run->T;
  auto t0 = frfOfMeasurement(rec, m);
  ASSERT_FALSE(t0);
  EXPECT_NE(t0.error().message.find("whole number of samples"), std::string::npos);
  auto other = frfOfMeasurement(rec, measure(*run, 4, 0));
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().message.find("belongs to run 4"), std::string::npos);
  // Too late for the discarded period plus one: 3 periods present, the run discards 1, asked 3.
  FrfMeasurementParams d;
  d.discard_periods = 4;
  auto few = frfOfMeasurement(rec, measure(*run, 3, 0), d);
  ASSERT_FALSE(few);
  EXPECT_NE(few.error().message.find("frf."), std::string::npos) << few.error().message;
  storage::RunRecord belt = rec;
  belt.kind = "belt";
  EXPECT_FALSE(frfOfMeasurement(belt, measure(*run, 3, 0)));
}

}  // namespace
}  // namespace flexteach::pipeline
