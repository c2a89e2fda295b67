#pragma once
#include <optional>
// What the Tune γ and Robustness dialogs show, built from the core's study results: the plots
// (as PlotSpecs for the one plot component) and the summaries. Pure functions, no widgets.
//
// Tune: one panel per trade-off curve against γ (log axis): settling time, peak torque (and the
// torque rate when limited), peak velocity and acceleration of the taught data and the motor,
// spike height; every limit drawn as a dashed line, the recommended γ and the project's γ marked.
// Robustness: residual vibration (log axis) against the model error with the threshold
// (a fraction of the uncompensated residual), final error and spike height; a second parameter
// of the grid gives one curve per value. Monte Carlo: the distribution of the residual vibration
// (fraction of plants at or below a residual, log axis).

#include <QString>

#include "flexteach/pipeline/robustness.hpp"
#include "flexteach/pipeline/tune_gamma.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

// `project_gamma`: the project's γ now [rad/s]. When it is no longer the γ the study started
// from (the recommendation was applied, or γ was edited), the markers say so instead of
// calling the old value the project's.
PlotSpec tunePlotSpec(const pipeline::TuneResult& result,
                      std::optional<double> project_gamma = std::nullopt);
// With `max`: the largest a_max and v_max that still fit at the recommended γ.
QString tuneSummary(const pipeline::TuneResult& result,
                    const pipeline::MaxLimitsResult* max = nullptr);

PlotSpec robustnessPlotSpec(const pipeline::RobustnessResult& result);
PlotSpec monteCarloPlotSpec(const pipeline::RobustnessResult& result);  // empty without samples
QString robustnessSummary(const pipeline::RobustnessResult& result);

}  // namespace flexteach::ui
