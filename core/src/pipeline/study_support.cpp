#include "study_support.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline::detail {

namespace {

// Last crossing of |e| = tol on (t, e), linearly interpolated; empty when |e| > tol at the end.
std::optional<double> lastCrossing(const Eigen::VectorXd& t, const Eigen::VectorXd& e, double tol) {
  const Eigen::Index n = e.size();
  if (std::abs(e[n - 1]) > tol) return std::nullopt;
  Eigen::Index k = n - 1;
  while (k > 0 && std::abs(e[k - 1]) <= tol) --k;
  if (k == 0) return t[0];
  const double a = std::abs(e[k - 1]), b = std::abs(e[k]);
  return t[k - 1] + (t[k] - t[k - 1]) * (a - tol) / (a - b);
}

}  // namespace

int studyThreads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

void RunTracker::add(const BeltChunk& c) {
  if (c.k0 == 0) *this = RunTracker(tol_);
  for (std::size_t i = 0; i < c.count; ++i, ++n_) {
    const double e = std::abs(c.load_error[i]);
    if (n_ == 0) t0_ = c.t[i];
    if (e > tol_) {
      out_ = n_;
      t_out_ = c.t[i];
      a_ = e;
    } else if (out_ == n_ - 1) {
      t_next_ = c.t[i];
      b_ = e;
    }
    if (n_ > 0) max_dtau_ = std::max(max_dtau_, std::abs(c.motor_torque[i] - prev_tau_));
    prev_tau_ = c.motor_torque[i];
    u_.push_back(c.u[i]);
  }
  if (c.count > 0) {
    const std::size_t l = c.count - 1;
    // The stored series keep no stretch: θ_M − θ_L from the positions.
    end_ = {c.load_pos[l], c.motor_vel[l], c.load_vel[l], c.motor_pos[l] - c.load_pos[l],
            c.load_error[l]};
  }
}

Result<std::optional<double>> RunTracker::settlingTime(const belt::BeltModel& model, double T,
                                                       double D) const {
  const Eigen::Map<const Eigen::VectorXd> u(u_.data(), static_cast<Eigen::Index>(u_.size()));
  const double bound =
      analysis::settleBound(analysis::ResidualProjector::make(model), end_, u_.back());
  if (analysis::needsHeldSettling(bound, tol_)) {
    auto held = analysis::heldForSettling(model, u, T, D);
    if (!held) return fail(held.error());
    return lastCrossing(held->t, held->error, tol_);
  }
  // lastCrossing on the series as they went by.
  if (out_ == n_ - 1) return std::nullopt;
  if (out_ < 0) return t0_;
  return t_out_ + (t_next_ - t_out_) * (a_ - tol_) / (a_ - b_);
}

Result<std::optional<double>> settlingTime(const BeltRun& run, double tolerance) {
  const BeltSeries& c = run.compensated;
  BeltChunk all;
  all.count = static_cast<std::size_t>(c.u.size());
  all.t = run.t().data();
  all.u = c.u.data();
  all.motor_pos = c.motor_pos.data();
  all.motor_vel = c.motor_vel.data();
  all.load_pos = c.load_pos.data();
  all.load_vel = c.load_vel.data();
  all.motor_torque = c.motor_torque.data();
  all.load_error = c.load_error.data();
  RunTracker tracker(tolerance);
  tracker.add(all);
  return tracker.settlingTime(run.model, run.objective.T, run.objective.exact.finalPosition());
}

double spikeHeight(const std::vector<analysis::Spike>& spikes) {
  double h = 0.0;
  for (const auto& s : spikes) h = std::max(h, std::abs(s.peak));
  return h;
}

Result<void> measureInput(const simulation::NumericStepper& stepper, const belt::BeltParams& plant,
                          double D, const Eigen::VectorXd& u, const PassReference* maxima,
                          analysis::BeltMetricsAccumulator& measured, bool plain, Pass& pass) {
  const Eigen::Index n = u.size();
  const Eigen::Index chunk = std::min(n, static_cast<Eigen::Index>(kBeltChunkSamples));
  Eigen::MatrixXd scratch(chunk, 10);
  const auto col = [&](Eigen::Index j) { return scratch.col(j).data(); };
  const ChunkSeries s{col(0), col(1), col(2), col(3), col(4),
                      col(5), col(6), col(7), col(8), col(9)};
  for (Eigen::Index k0 = 0; k0 < n; k0 += chunk) {
    const Eigen::Index count = std::min(n, k0 + chunk) - k0;
    const double* uk = u.data() + k0;
    if (maxima) {
      pass.r_pos = maxima->r_pos + k0;
      pass.ideal = maxima->ideal + k0;
      simulateChunk<true, false>(stepper, plant, D, count, uk, s, pass);
    } else {
      simulateChunk<false, false>(stepper, plant, D, count, uk, s, pass);
    }
    if (plain) {
      measured.addPlain(k0, count, s.view());
    } else {
      measured.add(k0, count, uk, s.view(), nullptr);
    }
  }
  if (!pass.finite) {
    return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
  }
  return {};
}

Result<PlantMetrics> metricsOnPlant(const BeltRun& run, const belt::BeltParams& plant) {
  auto model = belt::makeBeltModel(plant);
  if (!model) return fail(model.error());
  const trajectory::Trajectory& r = run.objective;
  auto stepper = simulation::NumericStepper::make(*model, r.T);
  if (!stepper) return fail(stepper.error());
  const Eigen::VectorXd& u = run.compensated.u;
  const double D = r.exact.finalPosition();
  const Eigen::Index n = u.size();
  const auto& cp = run.project.compensation;
  analysis::BeltMetricsAccumulator measured({u[n - 1],
                                             D,
                                             r.T,
                                             n,
                                             r.motion_samples,
                                             r.switches(),
                                             cp.spike_window_gamma / cp.gamma,
                                             false,
                                             {}});
  // runBelt's two runs: the compensated one (with its maxima) and the uncompensated one (u = r).
  Pass pass, plain;
  const PassReference reference{r.pos.data(), run.load_ideal.data()};
  if (auto ok = measureInput(*stepper, plant, D, u, &reference, measured, false, pass); !ok) {
    return fail(ok.error());
  }
  if (auto ok = measureInput(*stepper, plant, D, r.pos, nullptr, measured, true, plain); !ok) {
    return fail(ok.error());
  }
  const analysis::ResidualProjector residual = analysis::ResidualProjector::make(*model);
  PlantMetrics out;
  out.residual_vibration =
      residual.envelope(analysis::stateRelativeTo(measured.atHold(), u[n - 1]));
  out.final_error = measured.atEnd().load_error;
  out.spike_height = spikeHeight(measured.spikes());
  out.peak_torque = pass.max_torque;
  out.residual_vibration_uncompensated =
      residual.envelope(analysis::stateRelativeTo(measured.plainAtMotionEnd(), D));
  return out;
}

}  // namespace flexteach::pipeline::detail
