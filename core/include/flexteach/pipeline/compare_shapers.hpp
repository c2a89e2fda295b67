#pragma once
// Input shaping against FlexTeach's feed-forward on the same belt drive (issue 9): ZV, ZVD, EI
// and MZV designed on the model's belt mode, the exact feed-forward u = F·r, and no
// compensation, all applied to the same objective and simulated on the same plant (the exact ZOH
// recursion). For each: when the reference stops changing, the load's settling time to a
// tolerance, the residual belt vibration, the peak motor torque, and the robustness band — the
// range of belt-stiffness error (K_L scaled by 1 + e, the shaper and F kept as designed) over
// which the residual vibration stays below `threshold_ratio` of the uncompensated one on the same
// plant.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"

namespace flexteach::pipeline {

struct ShaperComparisonParams {
  double tolerance = 1e-4;            // rad, settling tolerance of the load, > 0
  double robustness_range = 0.3;      // ± relative K_L error scanned, in (0, 0.9]
  int robustness_points = 31;         // grid points over the range (odd, so 0 is on it), 3 … 401
  double threshold_ratio = 0.05;      // of the uncompensated residual vibration, in (0, 1)
  double vibration_tolerance = 0.05;  // EI's V
  [[nodiscard]] Result<void> validate() const;
};

struct ShaperComparisonRow {
  std::string method;                      // "none", "feed-forward", "ZV", "ZVD", "EI", "MZV"
  double shaper_duration = 0.0;            // s, the shaper's length (0 for none and feed-forward)
  double reference_end = 0.0;              // s, when the reference u stops changing
  std::optional<double> settling_time;     // s, load within tolerance from then on; empty: never
  double residual_vibration = 0.0;         // rad, belt-mode envelope once u is constant
  double peak_torque = 0.0;                // N·m, max |τ_M|
  double band_low = 0.0, band_high = 0.0;  // relative K_L errors bounding the band around 0
  bool band_at_range_edge = false;         // the band reaches the scanned range
  std::vector<double> residuals;           // rad, residual vibration at each robustness error
};

struct ShaperComparison {
  double mode_hz = 0.0, mode_zeta = 0.0;  // the belt mode the shapers are designed on
  ShaperComparisonParams params;
  std::vector<ShaperComparisonRow> rows;  // none, feed-forward, then the shapers
  std::vector<double> errors;             // relative K_L errors of the robustness grid (increasing)
};

// Errors: those of runBelt's inputs, params invalid, a model without an oscillatory belt mode
// (kInvalidArgument: nothing to shape), and simulation errors.
Result<ShaperComparison> compareShapers(const io::Project& project,
                                        const ShaperComparisonParams& params = {});

nlohmann::json toJson(const ShaperComparison& comparison);

}  // namespace flexteach::pipeline
