#include "flexteach/trajectory/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace flexteach::trajectory {
namespace {

MotionParams single(double D, double v, double a, double T, ProfileMode mode, double settle = 0.0) {
  MotionParams p;
  p.distance = D;
  p.v_max = v;
  p.a_max = a;
  p.T = T;
  p.profile = mode;
  p.settle_time = settle;
  return p;
}

// Closed-form minimum time of a rest-to-rest move (docs/design.md §3).
double optimalTime(double D, double v, double a) {
  D = std::abs(D);
  if (D == 0) return 0;
  return D >= v * v / a ? D / v + v / a : 2.0 * std::sqrt(D / a);
}

TEST(Planner, PaperMoveIsTrapezoid) {
  auto tr = planTrajectory(single(6.28, 24.0, 4314.0, 0.00025, ProfileMode::kExact, 0.3));
  ASSERT_TRUE(tr) << tr.error().message;
  EXPECT_EQ(tr->kind, ProfileKind::kTrapezoid);
  const double t_a = 24.0 / 4314.0;
  EXPECT_NEAR(tr->move_time, 6.28 / 24.0 + t_a, 1e-15);
  EXPECT_EQ(tr->motion_samples, static_cast<std::size_t>(std::ceil(tr->move_time / 0.00025)));
  EXPECT_EQ(tr->size(), tr->motion_samples + 1200 + 1);
  EXPECT_DOUBLE_EQ(tr->peak_velocity, 24.0);
  EXPECT_DOUBLE_EQ(tr->peak_acceleration, 4314.0);
  const auto sw = tr->switches();
  ASSERT_EQ(sw.size(), 4u);
  EXPECT_DOUBLE_EQ(sw[0].t, 0.0);
  EXPECT_DOUBLE_EQ(sw[0].delta_a, 4314.0);
  EXPECT_NEAR(sw[1].t, t_a, 1e-16);
  EXPECT_DOUBLE_EQ(sw[1].delta_a, -4314.0);
  EXPECT_DOUBLE_EQ(sw[2].delta_a, -4314.0);
  EXPECT_NEAR(sw[3].t, tr->move_time, 1e-15);
  EXPECT_DOUBLE_EQ(sw[3].delta_a, 4314.0);
  EXPECT_EQ(tr->pos[tr->size() - 1], 6.28);
  EXPECT_EQ(tr->pos[0], 0.0);
}

TEST(Planner, TriangleTrapezoidBoundary) {
  const double v = 2.0, a = 8.0;
  const double boundary = v * v / a;  // 0.5
  auto tri = planMove(boundary * (1 - 1e-9), v, a, 1e-3, ProfileMode::kExact);
  auto trap = planMove(boundary, v, a, 1e-3, ProfileMode::kExact);
  ASSERT_TRUE(tri && trap);
  EXPECT_EQ(tri->kind, ProfileKind::kTriangle);
  EXPECT_EQ(trap->kind, ProfileKind::kTrapezoid);
  EXPECT_EQ(trap->t_c, 0.0);
  EXPECT_NEAR(tri->duration(), trap->duration(), 1e-9);
  EXPECT_NEAR(tri->peak_velocity, v, 1e-8);
}

TEST(Planner, NegativeDistanceMirrors) {
  auto pos = planTrajectory(single(1.5, 3.0, 20.0, 1e-3, ProfileMode::kExact));
  auto neg = planTrajectory(single(-1.5, 3.0, 20.0, 1e-3, ProfileMode::kExact));
  ASSERT_TRUE(pos && neg);
  ASSERT_EQ(pos->size(), neg->size());
  for (Eigen::Index k = 0; k < pos->t.size(); ++k) {
    EXPECT_EQ(pos->pos[k], -neg->pos[k]);
    EXPECT_EQ(pos->vel[k], -neg->vel[k]);
    EXPECT_EQ(pos->acc[k], -neg->acc[k]);
  }
}

TEST(Planner, ZeroDistanceIsEmpty) {
  auto tr = planTrajectory(single(0.0, 3.0, 20.0, 1e-3, ProfileMode::kExact, 0.01));
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->kind, ProfileKind::kEmpty);
  EXPECT_EQ(tr->move_time, 0.0);
  EXPECT_EQ(tr->motion_samples, 0u);
  EXPECT_EQ(tr->size(), 11u);
  EXPECT_TRUE(tr->switches().empty());
  EXPECT_EQ(tr->pos.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Planner, VeryShortMove) {
  // A move much shorter than a period in exact mode is rejected (T >= the move); in grid mode
  // it takes one period up and one down.
  auto exact = planTrajectory(single(1e-9, 3.0, 20.0, 1e-3, ProfileMode::kExact));
  ASSERT_FALSE(exact);
  EXPECT_EQ(exact.error().code, ErrorCode::kInfeasible);
  EXPECT_NE(exact.error().message.find("motion.T"), std::string::npos);
  auto grid = planMove(1e-9, 3.0, 20.0, 1e-3, ProfileMode::kGrid);
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->kind, ProfileKind::kTriangle);
  EXPECT_DOUBLE_EQ(grid->t_a, 1e-3);
  EXPECT_NEAR(grid->acceleration, 1e-9 / 1e-6, 1e-18);
}

TEST(Planner, GridModeReachesTargetExactlyOnAGridPoint) {
  auto tr = planTrajectory(single(6.28, 24.0, 4314.0, 0.00025, ProfileMode::kGrid, 0.01));
  ASSERT_TRUE(tr);
  const auto n = static_cast<Eigen::Index>(tr->motion_samples);
  EXPECT_EQ(tr->pos[n], 6.28);
  EXPECT_NEAR(tr->move_time, static_cast<double>(n) * 0.00025, 1e-15);
  EXPECT_LE(tr->peak_velocity, 24.0);
  EXPECT_LE(tr->peak_acceleration, 4314.0);
  for (const auto& s : tr->switches()) {
    const double k = s.t / 0.00025;
    EXPECT_NEAR(k, std::round(k), 1e-9) << "switch off the grid at " << s.t;
  }
  // Position at the sample before the end differs from D by about A·T²/2.
  EXPECT_NEAR(tr->pos[n - 1], 6.28 - 0.5 * tr->peak_acceleration * 0.00025 * 0.00025, 1e-12);
}

TEST(Planner, SequenceWithDwellAndOwnLimits) {
  MotionParams p = single(0, 10.0, 100.0, 1e-3, ProfileMode::kExact, 0.05);
  p.moves = {{2.0, {}, {}, 0.1}, {-1.0, 5.0, 50.0, 0.0}};
  auto tr = planTrajectory(p);
  ASSERT_TRUE(tr) << tr.error().message;
  ASSERT_EQ(tr->moves.size(), 2u);
  const double t1 = optimalTime(2.0, 10.0, 100.0);
  EXPECT_NEAR(tr->moves[1].t_start, t1 + 0.1, 1e-15);
  EXPECT_NEAR(tr->move_time, t1 + 0.1 + optimalTime(1.0, 5.0, 50.0), 1e-14);
  EXPECT_EQ(tr->pos[tr->size() - 1], 1.0);
  // During the dwell the objective rests at 2 rad.
  const State mid = tr->exact.evaluate(t1 + 0.05);
  EXPECT_EQ(mid.pos, 2.0);
  EXPECT_EQ(mid.vel, 0.0);
  EXPECT_EQ(mid.acc, 0.0);
  EXPECT_EQ(tr->switches().size(), 8u);
}

TEST(Planner, SequenceWithoutDwellMergesSwitches) {
  MotionParams p = single(0, 1.0, 10.0, 1e-3, ProfileMode::kExact);
  p.moves = {{1.0, {}, {}, 0.0}, {1.0, {}, {}, 0.0}};
  auto tr = planTrajectory(p);
  ASSERT_TRUE(tr);
  // End of move 1 (+A) and start of move 2 (+A) coincide: one jump of +2A.
  const auto sw = tr->switches();
  ASSERT_EQ(sw.size(), 7u);
  EXPECT_DOUBLE_EQ(sw[3].delta_a, 20.0);
}

TEST(Planner, BadInputNamesTheField) {
  struct Case {
    MotionParams p;
    const char* field;
  };
  const double nan = std::nan("");
  std::vector<Case> cases = {
      {single(1, 0, 1, 1e-3, ProfileMode::kExact), "motion.v_max"},
      {single(1, -1, 1, 1e-3, ProfileMode::kExact), "motion.v_max"},
      {single(1, 1, nan, 1e-3, ProfileMode::kExact), "motion.a_max"},
      {single(1, 1, 1, 0, ProfileMode::kExact), "motion.T"},
      {single(1, 1, 1, -1e-3, ProfileMode::kExact), "motion.T"},
      {single(1, 1, 1, INFINITY, ProfileMode::kExact), "motion.T"},
      {single(nan, 1, 1, 1e-3, ProfileMode::kExact), "motion.distance"},
      {single(1, 1, 1, 1e-3, ProfileMode::kExact, -1), "motion.settle_time"},
      {single(1, 1, 1, 10.0, ProfileMode::kExact), "motion.T"},
  };
  for (const auto& c : cases) {
    auto tr = planTrajectory(c.p);
    ASSERT_FALSE(tr) << c.field;
    EXPECT_NE(tr.error().message.find(c.field), std::string::npos) << tr.error().message;
  }
  MotionParams too_many = single(1000, 1e-3, 1, 1e-6, ProfileMode::kExact);
  auto big = planTrajectory(too_many);
  ASSERT_FALSE(big);
  EXPECT_EQ(big.error().code, ErrorCode::kInfeasible);
}

// Ruckig-style randomised check: 100 000 moves with distances, limits and periods over many
// decades, both signs, both modes.
TEST(Planner, RandomisedProperties) {
  std::mt19937_64 rng(20261214);
  auto logUniform = [&rng](double lo, double hi) {
    std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
    return std::exp(u(rng));
  };
  const double rel = 1e-12;
  int sampled = 0;
  for (int i = 0; i < 100000; ++i) {
    const double D = (rng() & 1 ? 1.0 : -1.0) * logUniform(1e-4, 1e3);
    const double v = logUniform(1e-2, 1e3);
    const double a = logUniform(1e-1, 1e5);
    const ProfileMode mode = (i % 2) ? ProfileMode::kGrid : ProfileMode::kExact;
    const double t_opt = optimalTime(D, v, a);
    const double T = std::min(0.9, t_opt * logUniform(1e-5, 0.5));
    auto m = planMove(D, v, a, T, mode);
    ASSERT_TRUE(m) << m.error().message;
    // Limits.
    ASSERT_LE(m->peak_velocity, v * (1 + rel)) << i;
    ASSERT_LE(m->acceleration, a * (1 + rel)) << i;
    // Distance covered by the phases: A t_a² + v_peak t_c = |D|.
    const double covered = m->acceleration * m->t_a * m->t_a + m->peak_velocity * m->t_c;
    ASSERT_NEAR(covered, std::abs(D), 1e-12 * std::abs(D)) << i;
    ASSERT_NEAR(m->peak_velocity, m->acceleration * m->t_a, 1e-12 * m->peak_velocity) << i;
    // Minimality.
    if (mode == ProfileMode::kExact) {
      ASSERT_NEAR(m->duration(), t_opt, 1e-12 * t_opt) << i;
    } else {
      ASSERT_GE(m->duration(), t_opt * (1 - 1e-12)) << i;
      ASSERT_LE(m->duration(), t_opt + 3 * T * (1 + 1e-9)) << i;
      const double na = m->t_a / T, nc = m->t_c / T;
      ASSERT_NEAR(na, std::round(na), 1e-9 * std::max(1.0, na)) << i;
      ASSERT_NEAR(nc, std::round(nc), 1e-9 * std::max(1.0, nc)) << i;
    }
    // Sampled checks on a subset that stays small.
    if (t_opt / T < 3000 && i % 10 == 0 && t_opt > T) {
      ++sampled;
      auto tr = planTrajectory(single(D, v, a, T, mode, 2 * T));
      ASSERT_TRUE(tr) << tr.error().message;
      const auto n = static_cast<Eigen::Index>(tr->motion_samples);
      ASSERT_EQ(tr->pos[n], D);
      ASSERT_EQ(tr->pos[tr->size() - 1], D);
      const double s = D > 0 ? 1.0 : -1.0;
      for (Eigen::Index k = 0; k + 1 < tr->t.size(); ++k) {
        // Monotone towards the target, and the increments respect v_max.
        const double step = s * (tr->pos[k + 1] - tr->pos[k]);
        ASSERT_GE(step, -1e-12 * std::abs(D)) << i << " k=" << k;
        ASSERT_LE(step, v * T * (1 + 1e-9) + 1e-15 * std::abs(D)) << i << " k=" << k;
        ASSERT_LE(std::abs(tr->vel[k]), v * (1 + rel));
        ASSERT_LE(std::abs(tr->acc[k]), a * (1 + rel));
      }
      if (mode == ProfileMode::kGrid) {
        ASSERT_NEAR(static_cast<double>(n) * T, tr->move_time, 1e-9 * T) << i;
      }
      // Continuity of position and velocity at every segment joint.
      const auto& seg = tr->exact.segments();
      for (std::size_t j = 0; j + 1 < seg.size(); ++j) {
        const double L = seg[j].t1 - seg[j].t0;
        const double p_end = seg[j].p0 + seg[j].v0 * L + 0.5 * seg[j].a * L * L;
        const double v_end = seg[j].v0 + seg[j].a * L;
        ASSERT_NEAR(p_end, seg[j + 1].p0, 1e-11 * std::abs(D)) << i;
        ASSERT_NEAR(v_end, seg[j + 1].v0, 1e-11 * v) << i;
      }
    }
  }
  EXPECT_GT(sampled, 1000);
}

}  // namespace
}  // namespace flexteach::trajectory
