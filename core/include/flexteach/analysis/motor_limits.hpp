#pragma once
// The motor limits a belt run is checked against (runBelt's warnings, tune's feasibility), and
// the parameter-error band of the robustness studies (robustness, compare-shapers): one rule
// each, so that the reports agree.

#include <optional>
#include <vector>

#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/trajectory/motion_params.hpp"

namespace flexteach::analysis {

enum class MotorQuantity { kVelocity, kAcceleration, kTorque };

// One broken limit. value: the peak compared with the limit — for velocity and acceleration the
// larger of the taught data's and the simulated motor's (`taught`, `simulated`), for the torque
// the simulated motor's (taught = simulated = value). SI units: rad/s, rad/s², N·m.
struct MotorLimitViolation {
  MotorQuantity quantity = MotorQuantity::kVelocity;
  double value = 0.0, limit = 0.0;
  double taught = 0.0, simulated = 0.0;
};

// The limits `metrics` exceeds (value > limit, strictly; an absent limit is not checked), in the
// order velocity, acceleration, torque.
std::vector<MotorLimitViolation> checkMotorLimits(const trajectory::MotorLimits& limits,
                                                  const BeltMetrics& metrics);

// The band of relative parameter errors around the nominal plant over which a reference stays
// within: residual <= ratio × uncompensated residual on the same plant.
struct ErrorBand {
  double low = 0.0, high = 0.0;                    // relative errors
  bool low_at_edge = false, high_at_edge = false;  // the band reaches the scanned range
};
enum class BandEdge {
  kGridPoint,     // the outermost grid points within
  kInterpolated,  // where ratio × uncompensated − residual crosses 0, linearly between points
};
// errors ascending (the grid), residual and uncompensated the same size (non-empty). The
// nominal point is the error nearest 0 (the first such); empty when it is not within. A band
// edge at the end of the grid is that grid point (at_edge set).
std::optional<ErrorBand> errorBand(const std::vector<double>& errors,
                                   const std::vector<double>& residual,
                                   const std::vector<double>& uncompensated, double ratio,
                                   BandEdge edge);

}  // namespace flexteach::analysis
