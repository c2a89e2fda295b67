#pragma once
// Internal: what the batch studies (tune, robustness) share: the settling time of a run to any
// tolerance, peaks, the thread count, and the metrics of a run's taught data on another plant.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "belt_pass.hpp"
#include "flexteach/analysis/belt_accumulator.hpp"
#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/belt/belt_params.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline::detail {

// H = γ⁴/(s+γ)⁴ settles to 1e-9 of its step within 30/γ: the minimum settle_time of the runs a
// γ study (tune, multi-axis inertia) makes.
inline constexpr double kSettleGammas = 30.0;

// Threads for a study: `requested`, or every core when 0.
int studyThreads(int requested);

// Settling time of the compensated load to `tolerance` (rad), from t = 0: the last crossing of
// |θ_L − D| = tolerance, interpolated linearly between samples so that it varies continuously
// with the parameters (a sample-quantised time would make ties). u is held for
// analysis::kSettleHorizon after the run when the run is too short to tell (the rule of runBelt:
// analysis::needsHeldSettling). Empty: not settled by then. The run must have its series.
Result<std::optional<double>> settlingTime(const BeltRun& run, double tolerance);

// The same settling time, and the peak torque rate max |Δτ_M|/T, taken as a run's chunks go by
// (BeltRunOptions::chunk_sink), so that a study needs no stored series (issue 22): it keeps the
// last crossing, the end state and u (8 bytes a sample, for the held check). settlingTime(run)
// feeds a stored run's series through it, so both give the same figures bit for bit.
class RunTracker {
 public:
  explicit RunTracker(double tolerance) : tol_(tolerance) {}
  void add(const BeltChunk& c);  // the chunks in order; k0 = 0 starts over
  // D: the final position (rad), for the held check.
  [[nodiscard]] Result<std::optional<double>> settlingTime(const belt::BeltModel& model, double T,
                                                           double D) const;
  [[nodiscard]] double peakTorqueRate(double T) const { return n_ < 2 ? 0.0 : max_dtau_ / T; }

 private:
  double tol_;
  Eigen::Index n_ = 0;
  double t0_ = 0.0;
  // The last sample outside the tolerance (index, time, |e|) and the one after it.
  Eigen::Index out_ = -1;
  double t_out_ = 0.0, a_ = 0.0, t_next_ = 0.0, b_ = 0.0;
  analysis::BeltSample end_;
  std::vector<double> u_;
  double prev_tau_ = 0.0, max_dtau_ = 0.0;
};

double spikeHeight(const std::vector<analysis::Spike>& spikes);  // max |peak|, 0 when none

// A run's taught data (designed on the run's model) applied to `plant`: the figures runBelt
// reports, by the same computation (runBelt's fused pass feeding the metrics accumulator, on
// chunk buffers: O(1) memory beyond the run's series), so that plant == run's drive reproduces
// run.metrics bit for bit. The run must have its series (objective.pos, compensated.u,
// load_ideal).
// The input u (rad, all samples stored) simulated from rest on the stepper's plant by runBelt's
// pass on chunk buffers, each chunk fed to `measured` (measured.addPlain when `plain`): the
// figures of a stored input without its series. With `maxima` (the objective and H·r, same
// samples) the pass also takes runBelt's maxima (pass.max_torque, …); without, pass's maxima stay
// 0. Errors: kInvalidArgument when u is not finite.
struct PassReference {
  const double *r_pos = nullptr, *ideal = nullptr;
};
Result<void> measureInput(const simulation::NumericStepper& stepper, const belt::BeltParams& plant,
                          double D, const Eigen::VectorXd& u, const PassReference* maxima,
                          analysis::BeltMetricsAccumulator& measured, bool plain, Pass& pass);

struct PlantMetrics {
  double residual_vibration = 0.0;                // rad, compensated, on the plant
  double residual_vibration_uncompensated = 0.0;  // rad, u = r on the plant
  double final_error = 0.0;                       // rad, θ_L − D at the end of the run
  double spike_height = 0.0;                      // rad/s
  double peak_torque = 0.0;                       // N·m
};
Result<PlantMetrics> metricsOnPlant(const BeltRun& run, const belt::BeltParams& plant);

}  // namespace flexteach::pipeline::detail
