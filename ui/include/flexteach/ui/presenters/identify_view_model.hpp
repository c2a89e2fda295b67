#pragma once
// What the Identify Model dialog shows of a pipeline::ModelIdentification: the fit plot (one
// panel per measured channel, measured vs the identified model, and the residuals) and the
// summary line. Pure functions, no widgets.

#include <QString>

#include "flexteach/pipeline/identify_model.hpp"
#include "flexteach/ui/plot/plot_spec.hpp"

namespace flexteach::ui {

PlotSpec identifyPlotSpec(const pipeline::ModelIdentification& result);
QString identifySummary(const pipeline::ModelIdentification& result);

}  // namespace flexteach::ui
