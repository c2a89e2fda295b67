#pragma once
// What the arm preview shows, built from one pipeline::ArmRun: tip (target, forward-simulated,
// rigid input), hub and motor angles, hub velocity and acceleration, tip error; and the metrics.

#include "flexteach/ui/presenters/arm_support.hpp"
#include "flexteach/ui/presenters/belt_view_model.hpp"

namespace flexteach::ui {

PlotSpec armPlotSpec(const pipeline::ArmRun& run);
MetricsReport armMetricsReport(const pipeline::ArmRun& run);

}  // namespace flexteach::ui
