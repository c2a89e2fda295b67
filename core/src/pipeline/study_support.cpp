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
  const double u_hold = c.u[n - 1];
  // What the load can still do after the run: the belt mode's envelope, the offset and stretch.
  const Eigen::Vector4d x(c.motor_pos[n - 1] - u_hold, c.motor_vel[n - 1],
                          c.load_pos[n - 1] - u_hold, c.load_vel[n - 1]);
  const double bound = analysis::residualEnvelope(run.model, x) + std::abs(c.load_error[n - 1]) +
                       std::abs(c.motor_pos[n - 1] - c.load_pos[n - 1]);
  if (bound <= 0.5 * tolerance) return lastCrossing(run.t(), c.load_error, tolerance);
  auto held = analysis::heldLoadError(run.model, c.u, run.objective.T, D, kSettleHorizon);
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

Result<PlantMetrics> metricsOnPlant(const BeltRun& run, const belt::BeltParams& plant) {
  auto model = belt::makeBeltModel(plant);
  if (!model) return fail(model.error());
  const trajectory::Trajectory& r = run.objective;
  const Eigen::VectorXd& u = run.compensated.u;
  const double T = r.T;
  const double D = r.exact.finalPosition();
  const Eigen::Index n = u.size();
  const auto n_motion = static_cast<Eigen::Index>(std::min<std::size_t>(r.motion_samples, n - 1));
  const auto& cp = run.project.compensation;
  PlantMetrics out;
  {
    auto resp = simulation::simulateNumeric(*model, u, T);
    if (!resp) return fail(resp.error());
    const Eigen::Index hold = analysis::holdIndex(u, D);
    const double u_hold = u[n - 1];
    const double load = resp->load_pos[hold] - u_hold;
    out.residual_vibration = analysis::residualEnvelope(
        *model, Eigen::Vector4d(load + resp->stretch[hold], resp->motor_vel[hold], load,
                                resp->load_vel[hold]));
    out.final_error = resp->load_pos[n - 1] - D;
    out.spike_height = spikeHeight(analysis::findSpikes(r.t, resp->stretch_rate, r.switches(),
                                                        cp.spike_window_gamma / cp.gamma));
    const Eigen::VectorXd torque =
        plant.Kp * plant.Kv * ((u - resp->load_pos) - resp->stretch) - plant.Kv * resp->motor_vel;
    out.peak_torque = torque.cwiseAbs().maxCoeff();
  }
  auto plain = simulation::simulateNumeric(*model, r.pos, T);
  if (!plain) return fail(plain.error());
  const double load = plain->load_pos[n_motion] - D;
  out.residual_vibration_uncompensated = analysis::residualEnvelope(
      *model, Eigen::Vector4d(load + plain->stretch[n_motion], plain->motor_vel[n_motion], load,
                              plain->load_vel[n_motion]));
  return out;
}

}  // namespace flexteach::pipeline::detail
