#include "flexteach/pipeline/run_arm.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "flexteach/arm/hub_inversion.hpp"
#include "flexteach/arm/modal_forward.hpp"
#include "flexteach/arm/residue_expansion.hpp"
#include "flexteach/common/validate.hpp"
#include "run_arm_metrics.hpp"

namespace flexteach::pipeline {

namespace {

constexpr double kMaxSamples = 2e5;
constexpr double kMinMoveSamples = 20;  // the move sampled at least this often
constexpr std::size_t kChunk = 100;     // samples per inversion call (progress, cancel)
static_assert(kChunk % 2 == 0, "velocity_every = 2 must see the global parity in every chunk");

bool cancelled(const ArmRunOptions& o) {
  return o.cancel && o.cancel->load(std::memory_order_relaxed);
}
void progress(const ArmRunOptions& o, double fraction, std::string_view stage) {
  if (o.progress) o.progress(std::clamp(fraction, 0.0, 1.0), stage);
}
tl::unexpected<Error> armCancelled() { return fail(ErrorCode::kCancelled, "arm run cancelled"); }

// Inverts in chunks so that progress is reported and a cancel is honoured between them.
Result<arm::HubInversion> invertChunked(const arm::BeamModel& model, const arm::TipTrajectory& tip,
                                        const std::vector<double>& t,
                                        const arm::HubInversionOptions& o, const ArmRunOptions& run,
                                        double p0, double p1) {
  arm::HubInversion all;
  const auto n = static_cast<Eigen::Index>(t.size());
  all.theta = Eigen::VectorXd::Zero(n);
  all.velocity = Eigen::VectorXd::Zero(n);
  all.error_estimate = Eigen::VectorXd::Zero(n);
  for (std::size_t i0 = 0; i0 < t.size(); i0 += kChunk) {
    if (cancelled(run)) return armCancelled();
    const std::size_t i1 = std::min(t.size(), i0 + kChunk);
    const std::vector<double> part(t.begin() + static_cast<std::ptrdiff_t>(i0),
                                   t.begin() + static_cast<std::ptrdiff_t>(i1));
    auto r = arm::invertHubAngle(model, tip, part, o);
    if (!r) return fail(r.error());
    const auto a = static_cast<Eigen::Index>(i0), len = static_cast<Eigen::Index>(i1 - i0);
    all.theta.segment(a, len) = r->theta;
    all.velocity.segment(a, len) = r->velocity;
    all.error_estimate.segment(a, len) = r->error_estimate;
    all.removed = r->removed;
    all.shift = r->shift;
    all.k_reached = std::max(all.k_reached, r->k_reached);
    all.tolerance_met = all.tolerance_met && r->tolerance_met;
    all.max_error_estimate = std::max(all.max_error_estimate, r->max_error_estimate);
    progress(run, p0 + (p1 - p0) * static_cast<double>(i1) / static_cast<double>(t.size()),
             "inverse");
  }
  return all;
}

arm::HubInversionOptions iltOptions(const arm::IltSettings& s, const ArmRunOptions& options) {
  arm::HubInversionOptions o;
  o.ilt.a = s.a;
  o.ilt.k = s.k;
  o.ilt.m = s.m;
  o.ilt.adaptive = s.adaptive;
  o.ilt.tolerance = s.tolerance;
  o.ilt.k_max = s.k_max;
  o.ilt.threads = options.threads;
  o.ilt.cancel = options.cancel;
  o.removed_poles = s.removed_poles;
  o.velocity_tolerance = 100.0 * s.tolerance;
  return o;
}

// The check samples of hub_fast_vs_ilt: every sample, or about `points` evenly spaced ones at
// least 5 ms from every switch (Hosono converges slowly at a kink of the target).
std::vector<Eigen::Index> checkSamples(const ArmRun& run, const ArmRunOptions& options) {
  std::vector<Eigen::Index> idx;
  const Eigen::Index n = run.t.size();
  if (options.check_every_sample) {
    for (Eigen::Index k = 0; k < n; ++k) idx.push_back(k);
    return idx;
  }
  if (options.check_points <= 0 || n == 0) return idx;
  const Eigen::Index step = std::max<Eigen::Index>(1, n / options.check_points);
  for (Eigen::Index k = step / 2; k < n; k += step) {
    for (Eigen::Index q = k; q < std::min(n, k + step); ++q) {
      bool far = true;
      for (const auto& sw : run.tip.switches)
        far = far && std::abs(run.t[q] - sw.t) >= 5e-3 - 1e-12;
      if (far) {
        idx.push_back(q);
        break;
      }
    }
  }
  return idx;
}

// The fast path on the fine grid and its cross-check; false when it does not apply.
Result<bool> fastHub(ArmRun& run, const std::vector<double>& fine, arm::HubInversion& angle,
                     const ArmRunOptions& options) {
  ArmMetrics& m = run.metrics;
  if (options.method != ArmRunOptions::Method::kFast) {
    m.fallback_reason = "the general path was requested";
    return false;
  }
  auto e = arm::ResidueExpansion::make(run.model);
  if (!e) {
    m.fallback_reason = e.error().message;
    return false;
  }
  arm::FastHubOptions fo;
  fo.velocity_every = 2;  // θ̇ at the samples (the even points of the fine grid)
  auto f = arm::fastHubAngle(*e, run.tip, fine, fo);
  if (!f) return fail(f.error());
  if (!f->theta.allFinite() || !f->velocity.allFinite()) {
    m.fallback_reason = "the residue expansion gave a non-finite value for these parameters";
    return false;
  }
  angle.theta = f->theta;
  angle.velocity = f->velocity;
  angle.error_estimate = f->error_estimate;
  const auto N = static_cast<std::size_t>(run.t.size());
  run.hub_method.assign(N, 0);
  for (std::size_t k = 0; k < N; ++k) {
    run.hub_method[k] = f->near_switch[2 * k];
    (run.hub_method[k] ? m.switch_samples : m.series_samples) += 1;
  }
  m.method = "residue_series";
  m.series_terms = f->max_terms;
  m.series_tail_bound = f->max_tail;
  m.fast_error_estimate = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    m.fast_error_estimate =
        std::max(m.fast_error_estimate, f->error_estimate[2 * static_cast<Eigen::Index>(k)]);
  }
  m.fast_velocity_error = f->max_velocity_error;
  if (cancelled(options)) return armCancelled();
  progress(options, 0.3, "inverse");
  // The cross-check by Hosono's FT (θ only).
  const std::vector<Eigen::Index> idx = checkSamples(run, options);
  std::vector<double> tc;
  tc.reserve(idx.size());
  for (Eigen::Index k : idx) tc.push_back(run.t[k]);
  arm::HubInversionOptions o = iltOptions(run.project.ilt, options);
  o.velocity = false;
  auto c = invertChunked(run.model, run.tip, tc, o, options, 0.3, 0.85);
  if (!c) return fail(c.error());
  angle.removed = c->removed;
  angle.shift = c->shift;
  angle.k_reached = c->k_reached;
  angle.tolerance_met = c->tolerance_met;
  angle.max_error_estimate = c->max_error_estimate;
  m.hub_fast_vs_ilt_points = static_cast<int>(idx.size());
  m.hub_fast_vs_ilt = idx.empty() ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  for (std::size_t q = 0; q < idx.size(); ++q) {
    const auto j = static_cast<Eigen::Index>(q);
    m.hub_fast_vs_ilt = std::max(m.hub_fast_vs_ilt, std::abs(f->theta[2 * idx[q]] - c->theta[j]));
  }
  m.hub_fast_vs_ilt_ilt_error = c->max_error_estimate;
  return true;
}

// The checks, the model, the tip's trajectory and the sample grids: run.t (T) and the returned
// fine grid (T/2, for the FOH forward check).
Result<std::vector<double>> setUpArm(const io::Project& project, const ArmRunOptions& options,
                                     ArmRun& run) {
  if (project.kind != io::ProjectKind::kArm) {
    return fail(ErrorCode::kInvalidArgument, "runArm needs an arm project (kind \"arm\"), got \"" +
                                                 std::string(io::projectKindName(project.kind)) +
                                                 "\"");
  }
  if (auto r = project.arm.validate(); !r) return fail(r.error());
  if (options.threads < 1 || options.threads > 64) {
    return fail(ErrorCode::kInvalidArgument,
                "threads must be in [1, 64], got " + std::to_string(options.threads));
  }
  run.project = project.arm;
  run.name = project.name;
  const arm::ArmProject& p = run.project;
  progress(options, 0.0, "model");
  auto model = arm::BeamModel::make(p.arm);
  if (!model) return fail(model.error());
  run.model = *model;
  auto tip = arm::tipTrajectory(p.tip_motion, p.arm.l);
  if (!tip) return fail(tip.error());
  run.tip = *tip;
  run.modes = run.model.modes(p.ilt.modes);
  run.zeros = run.model.realZeros(p.ilt.removed_poles + 2);
  const double T = p.tip_motion.T;
  const double horizon = run.tip.end + p.tip_motion.settle_time;
  // A servo period as long as the move samples nothing of it (issue 18: T = 1e308 gave one
  // sample and exit 0): the move needs at least kMinMoveSamples samples.
  const double move = run.tip.end - run.tip.start;
  if (!(T * kMinMoveSamples <= move)) {
    return failAt(ErrorCode::kInvalidArgument, "tip_motion.T",
                  "tip_motion.T = " + formatNumber(T) + " s is too coarse for the tip's move of " +
                      formatNumber(move) + " s: at most " + formatNumber(move / kMinMoveSamples) +
                      " s (" + std::to_string(static_cast<int>(kMinMoveSamples)) +
                      " samples of the move)");
  }
  const double steps = std::ceil(horizon / T - 1e-9);
  if (!(steps < kMaxSamples)) {
    return failAt(ErrorCode::kInfeasible, "tip_motion.T",
                  "tip_motion.T = " + formatNumber(T) + " s gives " + formatNumber(steps + 1) +
                      " samples over " + formatNumber(horizon) + " s; at most 2e5 are allowed");
  }
  const auto N = static_cast<Eigen::Index>(steps);
  run.t.resize(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k) run.t[k] = static_cast<double>(k) * T;
  std::vector<double> fine(static_cast<std::size_t>(2 * N + 1));
  for (Eigen::Index j = 0; j <= 2 * N; ++j)
    fine[static_cast<std::size_t>(j)] = 0.5 * static_cast<double>(j) * T;
  return fine;
}

// The hub angle on the fine grid: the residue expansion where it applies, else Hosono's FT.
Result<arm::HubInversion> hubAngle(ArmRun& run, const std::vector<double>& fine,
                                   const ArmRunOptions& options) {
  arm::HubInversion a;
  auto fast = fastHub(run, fine, a, options);
  if (!fast) return fail(fast.error());
  if (*fast) return a;
  // The general path: θ on the fine grid (T/2, for the FOH forward check) and θ̇ on the even
  // samples (= the coarse grid), from one set of evaluations of Θ per time point.
  arm::HubInversionOptions o = iltOptions(run.project.ilt, options);
  o.velocity_every = 2;
  run.hub_method.assign((fine.size() - 1) / 2 + 1, 2);
  return invertChunked(run.model, run.tip, fine, o, options, 0.05, 0.9);
}

// The hub's series at the servo samples (the even fine samples) and the motor's.
void hubSeries(const arm::HubInversion& angle, ArmRun& run) {
  const Eigen::Index N = run.t.size() - 1;
  const double T = run.project.tip_motion.T;
  run.hub.resize(N + 1);
  run.hub_error_estimate.resize(N + 1);
  run.tip_target.resize(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k) {
    run.hub[k] = angle.theta[2 * k];
    run.hub_error_estimate[k] = angle.error_estimate[2 * k];
    run.tip_target[k] = run.tip.value(run.t[k]);
  }
  run.hub_vel.resize(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k) run.hub_vel[k] = angle.velocity[2 * k];
  run.hub_acc.resize(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k) {
    const Eigen::Index a = std::max<Eigen::Index>(0, k - 1), b = std::min(N, k + 1);
    run.hub_acc[k] =
        b > a ? (run.hub_vel[b] - run.hub_vel[a]) / (static_cast<double>(b - a) * T) : 0.0;
  }
  run.motor = run.project.arm.gear_ratio * run.hub;
}

// The tip on the modal model driven by the hub angle (tip_forward) and by the rigid input
// (tip_rigid), FOH on the fine grid.
Result<void> forwardCheck(const arm::HubInversion& angle, const std::vector<double>& fine,
                          ArmRun& run) {
  const Eigen::Index N = run.t.size() - 1;
  const double T = run.project.tip_motion.T;
  auto fwd = arm::modalTipResponse(run.model, run.modes, angle.theta, 0.5 * T);
  if (!fwd) return fail(fwd.error());
  Eigen::VectorXd rigid_in(2 * N + 1);
  for (Eigen::Index j = 0; j <= 2 * N; ++j)
    rigid_in[j] = run.tip.value(fine[static_cast<std::size_t>(j)]);
  auto rigid = arm::modalTipResponse(run.model, run.modes, rigid_in, 0.5 * T);
  if (!rigid) return fail(rigid.error());
  run.tip_forward.resize(N + 1);
  run.tip_rigid.resize(N + 1);
  for (Eigen::Index k = 0; k <= N; ++k) {
    run.tip_forward[k] = (*fwd)[2 * k];
    run.tip_rigid[k] = (*rigid)[2 * k];
  }
  return {};
}

}  // namespace

// Set up → the hub angle → its series → the forward check → metrics and warnings.
Result<ArmRun> runArm(const io::Project& project, const ArmRunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  ArmRun run;
  auto fine = setUpArm(project, options, run);
  if (!fine) return fail(fine.error());
  progress(options, 0.05, "model");
  if (cancelled(options)) return armCancelled();
  auto angle = hubAngle(run, *fine, options);
  if (!angle) return fail(angle.error());
  run.removed_poles = angle->removed;
  hubSeries(*angle, run);
  progress(options, 0.9, "forward");
  if (cancelled(options)) return armCancelled();
  if (auto f = forwardCheck(*angle, *fine, run); !f) return fail(f.error());
  progress(options, 0.95, "metrics");
  detail::armMetrics(*angle, run);
  run.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  progress(options, 1.0, "metrics");
  return run;
}

}  // namespace flexteach::pipeline
