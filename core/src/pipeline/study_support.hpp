#pragma once
// Internal: what the batch studies (tune, robustness) share: the settling time of a run to any
// tolerance, peaks, the thread count, and the metrics of a run's taught data on another plant.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/belt/belt_params.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline::detail {

// s: how long runBelt and the studies hold u after a run that is too short to tell whether the
// load has settled.
inline constexpr double kSettleHorizon = 5.0;

// H = γ⁴/(s+γ)⁴ settles to 1e-9 of its step within 30/γ: the minimum settle_time of the runs a
// γ study (tune, multi-axis inertia) makes.
inline constexpr double kSettleGammas = 30.0;

// Threads for a study: `requested`, or every core when 0.
int studyThreads(int requested);

// Settling time of the compensated load to `tolerance` (rad), from t = 0: the last crossing of
// |θ_L − D| = tolerance, interpolated linearly between samples so that it varies continuously
// with the parameters (a sample-quantised time would make ties). u is held for up to kSettleHorizon
// after the run when the run is too short to tell (as runBelt does). Empty: not settled by then.
Result<std::optional<double>> settlingTime(const BeltRun& run, double tolerance);

double peakRate(const Eigen::VectorXd& x, double T);             // max |x_{k+1} − x_k| / T
double spikeHeight(const std::vector<analysis::Spike>& spikes);  // max |peak|, 0 when none

// A run's taught data (designed on the run's model) applied to `plant`: the figures runBelt
// reports, computed the same way, so that plant == run's drive reproduces run.metrics exactly.
struct PlantMetrics {
  double residual_vibration = 0.0;                // rad, compensated, on the plant
  double residual_vibration_uncompensated = 0.0;  // rad, u = r on the plant
  double final_error = 0.0;                       // rad, θ_L − D at the end of the run
  double spike_height = 0.0;                      // rad/s
  double peak_torque = 0.0;                       // N·m
};
Result<PlantMetrics> metricsOnPlant(const BeltRun& run, const belt::BeltParams& plant);

}  // namespace flexteach::pipeline::detail
