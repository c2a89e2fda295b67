#pragma once
// The arm preview's result type: the arm pipeline's run.

#include "flexteach/pipeline/run_arm.hpp"

namespace flexteach::ui {

using ArmRunResult = pipeline::ArmRun;

}  // namespace flexteach::ui
