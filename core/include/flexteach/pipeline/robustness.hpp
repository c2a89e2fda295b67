#pragma once
// Robustness of the feed-forward to model errors (issue 9): the taught data is designed on the
// project's model, then applied to plants whose K_L, J_L, D_L, J_M (and Kp, Kv) differ from the
// model by a relative error e (the plant has p·(1 + e)). For each plant: the residual belt
// vibration once u is constant, the final error, the spike height and the peak torque, computed
// exactly as runBelt computes them, so that zero error reproduces the nominal run's metrics bit
// for bit. Grid over one or two parameters, or Monte Carlo over several (uniform errors in
// ±spread, std::mt19937_64 seeded: the same seed gives the same samples on any thread count).
// The tolerance band is the interval of errors around 0 (one-parameter grid) over which the
// residual vibration stays below threshold_ratio × the uncompensated residual on the same plant,
// its ends interpolated linearly between grid points.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"

namespace flexteach::pipeline {

enum class PlantParam { kKL, kJL, kDL, kJM, kKp, kKv };
std::string_view plantParamName(PlantParam p);  // "K_L", "J_L", "D_L", "J_M", "Kp", "Kv"
Result<PlantParam> parsePlantParam(std::string_view name);
inline constexpr PlantParam kAllPlantParams[] = {PlantParam::kKL, PlantParam::kJL, PlantParam::kDL,
                                                 PlantParam::kJM, PlantParam::kKp, PlantParam::kKv};

struct RobustnessParams {
  std::vector<PlantParam> grid = {PlantParam::kKL};  // 0, 1 or 2 parameters for the grid
  double range_low = -0.2, range_high = 0.2;         // relative errors, each in (−0.9, 10]
  int points = 41;                                   // per grid axis, 3 … 401 (… 101 for 2)
  int monte_carlo = 0;                               // samples; 0: none, up to 100000
  std::vector<PlantParam> monte_carlo_params = {PlantParam::kKL, PlantParam::kJL, PlantParam::kDL,
                                                PlantParam::kJM};
  double spread = 0.1;            // Monte Carlo: uniform relative errors in ±spread, (0, 0.9]
  std::uint64_t seed = 1;         // Monte Carlo seed
  double threshold_ratio = 0.05;  // of the uncompensated residual on the same plant, (0, 1)
  int threads = 0;                // 0: all cores
  [[nodiscard]] Result<void> validate() const;  // kInvalidArgument naming the field
};

struct RobustnessSample {
  std::vector<double> errors;       // relative, one per parameter of its grid / Monte Carlo list
  double residual_vibration = 0.0;  // rad
  double residual_vibration_uncompensated = 0.0;  // rad
  double final_error = 0.0;                       // rad
  double spike_height = 0.0;                      // rad/s
  double peak_torque = 0.0;                       // N·m
  [[nodiscard]] bool within(double threshold_ratio) const {
    return residual_vibration <= threshold_ratio * residual_vibration_uncompensated;
  }
};

struct Band {
  std::optional<double> low, high;  // relative errors; empty: not even the nominal plant passes
  bool low_at_edge = false, high_at_edge = false;  // the band reaches the scanned range
};

struct Percentiles {
  double p50 = 0.0, p95 = 0.0, max = 0.0;
};

struct RobustnessResult {
  RobustnessParams params;
  // final_error is the load's error θ_L − D at the run's last sample, end_time [s]: the move
  // plus motion.settle_time [s]. On a plant other than the model the feed-forward no longer
  // cancels the servo loop's aperiodic (real-pole) response, so the load is still creeping
  // towards D there while the belt mode (residual_vibration) is at rest: the final error falls
  // with a longer settle_time (paper belt, J_L +20 %: 8.8e-4 rad at 0.3 s, 1.6e-8 at 1 s).
  double end_time = 0.0;
  double settle_time = 0.0;
  RobustnessSample nominal;            // zero error
  std::vector<RobustnessSample> grid;  // 1-D: increasing error; 2-D: row-major (first, second)
  std::optional<Band> band;            // one-parameter grid only
  std::vector<RobustnessSample> monte_carlo;
  Percentiles mc_residual, mc_final_error, mc_spike;  // of |·| over the Monte Carlo samples
  double mc_fraction_within = 0.0;                    // of samples within the threshold
};

// Errors: runBelt's input errors, params invalid, a perturbed plant that is unstable
// (kUnstable, naming the errors), kCancelled.
Result<RobustnessResult> robustness(const io::Project& project, const RobustnessParams& params,
                                    const StudyProgress& progress = {},
                                    const std::atomic<bool>* cancel = nullptr);

nlohmann::json toJson(const RobustnessResult& result);

}  // namespace flexteach::pipeline
