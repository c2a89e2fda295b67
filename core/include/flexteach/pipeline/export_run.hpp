#pragma once
// Adapters from the pipeline's run results to the exporters' input (io/export), so that the CLI,
// the GUI's export dialog and the experiment log export the same numbers from the same run.

#include "flexteach/common/error.hpp"
#include "flexteach/io/export/export_data.hpp"
#include "flexteach/io/export/export_params.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_arm.hpp"
#include "flexteach/pipeline/run_belt.hpp"

namespace flexteach::pipeline {

// The signal of a belt run in rad at t = kT, with the metadata of `project` (name, hash):
//   u (kTaught):    run.compensated.u, the taught data (motor position reference); with method
//                   exact also its closed form F·r (compensation::ExactResponse), used only
//                   when it reproduces the samples to 1e-9·max(1, |D|) rad;
//   r (kObjective): run.objective.pos, with its exact piecewise-quadratic form and velocity.
// Every series of the run (SI) is attached for the .mat export. Errors: kInvalidArgument for
// kMotor (an arm signal: the belt's motor reference is u), or a run without samples.
Result<io::exporting::ExportData> beltExportData(const io::Project& project, const BeltRun& run,
                                                 io::exporting::SignalKind signal);

// The signal of an arm run in rad at t = kT (no closed form: resampling interpolates):
//   u (kTaught):    the hub angle θ with its velocity;
//   r (kObjective): the desired tip trajectory W_s/l;
//   motor (kMotor): the motor angle gear_ratio · θ with its velocity.
// Errors: kInvalidArgument for a run without samples.
Result<io::exporting::ExportData> armExportData(const io::Project& project, const ArmRun& run,
                                                io::exporting::SignalKind signal);

}  // namespace flexteach::pipeline
