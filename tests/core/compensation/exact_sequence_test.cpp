// The sampled closed forms against evaluate() (each sample summed over every switch with its
// own exponentials: the definition) where the recursion of exact_sampling.cpp takes its newer
// paths: jerk jumps (S-curves, issue 22) and more than kMaxSwitchesForChunks switches, where a
// reseed advances the previous seed instead of summing every switch again (issue 18: the cost
// grew with the square of the move count). And sampleChunk against the whole pass.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {
namespace {

belt::BeltModel paperBelt() { return *belt::makeBeltModel(belt::BeltParams{}); }

// `moves` moves of alternating sign with dwells, jerk-limited when j_max > 0.
trajectory::Trajectory sequence(int moves, double j_max, double T) {
  trajectory::MotionParams p;  // the paper's limits
  p.T = T;
  p.settle_time = 0.1;
  if (j_max > 0) p.j_max = j_max;
  for (int i = 0; i < moves; ++i) {
    p.moves.push_back({i % 2 ? -0.2 : 0.35, {}, {}, 0.004 * (1 + i % 3), {}});
  }
  auto r = trajectory::planTrajectory(p);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return *r;
}

void expectMatchesEvaluate(const trajectory::Trajectory& r, const std::string& what) {
  const auto m = paperBelt();
  for (const Compensator& f :
       {makeCompensator(m, 130.0, Target::kLoad), makeCompensator(m, 130.0, Target::kMotor),
        makeFilter(130.0), makeIdealSpikeFilter(m.params, 130.0)}) {
    auto resp = ExactResponse::make(f, r.exact);
    ASSERT_TRUE(resp) << resp.error().message;
    auto y = exactTaughtData(f, r);
    ASSERT_TRUE(y);
    const double scale[3] = {y->u.cwiseAbs().maxCoeff(), y->u_vel.cwiseAbs().maxCoeff(),
                             y->u_acc.cwiseAbs().maxCoeff()};
    double worst[3] = {0, 0, 0};
    for (Eigen::Index k = 0; k < r.t.size(); ++k) {
      const trajectory::State e = resp->evaluate(r.t[k]);
      worst[0] = std::max(worst[0], std::abs(e.pos - y->u[k]));
      worst[1] = std::max(worst[1], std::abs(e.vel - y->u_vel[k]));
      worst[2] = std::max(worst[2], std::abs(e.acc - y->u_acc[k]));
    }
    for (int d = 0; d < 3; ++d) EXPECT_LE(worst[d], 1e-12 * scale[d]) << what << " d " << d;
    // The derivative maxima taken without storing the series are those of the series.
    std::vector<ExactRequest> q{{f, false, true}};
    auto maxima = exactSamples(q, r);
    ASSERT_TRUE(maxima);
    EXPECT_EQ((*maxima)[0].max_abs_vel, scale[1]) << what;
    EXPECT_EQ((*maxima)[0].max_abs_acc, scale[2]) << what;
  }
}

TEST(ExactSequence, SCurveSampledByRecursionMatchesEvaluate) {
  expectMatchesEvaluate(sequence(1, 2.0e6, 2.5e-4), "one S-curve");
  expectMatchesEvaluate(sequence(3, 5.0e5, 1e-4), "three S-curves");
}

TEST(ExactSequence, ManySwitchesReseedFromTheSeedAndMatchEvaluate) {
  const auto trapezoids = sequence(40, 0.0, 2.5e-4);
  ASSERT_GT(trapezoids.switches().size(), kMaxSwitchesForChunks);
  expectMatchesEvaluate(trapezoids, "40 trapezoids");
  const auto scurves = sequence(12, 1.0e6, 2.5e-4);
  ASSERT_GT(scurves.switches().size(), kMaxSwitchesForChunks);
  expectMatchesEvaluate(scurves, "12 S-curves");
}

TEST(ExactSequence, ChunksFromAReseedEqualTheWholePassBitForBit) {
  const auto m = paperBelt();
  for (double j_max : {0.0, 2.0e6}) {
    const auto r = sequence(2, j_max, 2.5e-5);
    ASSERT_LE(r.switches().size(), kMaxSwitchesForChunks);
    for (const Compensator& f :
         {makeCompensator(m, 130.0, Target::kLoad), makeCompensator(m, 130.0, Target::kMotor)}) {
      auto resp = ExactResponse::make(f, r.exact);
      ASSERT_TRUE(resp);
      Eigen::VectorXd whole;
      double whole_vel = 0, whole_acc = 0;
      const ExactResponse::SampleTarget all{&*resp,  &whole,     nullptr,
                                            nullptr, &whole_vel, &whole_acc};
      ExactResponse::sampleTogether(r, {&all, 1});
      const std::size_t n = r.size();
      double vel = 0, acc = 0;
      for (std::size_t k0 = 0; k0 < n; k0 += 64 * 37) {
        const std::size_t k1 = std::min(n, k0 + 64 * 37);
        Eigen::VectorXd part;
        const ExactResponse::SampleTarget t{&*resp, &part, nullptr, nullptr, &vel, &acc};
        const auto i0 = static_cast<Eigen::Index>(k0);
        ExactResponse::sampleChunk(
            r, {k0, k1, r.pos.data() + i0, r.vel.data() + i0, r.acc.data() + i0}, {&t, 1});
        ASSERT_EQ(part.size(), static_cast<Eigen::Index>(k1 - k0));
        for (Eigen::Index i = 0; i < part.size(); ++i) {
          ASSERT_EQ(part[i], whole[i0 + i]) << "j_max " << j_max << " k " << i0 + i;
        }
      }
      EXPECT_EQ(vel, whole_vel);
      EXPECT_EQ(acc, whole_acc);
    }
  }
}

}  // namespace
}  // namespace flexteach::compensation
