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

Result<std::optional<double>> settlingTime(const BeltRun& run, double tolerance) {
  const BeltSeries& c = run.compensated;
  const Eigen::Index n = c.u.size();
  const double D = run.objective.exact.finalPosition();
  // The stored series keep no stretch: θ_M − θ_L from the positions.
  const analysis::BeltSample end{c.load_pos[n - 1], c.motor_vel[n - 1], c.load_vel[n - 1],
                                 c.motor_pos[n - 1] - c.load_pos[n - 1], c.load_error[n - 1]};
  const double bound =
      analysis::settleBound(analysis::ResidualProjector::make(run.model), end, c.u[n - 1]);
  if (!analysis::needsHeldSettling(bound, tolerance)) {
    return lastCrossing(run.t(), c.load_error, tolerance);
  }
  auto held = analysis::heldForSettling(run.model, c.u, run.objective.T, D);
  if (!held) return fail(held.error());
  return lastCrossing(held->t, held->error, tolerance);
}

double peakRate(const Eigen::VectorXd& x, double T) {
  if (x.size() < 2) return 0.0;
  return (x.tail(x.size() - 1) - x.head(x.size() - 1)).cwiseAbs().maxCoeff() / T;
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
