#pragma once
// A multi-axis run (pipeline/run_multi.hpp) as the main window shows it: the plots with one
// legend group per axis, and the metrics (common move, per axis, the load-inertia study).

#include <QStringList>

#include "flexteach/pipeline/run_multi.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"

namespace flexteach::ui {

// Panels over the common time line t [s] (each axis shifted by its time_offset): taught data u
// [rad] (arm axes: the hub angle θ), load error θ_L − D [rad], motor torque τ_M [N·m] and motor
// spike θ̇_M − θ̇_L [rad/s] (belt axes). One legend group per axis, named after it.
PlotSpec multiPlotSpec(const pipeline::MultiRun& run);

// Sections "Synchronisation" (common move time, slowest axis, stretch factors), one per axis
// (kind, move, residual vibration, peak torque, settling, limits) and "Load inertia <axis>"
// for tabled axes (J_L range, worst residual and where, safe γ).
MetricsReport multiMetricsReport(const pipeline::MultiRun& run);

// "base (belt)", "wrist (arm)", … for the axis chooser.
QStringList axisLabels(const io::Project& project);

}  // namespace flexteach::ui
