#pragma once
// Trapezoid vs S-curve (pipeline/compare_profiles.hpp) as the GUI shows it: the table, one row
// per profile and compensation with units, and the plots of both feed-forward runs.

#include "flexteach/pipeline/compare_profiles.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/comparison_table.hpp"

namespace flexteach::ui {

// Title "S-curve j_max = 1.679e+06 rad/s³ (one belt period per jerk phase); load settling to
// 0.0001 rad", rows in the core's order.
ComparisonTable profileTable(const pipeline::ProfileComparison& comparison);

// Panels over time t [s]: the objective's acceleration r̈ [rad/s²], the motor velocity θ̇_M
// [rad/s], the motor torque τ_M [N·m], the motor's velocity spike θ̇_M − θ̇_L [rad/s]; groups
// "trapezoid" and "scurve" (feed-forward, solid) and "trapezoid_none", "scurve_none" (no
// compensation, dashed, hidden at first).
PlotSpec profileComparePlot(const pipeline::ProfileComparison& comparison);

}  // namespace flexteach::ui
