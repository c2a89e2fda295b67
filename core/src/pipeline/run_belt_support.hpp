#pragma once
// Internal to runBelt (run_belt.cpp): the taught data of the discrete methods, the warnings, and
// the memory estimate's pieces.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/compensation/compensator.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline::detail {

// The taught data for the chosen method, and max|u − u_exact| for the discrete ones.
struct Taught {
  Eigen::VectorXd u;
  double max_abs_vel = 0.0, max_abs_acc = 0.0;
  std::optional<double> vs_exact;
};

// `exact` is exactTaughtData(f, r) (computed by the caller together with H·r), unused for
// method none. r must be sampled.
Result<Taught> taughtData(const compensation::Compensator& f, const trajectory::Trajectory& r,
                          compensation::Method method, compensation::TaughtData* exact);

// The warnings of a finished run (run.metrics set): limits, settling, Nyquist, motor target.
// hold: the hold index; settle_horizon: s, how long u was held for the settling check.
void beltWarnings(const io::Project& project, BeltRun& run, std::size_t hold,
                  double settle_horizon);

// kInfeasible when `bytes` exceed the budget: names motion.T, the horizon (the run's duration
// of `samples` samples), the estimate and the budget.
Result<void> checkMemoryBudget(double bytes, const BeltRunOptions& options, double T,
                               std::size_t samples, const char* what);

// Bytes a held-load check of a run of `samples` samples extended by `extra` allocates.
double heldCheckBytes(std::size_t samples, std::size_t extra);

}  // namespace flexteach::pipeline::detail
