#include "flexteach/trajectory/synchronise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flexteach/trajectory/planner.hpp"

namespace flexteach::trajectory {
namespace {

// Closed-form minimum time of a rest-to-rest trapezoid/triangle (docs/design.md §3), independent of
// the planner.
double trapezoidTime(double D, double v, double a) {
  D = std::abs(D);
  if (D == 0) return 0;
  return D >= v * v / a ? D / v + v / a : 2.0 * std::sqrt(D / a);
}

SyncAxis limits(double D, double v, double a, std::optional<double> j = std::nullopt) {
  SyncAxis s;
  s.distance = D;
  s.v_max = v;
  s.a_max = a;
  s.j_max = j;
  return s;
}

MotionParams motion(const SyncAxis& a, double v, double T, ProfileMode mode) {
  MotionParams m;
  m.distance = a.distance;
  m.v_max = v;
  m.a_max = a.a_max;
  m.j_max = a.j_max;
  m.T = T;
  m.profile = mode;
  m.settle_time = 0.01;
  return m;
}

TEST(Synchronise, StretchedTrapezoidMatchesTheQuadraticsRootForRandomCases) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(0.05, 20.0), vel(1.0, 60.0), acc(50.0, 8000.0),
      stretch(1.0, 6.0);
  for (int i = 0; i < 500; ++i) {
    const double D = dist(rng), v = vel(rng), a = acc(rng);
    const double t_min = trapezoidTime(D, v, a);
    const double T = t_min * stretch(rng);
    auto s = stretchedTrapezoidVelocity(D, v, a, T);
    ASSERT_TRUE(s) << s.error().message;
    // The textbook root of v² − aTv + aD = 0 (the smaller one: v² <= aD).
    const double expected = 0.5 * (a * T - std::sqrt(a * a * T * T - 4 * a * D));
    EXPECT_NEAR(*s, expected, 1e-9 * expected) << i;
    EXPECT_LE(*s, v * (1 + 1e-15));
    EXPECT_NEAR(trapezoidTime(D, *s, a), T, 1e-12 * T) << i;
  }
}

TEST(Synchronise, ADurationShorterThanTheMinimumIsInfeasible) {
  auto s = stretchedTrapezoidVelocity(1.0, 10.0, 100.0, 0.1);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, ErrorCode::kInfeasible);
}

TEST(Synchronise, ExactModeAxesFinishTogetherWithinTheirLimits) {
  SyncParams p;
  p.T = 0.00025;
  p.axes = {limits(6.28, 24.0, 4314.0), limits(-2.0, 40.0, 3000.0), limits(12.0, 30.0, 1000.0),
            limits(1.5, 20.0, 2000.0, 4e5), limits(0.0, 10.0, 100.0)};
  auto r = synchronise(p);
  ASSERT_TRUE(r) << r.error().message;
  double t_move = 0;
  std::size_t slowest = 0;
  for (std::size_t i = 0; i < p.axes.size(); ++i) {
    const auto& a = p.axes[i];
    const double t =
        a.j_max ? r->axes[i].min_duration : trapezoidTime(a.distance, a.v_max, a.a_max);
    if (t > t_move) {
      t_move = t;
      slowest = i;
    }
  }
  EXPECT_EQ(r->slowest_axis, slowest);
  EXPECT_NEAR(r->move_time, t_move, 1e-12 * t_move);
  EXPECT_TRUE(r->axes[slowest].slowest);
  EXPECT_EQ(r->axes[slowest].v_max, p.axes[slowest].v_max);  // the slowest axis is unchanged
  EXPECT_EQ(r->axes[slowest].stretch_factor, 1.0);
  for (std::size_t i = 0; i < p.axes.size(); ++i) {
    SCOPED_TRACE(i);
    const auto& a = p.axes[i];
    const auto& s = r->axes[i];
    EXPECT_LE(s.v_max, a.v_max);
    EXPECT_EQ(s.a_max, a.a_max);
    if (a.distance == 0) {
      EXPECT_EQ(s.duration, 0.0);
      continue;
    }
    EXPECT_NEAR(s.stretch_factor, r->move_time / s.min_duration, 1e-15 * s.stretch_factor);
    auto tr = planTrajectory(motion(a, s.v_max, p.T, ProfileMode::kExact));
    ASSERT_TRUE(tr) << tr.error().message;
    EXPECT_NEAR(tr->move_time, r->move_time, 1e-12 * r->move_time);
    // Starts at 0 and reaches the target exactly at the move time, not before.
    EXPECT_EQ(tr->exact.evaluate(0.0).pos, 0.0);
    EXPECT_EQ(tr->exact.evaluate(tr->move_time).pos, a.distance);
    EXPECT_NE(tr->exact.evaluate(r->move_time - 1e-6).pos, a.distance);
    EXPECT_LE(tr->peak_velocity, a.v_max * (1 + 1e-12));
    EXPECT_LE(tr->peak_acceleration, a.a_max * (1 + 1e-12));
    if (a.j_max) {
      EXPECT_LE(tr->peak_jerk, *a.j_max * (1 + 1e-12));
    }
  }
}

TEST(Synchronise, RandomSCurvesAreStretchedToTheCommonTime) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> dist(0.1, 10.0), vel(2.0, 50.0), acc(100.0, 5000.0),
      jerk(1e4, 1e6);
  for (int i = 0; i < 40; ++i) {
    SyncParams p;
    p.axes = {limits(dist(rng), vel(rng), acc(rng), jerk(rng)),
              limits(-dist(rng), vel(rng), acc(rng), jerk(rng)),
              limits(dist(rng), vel(rng), acc(rng))};
    auto r = synchronise(p);
    ASSERT_TRUE(r) << r.error().message;
    for (std::size_t k = 0; k < p.axes.size(); ++k) {
      EXPECT_NEAR(r->axes[k].duration, r->move_time, 1e-10 * r->move_time) << i << " " << k;
      auto tr = planTrajectory(motion(p.axes[k], r->axes[k].v_max, p.T, ProfileMode::kExact));
      ASSERT_TRUE(tr);
      EXPECT_LE(tr->peak_velocity, p.axes[k].v_max * (1 + 1e-12));
      EXPECT_LE(tr->peak_acceleration, p.axes[k].a_max * (1 + 1e-12));
      if (p.axes[k].j_max) {
        EXPECT_LE(tr->peak_jerk, *p.axes[k].j_max * (1 + 1e-12));
      }
    }
  }
}

TEST(Synchronise, GridModeFinishesAtOrUpToTwoPeriodsBeforeTheCommonTime) {
  SyncParams p;
  p.T = 0.001;
  p.mode = ProfileMode::kGrid;
  p.axes = {limits(6.28, 24.0, 4314.0), limits(2.0, 40.0, 3000.0), limits(1.0, 30.0, 800.0, 5e4)};
  auto r = synchronise(p);
  ASSERT_TRUE(r) << r.error().message;
  // Grid durations are whole periods.
  EXPECT_NEAR(r->move_time / p.T, std::round(r->move_time / p.T), 1e-9);
  for (std::size_t k = 0; k < p.axes.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_LE(r->axes[k].duration, r->move_time + 1e-12);
    EXPECT_GE(r->axes[k].duration, r->move_time - 2 * p.T - 1e-12);
    auto tr = planTrajectory(motion(p.axes[k], r->axes[k].v_max, p.T, ProfileMode::kGrid));
    ASSERT_TRUE(tr);
    EXPECT_EQ(tr->pos[static_cast<Eigen::Index>(tr->motion_samples)], p.axes[k].distance);
    EXPECT_LE(tr->peak_velocity, p.axes[k].v_max * (1 + 1e-12));
    EXPECT_LE(tr->peak_acceleration, p.axes[k].a_max * (1 + 1e-12));
  }
}

TEST(Synchronise, AFixedDurationAxisCanSetTheTimeOrBeStretched) {
  SyncParams p;
  SyncAxis bang;
  bang.kind = SyncAxisKind::kFixedDuration;
  bang.min_duration = 1.0;
  p.axes = {limits(6.28, 24.0, 4314.0), bang};
  auto r = synchronise(p);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->slowest_axis, 1u);
  EXPECT_EQ(r->move_time, 1.0);
  EXPECT_NEAR(r->axes[0].duration, 1.0, 1e-12);
  p.axes[1].min_duration = 0.1;
  r = synchronise(p);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->slowest_axis, 0u);
  EXPECT_EQ(r->axes[1].duration, r->move_time);
  EXPECT_NEAR(r->axes[1].stretch_factor, r->move_time / 0.1, 1e-12);
}

TEST(Synchronise, BadInputNamesTheField) {
  SyncParams p;
  p.axes = {limits(1.0, 1.0, 1.0), limits(1.0, 0.0, 1.0)};
  auto r = synchronise(p);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("axes[1].v_max"), std::string::npos) << r.error().message;
  p.axes = {limits(0.0, 1.0, 1.0)};
  r = synchronise(p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("distance 0"), std::string::npos);
  p.axes.clear();
  EXPECT_FALSE(synchronise(p));
}

}  // namespace
}  // namespace flexteach::trajectory
