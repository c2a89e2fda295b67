#pragma once
// What Run → Excitation… shows of a pipeline::ExcitationRun: the signal (taught data u minus the
// start position, and the simulated motor and load), its amplitude spectrum on log axes, the
// achieved peaks against the motor limits with the binding one, and the summary. Pure functions.

#include <optional>
#include <vector>

#include <QString>

#include "flexteach/pipeline/excitation_run.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

struct ExcitationLimitRow {
  QString quantity;  // "commanded velocity"
  QString unit;      // "rad/s"
  double peak = 0.0;
  std::optional<double> limit;  // motion.motor_limits; empty when not given
  double ratio = 0.0;           // peak / limit (0 without a limit)
  bool binding = false;         // this limit set the amplitude
};

PlotSpec excitationSignalSpec(const pipeline::ExcitationRun& run);
PlotSpec excitationSpectrumSpec(const pipeline::ExcitationRun& run);
std::vector<ExcitationLimitRow> excitationLimitRows(const pipeline::ExcitationRun& run);
QString excitationSummary(const pipeline::ExcitationRun& run);

}  // namespace flexteach::ui
