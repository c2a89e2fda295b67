#pragma once
// What the arm preview shows, built from one pipeline::ArmRun: tip (target, forward-simulated,
// rigid input), hub and motor angles, hub velocity and acceleration, tip error; and the metrics.

#include "flexteach/ui/presenters/arm_support.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"

namespace flexteach::ui {

PlotSpec armPlotSpec(const pipeline::ArmRun& run);
MetricsReport armMetricsReport(const pipeline::ArmRun& run);
// What the last run's hub inversion used, for the Parameters dock's ILT section (issue 23: the
// fields are Hosono's settings; the default fast path uses them only for its cross-check).
QString armMethodNote(const pipeline::ArmRun& run);

}  // namespace flexteach::ui
