#pragma once
// A belt run's own cross-check (issue 18): a run is reported only when its figures are finite
// and its two independent simulations — the numeric (ZOH recursion of the state space) and the
// analytic (closed-form sums of the model's modes) — agree to their stated accuracy. Otherwise
// the figures are not the model's (rounding swamps them: a stiffness or γ far beyond what the
// servo period resolves, an acceleration phase shorter than one sample, a loop gain near zero)
// and the run fails with an error that names the likely field instead of a report that looks
// normal.
//
// Accuracy: the two agree to ~2e-12 rad on every shipped example (position) and to ≤ 3e-10 rad/s
// over γ = 5 … 1e5 rad/s on the paper's belt; the bound below is 1e-6 of the move's scale, six
// orders above that and far below anything a user would read as a result.

#include "flexteach/common/error.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {

inline constexpr double kCrossCheckRelativeTolerance = 1e-6;

// Errors: kNotConverged "the numeric and analytic simulations disagree by … (allowed …): <likely
// cause naming the field>" or "<metric> is not finite: <likely cause>". Metrics that the run's
// options left out (NaN by design) are not checked.
Result<void> checkBeltRun(const BeltRun& run, const BeltRunOptions& options);

// The input the run's rounding most likely comes from, named by its JSON path with its value and
// what would be reasonable ("drive.K_L = 1e+15 N·m/rad puts the belt resonance at … Hz, above the
// Nyquist frequency … Hz of motion.T = 0.00025 s"); "" when no input stands out.
std::string likelyCauseOfBadRun(const BeltRun& run);

}  // namespace flexteach::pipeline
