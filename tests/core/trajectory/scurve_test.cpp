// The jerk-limited (S-curve) objective: limits, target, time-optimality against an independent
// closed form, bang-bang jerk, continuity, degenerate cases, grid mode and sequences.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "flexteach/trajectory/planner.hpp"

namespace flexteach::trajectory {
namespace {

constexpr double kRel = 1e-9;

// The four shape families of a rest-to-rest double-S profile, each with its own duration
// formula; a family is admissible when its phase durations are non-negative and its peaks stay
// within the limits. The time-optimal profile is the shortest admissible one.
enum Family { kBoth = 0, kVOnly = 1, kAOnly = 2, kNeither = 3 };
struct Optimum {
  double time = 0.0;
  Family family = kNeither;
};

Optimum independentOptimum(double D, double V, double A, double J) {
  D = std::abs(D);
  const double slack = 1e-12;
  std::array<double, 4> t;
  t.fill(INFINITY);
  // a_max and v_max both reached: T = D/V + V/A + A/J.
  if (V / A - A / J >= -slack * V / A && D / V - V / A - A / J >= -slack * D / V) {
    t[kBoth] = D / V + V / A + A / J;
  }
  // v_max reached with a triangular acceleration: peak acceleration √(VJ).
  if (std::sqrt(V * J) <= A * (1 + slack) && D / V - 2 * std::sqrt(V / J) >= -slack * D / V) {
    t[kVOnly] = D / V + 2 * std::sqrt(V / J);
  }
  // a_max reached, no cruise: D = A (t_a − A/J) t_a.
  {
    const double tj = A / J;
    const double ta = 0.5 * (tj + std::sqrt(tj * tj + 4 * D / A));
    if (ta >= 2 * tj * (1 - slack) && A * (ta - tj) <= V * (1 + slack)) t[kAOnly] = 2 * ta;
  }
  // Neither: four jerk phases of ∛(D/2J).
  {
    const double tj = std::cbrt(D / (2 * J));
    if (J * tj <= A * (1 + slack) && J * tj * tj <= V * (1 + slack)) t[kNeither] = 4 * tj;
  }
  Optimum o;
  o.time = INFINITY;
  for (int i = 0; i < 4; ++i) {
    if (t[i] < o.time) {
      o.time = t[i];
      o.family = static_cast<Family>(i);
    }
  }
  return o;
}

struct End {
  double p, v, a;
};
End endOf(const Segment& s) {
  const double L = s.t1 - s.t0;
  return {s.p0 + L * (s.v0 + L * (0.5 * s.a + L * s.j / 6.0)), s.v0 + L * (s.a + 0.5 * s.j * L),
          s.a + s.j * L};
}

// Checks one exact S-curve shape; returns false (with gtest failures) on the first violation.
// Phase boundaries are absolute times, so a jerk phase t_j is resolved to ulp(t_end) only: the
// tolerance is 1e-9 relative, or 8 ulp(t_end)/t_j when that is larger (a jerk phase shorter
// than ~1e-7 of the end time, e.g. a 2 µs jerk phase at the end of a 500 s cruise).
double shapeTolerance(const PiecewisePolynomial& shape, double t_j) {
  return std::max(kRel, 8 * std::numeric_limits<double>::epsilon() * shape.endTime() / t_j);
}

bool checkShape(const PiecewisePolynomial& shape, double D, double V, double A, double J,
                double tol = kRel) {
  const auto& seg = shape.segments();
  const double d = std::abs(D);
  if (d == 0) return seg.empty();
  EXPECT_LE(seg.size(), 7u);
  EXPECT_EQ(shape.finalPosition(), D);
  double p = 0, v = 0, a = 0, t = 0;
  // Continuity is relative to the profile's own peak velocity and acceleration.
  double v_peak = 0, a_peak = 0;
  for (const Segment& s : seg) {
    const End e = endOf(s);
    v_peak = std::max({v_peak, std::abs(s.v0), std::abs(e.v)});
    a_peak = std::max({a_peak, std::abs(s.a), std::abs(e.a)});
  }
  for (const Segment& s : seg) {
    // Continuity of position, velocity, acceleration (and contiguity of time).
    if (std::abs(s.t0 - t) > tol * shape.endTime() || std::abs(s.p0 - p) > tol * d + 1e-300 ||
        std::abs(s.v0 - v) > tol * v_peak || std::abs(s.a - a) > tol * a_peak) {
      ADD_FAILURE() << "discontinuity at t = " << s.t0 << ": dt " << s.t0 - t << " dp " << s.p0 - p
                    << " dv " << s.v0 - v << " da " << s.a - a << " D=" << D << " V=" << V
                    << " A=" << A << " J=" << J;
      return false;
    }
    // Limits: |j| directly, |a| at the ends (linear), |v| at the ends and at the vertex.
    const End e = endOf(s);
    double vmax = std::max(std::abs(s.v0), std::abs(e.v));
    if (s.j != 0) {
      const double tau = -s.a / s.j;
      if (tau > 0 && tau < s.t1 - s.t0) vmax = std::max(vmax, std::abs(s.v0 - 0.5 * s.a * tau));
    }
    const double amax = std::max(std::abs(s.a), std::abs(e.a));
    if (std::abs(s.j) > J * (1 + tol) || amax > A * (1 + tol) || vmax > V * (1 + tol)) {
      ADD_FAILURE() << "limit exceeded: |j| " << std::abs(s.j) << " |a| " << amax << " |v| " << vmax
                    << " D=" << D << " V=" << V << " A=" << A << " J=" << J;
      return false;
    }
    // Bang-bang in jerk: |j| = J, or j = 0 on a constraint arc (|a| = A, or a = 0 at |v| = V).
    const bool bang = std::abs(std::abs(s.j) - J) <= tol * J;
    const bool a_arc = s.j == 0 && std::abs(std::abs(s.a) - A) <= tol * A;
    const bool v_arc = s.j == 0 && s.a == 0 && std::abs(std::abs(s.v0) - V) <= tol * V;
    if (!(bang || a_arc || v_arc)) {
      ADD_FAILURE() << "not bang-bang: j " << s.j << " a " << s.a << " v " << s.v0;
      return false;
    }
    p = e.p;
    v = e.v;
    a = e.a;
    t = s.t1;
  }
  // At rest on the target.
  if (std::abs(p - D) > tol * d || std::abs(v) > tol * v_peak || std::abs(a) > tol * a_peak) {
    ADD_FAILURE() << "end state " << p << " " << v << " " << a << " for D = " << D;
    return false;
  }
  return true;
}

double logUniform(std::mt19937_64& rng, double lo_exp, double hi_exp) {
  std::uniform_real_distribution<double> u(lo_exp, hi_exp);
  return std::pow(10.0, u(rng));
}

TEST(SCurve, RandomMovesAreTimeOptimalWithinAllLimits) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(20261215);
  std::array<int, 4> hits{};
  constexpr int kCases = 100000;
  int checked = 0, coarse = 0;
  for (int c = 0; c < kCases; ++c) {
    const double V = logUniform(rng, -2, 3);  // rad/s
    const double A = logUniform(rng, -1, 5);  // rad/s²
    const double J = logUniform(rng, 0, 8);   // rad/s³
    double D = logUniform(rng, -10, 4) * (rng() & 1 ? 1.0 : -1.0);
    if (c % 1000 == 0) D = 0.0;
    auto m = planSCurveMove(D, V, A, J, 1e-3, ProfileMode::kExact);
    ASSERT_TRUE(m) << m.error().message;
    if (D == 0.0) {
      EXPECT_EQ(m->kind, ProfileKind::kEmpty);
      EXPECT_EQ(m->duration(), 0.0);
      continue;
    }
    ASSERT_EQ(m->kind, ProfileKind::kSCurve);
    const Optimum o = independentOptimum(D, V, A, J);
    ASSERT_NEAR(m->duration(), o.time, kRel * o.time)
        << "D=" << D << " V=" << V << " A=" << A << " J=" << J << " family " << o.family;
    ++hits[o.family];
    // The planner's own description of the case agrees with the winning family.
    const bool a_reached = m->t_a - 2 * m->t_j > 1e-12 * m->t_a;
    const bool v_reached = m->t_c > 1e-12 * m->duration();
    if (o.family == kBoth) {
      EXPECT_TRUE(v_reached || a_reached);
    }
    if (o.family == kNeither) {
      EXPECT_FALSE(v_reached && a_reached);
    }
    const auto shape = exactMoveShape(*m, 0.0);
    const double tol = shapeTolerance(shape, m->t_j);
    if (tol > kRel) ++coarse;
    ASSERT_TRUE(checkShape(shape, D, V, A, J, tol));
    ++checked;
  }
  EXPECT_GT(checked, 99000);
  EXPECT_LT(coarse, kCases / 5);  // most cases are checked to 1e-9
  // Every degenerate case is hit many times.
  for (int i = 0; i < 4; ++i) EXPECT_GE(hits[i], 1000) << "family " << i;
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("seconds", std::to_string(secs));
  std::printf(
      "[ scurve  ] %d cases in %.3f s (%d with t_j < 1e-7 t_end); hits: both limits %d, "
      "v_max only %d, a_max only %d, neither %d\n",
      kCases, secs, coarse, hits[0], hits[1], hits[2], hits[3]);
}

// Each degenerate case by construction, with the closed-form durations written out.
TEST(SCurve, DegenerateCasesHaveTheirClosedForm) {
  const double V = 24, A = 4314, J = 2e6;  // V J = 4.8e7 > A² = 1.86e7: a_max reachable
  // Both limits reached.
  auto m = planSCurveMove(6.28, V, A, J, 2.5e-4, ProfileMode::kExact);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->duration(), 6.28 / V + V / A + A / J, 1e-15);
  EXPECT_NEAR(m->t_j, A / J, 1e-18);
  EXPECT_DOUBLE_EQ(m->acceleration, A);
  EXPECT_DOUBLE_EQ(m->peak_velocity, V);
  // a_max reached, v_max not: 2A³/J² <= D < V (V/A + A/J).
  const double D3 = 0.1;
  m = planSCurveMove(D3, V, A, J, 2.5e-4, ProfileMode::kExact);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->t_c, 0.0);
  EXPECT_NEAR(m->duration(), A / J + std::sqrt(A * A / (J * J) + 4 * D3 / A), 1e-15);
  // Neither: D < 2A³/J² ≈ 4.0e-5.
  m = planSCurveMove(-1e-5, V, A, J, 2.5e-4, ProfileMode::kExact);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->duration(), 4 * std::cbrt(1e-5 / (2 * J)), 1e-15);
  EXPECT_DOUBLE_EQ(m->t_a, 2 * m->t_j);
  // v_max reached, a_max not: V J < A².
  m = planSCurveMove(6.28, V, A, 1e5, 2.5e-4, ProfileMode::kExact);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->duration(), 6.28 / V + 2 * std::sqrt(V / 1e5), 1e-14);
  EXPECT_DOUBLE_EQ(m->t_a, 2 * m->t_j);
  EXPECT_LT(m->acceleration, A);
}

TEST(SCurve, RejectsBadJerkLimit) {
  for (double j : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    auto m = planSCurveMove(1.0, 1.0, 1.0, j, 1e-3, ProfileMode::kExact);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(m.error().message.find("j_max"), std::string::npos) << m.error().message;
  }
  MotionParams p;
  p.j_max = -3.0;
  auto tr = planTrajectory(p);
  ASSERT_FALSE(tr);
  EXPECT_NE(tr.error().message.find("motion.j_max"), std::string::npos);
}

TEST(SCurve, PaperMoveSamplesAndSwitches) {
  MotionParams p;  // the paper's move, with a jerk limit
  p.j_max = 2e6;
  p.settle_time = 0.01;
  auto tr = planTrajectory(p);
  ASSERT_TRUE(tr) << tr.error().message;
  EXPECT_EQ(tr->kind, ProfileKind::kSCurve);
  EXPECT_EQ(profileKindName(tr->kind), "s-curve");
  EXPECT_DOUBLE_EQ(tr->peak_jerk, 2e6);
  EXPECT_DOUBLE_EQ(tr->peak_acceleration, 4314.0);
  EXPECT_DOUBLE_EQ(tr->peak_velocity, 24.0);
  EXPECT_NEAR(tr->move_time, 6.28 / 24 + 24 / 4314.0 + 4314.0 / 2e6, 1e-15);
  EXPECT_TRUE(tr->exact.hasJerk());
  // Eight jerk switches (+J, −J, −J, +J, −J, +J, +J, −J), no acceleration jumps.
  const auto sw = tr->switches();
  ASSERT_EQ(sw.size(), 8u);
  const double expected[8] = {1, -1, -1, 1, -1, 1, 1, -1};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(sw[i].delta_a, 0.0) << i;
    EXPECT_DOUBLE_EQ(sw[i].delta_j, expected[i] * 2e6) << i;
  }
  // Samples agree with the exact description, and the target is held exactly.
  for (std::size_t k = 0; k < tr->size(); ++k) {
    EXPECT_LE(std::abs(tr->acc[static_cast<Eigen::Index>(k)]), 4314.0 * (1 + 1e-12));
  }
  EXPECT_EQ(tr->pos[static_cast<Eigen::Index>(tr->motion_samples)], 6.28);
  // evaluate() is exact for the cubic: compare with the segment's Taylor form mid-way.
  const Segment& s = tr->exact.segments()[0];
  const double tau = 0.3 * (s.t1 - s.t0);
  const State st = tr->exact.evaluate(s.t0 + tau);
  EXPECT_NEAR(st.pos, 2e6 * tau * tau * tau / 6, 1e-16);
  EXPECT_NEAR(st.vel, 1e6 * tau * tau, 1e-13);
  EXPECT_NEAR(st.acc, 2e6 * tau, 1e-10);
  EXPECT_EQ(st.jerk, 2e6);
  // The S-curve is slower than the trapezoid by exactly A/J.
  MotionParams q = p;
  q.j_max.reset();
  auto trap = planTrajectory(q);
  ASSERT_TRUE(trap);
  EXPECT_NEAR(tr->move_time - trap->move_time, 4314.0 / 2e6, 1e-15);
  EXPECT_EQ(trap->peak_jerk, 0.0);
}

TEST(SCurve, GridModeMeetsLimitsAndTargetExactly) {
  std::mt19937_64 rng(7);
  for (int c = 0; c < 2000; ++c) {
    MotionParams p;
    p.distance = logUniform(rng, -3, 1) * (c % 2 ? 1 : -1);
    p.v_max = logUniform(rng, 0, 2);
    p.a_max = logUniform(rng, 2, 4);
    p.j_max = logUniform(rng, 4, 7);
    p.T = 2.5e-4;
    p.settle_time = 0.0;
    p.profile = ProfileMode::kGrid;
    auto tr = planTrajectory(p);
    if (!tr) {
      ASSERT_EQ(tr.error().code, ErrorCode::kInfeasible) << tr.error().message;  // T >= move
      continue;
    }
    const MoveProfile& m = tr->moves[0];
    // Whole periods.
    for (double x : {m.t_j, m.t_a, m.t_c}) {
      EXPECT_NEAR(x / p.T, std::round(x / p.T), 1e-9);
    }
    for (const auto& s : tr->exact.segments()) {
      EXPECT_NEAR(s.t0 / p.T, std::round(s.t0 / p.T), 1e-9);
    }
    EXPECT_LE(m.jerk, *p.j_max * (1 + 1e-12));
    EXPECT_LE(m.acceleration, p.a_max * (1 + 1e-12));
    EXPECT_LE(m.peak_velocity, p.v_max * (1 + 1e-12));
    ASSERT_TRUE(checkShape(tr->exact, p.distance, m.peak_velocity * (1 + 1e-12),
                           m.acceleration * (1 + 1e-12), m.jerk));
    // The last motion sample is the target; the one before is short of it.
    const auto n = static_cast<Eigen::Index>(tr->motion_samples);
    EXPECT_EQ(tr->pos[n], p.distance);
    EXPECT_NEAR(tr->exact.evaluate(static_cast<double>(n) * p.T).pos, p.distance,
                1e-12 * std::abs(p.distance));
    // Not faster than the exact optimum, and at most a few periods slower.
    const double opt = independentOptimum(p.distance, p.v_max, p.a_max, *p.j_max).time;
    EXPECT_GE(m.duration(), opt * (1 - 1e-12));
    EXPECT_LE(m.duration(), opt + 8 * p.T);
  }
}

TEST(SCurve, SequenceUsesEachMovesOwnLimits) {
  MotionParams p;
  p.T = 2.5e-4;
  p.settle_time = 0.0;
  p.moves = {MoveSpec{2.0, {}, {}, 0.05, 5e5},    // S-curve with its own jerk
             MoveSpec{-1.0, 10.0, {}, 0.02, {}},  // trapezoid (no j_max anywhere)
             MoveSpec{0.5, {}, 1000.0, 0.0, 1e5}};
  auto tr = planTrajectory(p);
  ASSERT_TRUE(tr) << tr.error().message;
  ASSERT_EQ(tr->moves.size(), 3u);
  EXPECT_EQ(tr->moves[0].kind, ProfileKind::kSCurve);
  EXPECT_EQ(tr->moves[1].kind, ProfileKind::kTrapezoid);
  EXPECT_EQ(tr->moves[2].kind, ProfileKind::kSCurve);
  EXPECT_EQ(tr->kind, ProfileKind::kSCurve);
  EXPECT_DOUBLE_EQ(tr->moves[0].jerk, 5e5);
  EXPECT_DOUBLE_EQ(tr->moves[2].jerk, 1e5);
  EXPECT_DOUBLE_EQ(tr->peak_jerk, 5e5);
  EXPECT_LE(tr->moves[2].acceleration, 1000.0);
  EXPECT_NEAR(tr->moves[0].duration(), independentOptimum(2.0, p.v_max, p.a_max, 5e5).time, 1e-12);
  EXPECT_NEAR(tr->moves[2].duration(), independentOptimum(0.5, p.v_max, 1000.0, 1e5).time, 1e-12);
  EXPECT_EQ(tr->exact.finalPosition(), 1.5);
  // Each move at rest at its target, through the dwells.
  EXPECT_NEAR(tr->exact.evaluate(tr->moves[1].t_start - 0.01).pos, 2.0, 1e-15);
  EXPECT_NEAR(tr->exact.evaluate(tr->moves[2].t_start - 0.01).pos, 1.0, 1e-15);
  // A jerk limit on the motion makes every move an S-curve.
  p.j_max = 1e6;
  tr = planTrajectory(p);
  ASSERT_TRUE(tr);
  EXPECT_EQ(tr->moves[1].kind, ProfileKind::kSCurve);
  EXPECT_DOUBLE_EQ(tr->moves[1].jerk, 1e6);
  EXPECT_DOUBLE_EQ(tr->moves[0].jerk, 5e5);  // its own wins
}

}  // namespace
}  // namespace flexteach::trajectory
