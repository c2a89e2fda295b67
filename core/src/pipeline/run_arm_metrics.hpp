#pragma once
// Internal to runArm (run_arm.cpp): the run's metrics and warnings once its series are set.

#include "flexteach/arm/hub_inversion.hpp"
#include "flexteach/pipeline/run_arm.hpp"

namespace flexteach::pipeline::detail {

// The inversion's figures (ilt_*), the warnings about its accuracy and the model, then the
// metrics of the series (hub and motor ranges, actuation, residual vibration) and their warnings.
void armMetrics(const arm::HubInversion& angle, ArmRun& run);

}  // namespace flexteach::pipeline::detail
