#pragma once
// Resampling and scaling common to all formats: the signal on the controller's grid
// t_k = k·cycle, in the output unit, with its velocity and (unit counts) its rounded counts.
//
// Resampling (cycle ≠ T, to 1e-9 relative): the exact closed form when the signal has one,
// otherwise linear interpolation of the samples (stated as `resampling` in every file). The grid
// covers the signal's span [0, (N−1)T]; a last point beyond it (when the span is not a whole
// number of cycles) takes the closed form, or holds the last sample.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/export/counts.hpp"
#include "flexteach/io/export/export_data.hpp"
#include "flexteach/io/export/export_params.hpp"

namespace flexteach::io::exporting {

struct PreparedSignal {
  double source_T = 0.0;        // s, the signal's own period
  double cycle = 0.0;           // s, the output grid
  Eigen::VectorXd t;            // s, k·cycle
  Eigen::VectorXd value;        // output unit (counts: before rounding)
  Eigen::VectorXd velocity;     // output unit/s; empty when not asked for
  double scale = 1.0;           // output unit per rad, with the sign
  std::string resampling;       // "none", "exact" or "linear"
  std::string velocity_source;  // "exact", "series", "series_linear", "central_difference", "none"
  std::optional<RoundedCounts> counts;  // unit counts: rounded positions (see counts.hpp)
  std::vector<Warning> warnings;
  [[nodiscard]] Eigen::Index size() const { return value.size(); }
};

// Errors: those of data.validate() and params.validate(), kInvalidArgument for a cycle above the
// signal's span or giving more than 1e8 points, and those of roundCounts (INT32 overflow).
Result<PreparedSignal> prepareSignal(const ExportData& data, const ExportParams& params,
                                     double cycle, bool need_velocity, bool relative_counts);

// Samples x(kT) at the times t (s), by linear interpolation, held outside [0, (N−1)T].
Eigen::VectorXd resampleLinear(const Eigen::VectorXd& x, double T, const Eigen::VectorXd& t);

// Position and velocity (output unit, unit/s) at arbitrary times t_j, for PVT: exact closed form
// when present, else linear interpolation of positions and of the velocity series (or of
// central differences). `source` receives "exact", "series_linear" or "central_difference".
struct PvtPoints {
  Eigen::VectorXd t, position, velocity, segment_time;  // s, unit, unit/s, s (first row 0)
  std::string resampling, velocity_source;
};
Result<PvtPoints> pvtPoints(const ExportData& data, const ExportParams& params);

}  // namespace flexteach::io::exporting
