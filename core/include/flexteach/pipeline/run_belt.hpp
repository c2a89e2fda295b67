#pragma once
// The belt pipeline: objective → model → compensation → simulation (two ways) → analysis.
// One call, one result object that the GUI, the CLI, the experiment log and the exporters all
// read, so every front end shows the same numbers.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/compensation/compensation_params.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::pipeline {

// Sampled series of one simulated run, all of length N (samples k = 0 … N−1 at t = kT).
struct BeltSeries {
  Eigen::VectorXd u;                                // rad, taught data sent to the servo (ZOH)
  Eigen::VectorXd motor_pos, motor_vel, motor_acc;  // rad, rad/s, rad/s²
  Eigen::VectorXd load_pos, load_vel, load_acc;     // rad, rad/s, rad/s²
  Eigen::VectorXd motor_torque;                     // N·m
  Eigen::VectorXd load_error;                       // rad, θ_L − D
};

struct BeltRun {
  io::BeltProject project;  // the inputs, as validated
  std::string name;
  trajectory::Trajectory objective;  // t, r, ṙ, r̈ and the exact form
  belt::BeltModel model;
  Eigen::VectorXd load_ideal;  // rad, H·r (what the compensated load should follow)
  BeltSeries compensated;      // with the project's compensation method
  BeltSeries uncompensated;    // u = r, for comparison
  analysis::BeltMetrics metrics;
  std::vector<Warning> warnings;
  double compute_seconds = 0.0;  // wall time of runBelt
  [[nodiscard]] const Eigen::VectorXd& t() const { return objective.t; }
};

// One chunk of the compensated run, samples k0 … k0 + count − 1, every pointer indexed k − k0 and
// valid only during the call: what `flexteach-cli belt --csv` writes (belt_csv.hpp).
struct BeltChunk {
  std::size_t k0 = 0, count = 0;
  const double *t = nullptr, *r_pos = nullptr, *r_vel = nullptr, *r_acc = nullptr;  // objective
  const double* u = nullptr;                                                        // taught data
  const double *motor_pos = nullptr, *motor_vel = nullptr, *motor_acc = nullptr;
  const double *load_pos = nullptr, *load_vel = nullptr, *load_acc = nullptr;
  const double* load_ideal = nullptr;    // H·r
  const double* motor_torque = nullptr;  // N·m, τ_M as the pass formed it (belt::servoTorque)
  const double* load_error = nullptr;    // rad, θ_L − D
};
// Called with the chunks in order, k0 = 0 first. A chunk with k0 = 0 after others means that the
// run starts over (a metrics-only run that must be repeated with series, below): the sink
// discards what it had. An error it returns ends the run with that error.
using BeltChunkSink = std::function<Result<void>(const BeltChunk&)>;

struct BeltRunOptions {
  std::optional<compensation::Method> method;  // overrides the project's method
  const std::atomic<bool>* cancel = nullptr;   // checked between stages: kCancelled
  // The full run (the default, what the GUI and CLI show) computes both; a caller that reads
  // neither can skip them (studies that run the pipeline many times). Everything else in the
  // run is the same bit for bit either way.
  // false: no u = r run; `uncompensated` stays empty and
  // metrics.residual_vibration_uncompensated is NaN.
  bool uncompensated = true;
  // false: no analytic simulation to cross-check the numeric one against;
  // metrics.numerical_vs_analytical_position and _velocity are NaN.
  bool analytic_check = true;
  // false (metrics only): the run is streamed in chunks of kBeltChunkSamples and only the
  // metrics and warnings are kept; objective.t/pos/vel/acc, load_ideal and both series stay
  // empty (objective.sample_count and metrics.samples are set). Memory is O(1) in N, except for
  // the discrete compensation methods (zoh, foh, tustin: u and the objective are stored), a
  // motion with more than compensation::kMaxSwitchesForChunks (32) acceleration or jerk switches
  // (a sequence of more than ~8 moves: stored), and a run that does not settle before its end
  // (repeated with series for the held-load check). The metrics
  // and warnings are the same bit for bit as with series (tests/core/pipeline).
  bool series = true;
  // Bytes the run may allocate (its estimate, estimateBeltRunBytes, is checked before anything
  // large is allocated); 0: the default, kDefaultMemoryFraction of the physical memory.
  double memory_budget_bytes = 0.0;
  // Given: each chunk of the compensated run goes to it as it is simulated (with series = false
  // a run of O(1) memory that still hands out every sample; chunks of kBeltChunkSamples).
  BeltChunkSink chunk_sink;
};

// Samples per chunk of a metrics-only run (a multiple of the exact recursion's reseed interval).
inline constexpr std::size_t kBeltChunkSamples = 16384;
// The default memory budget: this fraction of the machine's physical memory.
inline constexpr double kDefaultMemoryFraction = 0.5;

// The budget that options.memory_budget_bytes stands for (bytes).
double beltMemoryBudget(const BeltRunOptions& options);
// Peak bytes a run of `samples` samples allocates with these options (within ~10 % of the
// measured peak heap, bench/README.md: ~184 B per sample with series, O(1) without).
double estimateBeltRunBytes(std::size_t samples, const BeltRunOptions& options,
                            compensation::Method method);

// Errors: any input error (kInvalidArgument naming the field), kInfeasible (T >= the move, too
// many samples, or more memory than the budget: the message names motion.T, the horizon, the
// estimate and the budget; also when an allocation fails), kUnstable, kCancelled; never throws.
// Cost O(N), about 5× the bare ZOH recursion of the model per sample plus ~10 µs
// (bench/bench_belt.cpp, bench/README.md).
Result<BeltRun> runBelt(const io::Project& project, const BeltRunOptions& options = {});

}  // namespace flexteach::pipeline
