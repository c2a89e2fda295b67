#pragma once
// The feed-forward compensator F(s) = H(s)/G(s) with H(s) = γ⁴/(s+γ)⁴ (P1 eq. 11–12,
// docs/design.md §5), written as F(s) = γ⁴ P(s) / ((s+γ)⁴ R(s)) with P(0) = R(0) = 1:
//   load target:  P = Q/a0, R = 1                (F = H/G_L, biproper)
//   motor target: P = Q/a0, R = N_M/K_L          (F = H/G_M; R's roots are G_M's zeros)
//   the filter H: P = 1, R = 1                   (gives the ideal load H·r)

#include <Eigen/Core>
#include <span>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/compensation/compensation_params.hpp"
#include "flexteach/lti/state_space.hpp"
#include "flexteach/lti/transfer_function.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::compensation {

struct Compensator {
  double gamma = kDefaultGamma;  // rad/s
  lti::Polynomial P = lti::Polynomial::constant(1.0);
  lti::Polynomial R = lti::Polynomial::constant(1.0);
  [[nodiscard]] lti::TransferFunction transferFunction() const;
};

Compensator makeFilter(double gamma);
// F = (D_L s² + J_L s³)/K_L · H: applied to r it gives the belt stretch rate θ̇_M − θ̇_L of the
// ideally compensated load (θ_L = H·r), i.e. the velocity spikes in closed form
// (docs/design.md §7).
Compensator makeIdealSpikeFilter(const belt::BeltParams& params, double gamma);
Compensator makeCompensator(const belt::BeltModel& model, double gamma, Target target);

// The exact response y = F·r of F to a piecewise-cubic objective r (docs/design.md §5):
//   y(t) = f0 r + f1 ṙ + f2 r̈ + f3 r⃛ + Σ_{t_j <= t} [Δa_j φ(t − t_j) + Δj_j ψ(t − t_j)],
// f_m the Taylor coefficients of F at 0, φ the transient part of L⁻¹[F(s)/s³] and ψ that of
// L⁻¹[F(s)/s⁴] (the terms of F's poles): an acceleration jump Δa contributes Δa (t − t_j)₊²/2
// to r, a jerk jump Δj contributes Δj (t − t_j)₊³/6 (S-curves). Never evaluated as a sum of
// ramps, so there is no cancellation: the error is a few ulps of
// max(|r|, f1|ṙ|, f2|r̈|, f3|r⃛|) plus the transients' rounding.
// Up to this many switches (acceleration or jerk jumps) the recursion of sampleTogether reseeds
// every 64 samples from all switches passed; with more it advances its previous seed by 64
// samples in one step and adds only the switches since (the cost stays linear in the samples and
// the switches: 100,000 moves took 19 s when every reseed summed all of them, issue 18). Then a
// chunk that does not start at 0 reseeds from all switches at its start and differs from the
// whole pass in the last bits.
inline constexpr std::size_t kMaxSwitchesForChunks = 32;

class ExactResponse {
 public:
  // Errors: kUnsupported when R has a repeated root (critically damped load zeros).
  static Result<ExactResponse> make(const Compensator& f, const trajectory::PiecewiseQuadratic& r);
  // y, ẏ, ÿ at t (s); ÿ is right-continuous at a switch. The jerk field is left 0.
  [[nodiscard]] trajectory::State evaluate(double t) const;
  // y (and ẏ, ÿ where the pointer is not null) at r's samples t_k = k·r.T, written into the
  // series (resized). `r` is the sampled trajectory whose r.exact made this response. The same
  // values as evaluate(t_k) up to a few ulps of the transients, ~10× faster: each pole's sum
  // over the switches is advanced from sample to sample instead of re-evaluating an
  // exponential per switch per sample (exact.cpp); a jerk-limited objective's jerk jumps the
  // same way (sums weighted by Δj with ψ's coefficients).
  void sample(const trajectory::Trajectory& r, Eigen::VectorXd* pos, Eigen::VectorXd* vel,
              Eigen::VectorXd* acc) const;
  struct SampleTarget {
    const ExactResponse* response;
    Eigen::VectorXd *pos, *vel, *acc;  // null: not wanted
    // max over the samples of |ẏ|, |ÿ| (rad/s, rad/s²) where the series above is null and this
    // is not: taken as the samples are formed, without storing the series, when the response
    // has one pole (F for the load target, H); otherwise from a temporary series. The same
    // values as the maxima of the stored series.
    double* max_abs_vel = nullptr;
    double* max_abs_acc = nullptr;
  };
  // sample() for several responses of the same objective r in one pass: a pole shared by
  // several of them (runBelt's F, H and ideal-spike filter have only the pole at −γ) is
  // advanced once for all.
  static void sampleTogether(const trajectory::Trajectory& r,
                             std::span<const SampleTarget> targets);
  // The objective's samples k0 … k1 − 1 (sampleTrajectory's pos, vel, acc).
  struct ObjectiveChunk {
    std::size_t k0 = 0, k1 = 0;
    const double *pos = nullptr, *vel = nullptr, *acc = nullptr;
  };
  // sampleTogether on the samples k0 <= k < k1 only, for callers that stream the run in chunks
  // (runBelt without series): the series are resized to k1 − k0 and hold sample k at k − k0; a
  // maximum is combined with the value already there (max(*max_abs, chunk's), so start it at 0).
  // r need not be sampled (r.sample_count). With k0 a multiple of 64 (the recursion's reseed
  // interval) and at most kMaxSwitchesForChunks switches in r, the values are those of
  // sampleTogether bit for bit.
  static void sampleChunk(const trajectory::Trajectory& r, const ObjectiveChunk& chunk,
                          std::span<const SampleTarget> targets);
  [[nodiscard]] const Eigen::Vector4d& taylor() const { return f_; }  // f0, f1, f2, f3
  // φ and its derivatives at 0+: continuity of y needs f2 + φ(0) = 0 and f1 + φ'(0) = 0.
  [[nodiscard]] double transient(double tau, int derivative) const;
  // ψ and its derivatives: continuity needs f3 + ψ(0) = 0, f2 + ψ'(0) = 0, f1 + ψ''(0) = 0.
  [[nodiscard]] double jerkTransient(double tau, int derivative) const;

 private:
  // Per term: the coefficients of φ, φ', φ'' (c^(d) of transient()), computed once by make() so
  // that evaluate() neither allocates nor repeats them per sample.
  struct DerivativeCoeffs {
    lti::Complex pole;
    std::vector<lti::Complex> c[3];
  };
  static double transientOf(const std::vector<lti::PoleTerm>& terms, double tau, int derivative);
  static void accumulate(const std::vector<DerivativeCoeffs>& terms, double tau, double phi[3]);

  trajectory::PiecewiseQuadratic r_;
  std::vector<trajectory::Switch> switches_;
  Eigen::Vector4d f_ = Eigen::Vector4d::Zero();
  std::vector<lti::PoleTerm> terms_;       // poles of F/s³ (Im >= 0 only; conjugates via 2 Re)
  std::vector<lti::PoleTerm> jerk_terms_;  // the same for F/s⁴
  std::vector<DerivativeCoeffs> derivatives_, jerk_derivatives_;
};

// u(kT) from the closed form, with its exact velocity and acceleration (any piecewise-cubic r).
struct TaughtData {
  Eigen::VectorXd u, u_vel, u_acc;  // rad, rad/s, rad/s²
  // max |u̇| (rad/s), max |ü| (rad/s²) over the samples: filled by exactSamples when the request
  // asks for derivatives or derivative_maxima (the maxima of u_vel, u_acc), else 0.
  double max_abs_vel = 0.0, max_abs_acc = 0.0;
};
Result<TaughtData> exactTaughtData(const Compensator& f, const trajectory::Trajectory& r);
// Only y(kT) = (F·r)(kT), for the series that need no derivatives (H·r, the ideal spikes).
Result<Eigen::VectorXd> exactResponseSamples(const Compensator& f, const trajectory::Trajectory& r);
// Several of the above on the same objective in one pass (ExactResponse::sampleTogether): one
// TaughtData per request, in order, with u_vel and u_acc left empty unless `derivatives`;
// `derivative_maxima` gives their maxima (max_abs_vel, max_abs_acc) without storing them.
struct ExactRequest {
  Compensator f;
  bool derivatives = false;
  bool derivative_maxima = false;
};
Result<std::vector<TaughtData>> exactSamples(std::span<const ExactRequest> requests,
                                             const trajectory::Trajectory& r);

// State space of F (balanced chain z_i = y_H^(i−1)/γ^(i−1) when R = 1).
Result<lti::StateSpace> compensatorStateSpace(const Compensator& f);
// F discretised with `hold` and run on the samples r(kT) (ZOH first order, FOH and Tustin
// second order in T).
Result<Eigen::VectorXd> discreteTaughtData(const Compensator& f, const trajectory::Trajectory& r,
                                           lti::Hold hold);

}  // namespace flexteach::compensation
