#pragma once
// Input shaping vs feed-forward (pipeline/compare_shapers.hpp) as the table the GUI shows: one
// row per method, every figure with its unit.

#include "flexteach/pipeline/compare_shapers.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/comparison_table.hpp"

namespace flexteach::ui {

// Title "Belt mode 389.27 Hz, ζ 0.0202; load settling to 0.0001 rad; …", one row per method.
ComparisonTable shaperTable(const pipeline::ShaperComparison& comparison);

// The robustness curves: residual vibration (log axis) against the K_L error for every method,
// with the band threshold (threshold_ratio × the uncompensated residual on the same plant).
PlotSpec shaperRobustnessPlot(const pipeline::ShaperComparison& comparison);

}  // namespace flexteach::ui
