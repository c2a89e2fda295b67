#pragma once
// What Experiments → Frequency Response of Selected Run shows of an FrfAnalysis: the Bode plot
// (measured motor and load FRF with coherence, the project's model and the fitted model
// overlaid, resonance and anti-resonance of the fit marked), the table of fitted parameters with
// their 95 % intervals and the modal figures, and the summary. Pure functions.

#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "flexteach/identification/fit_frf.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"
#include "flexteach/ui/presenters/bode_view_model.hpp"

namespace flexteach::ui {

struct FrfAnalysis {
  pipeline::FrfMeasurement measurement;
  std::optional<identification::FitFrfResult> fit;  // empty when the fit failed
  std::string fit_error;                            // why, then
  io::BeltProject project;                          // the model it was compared with
};

struct FrfTableRow {
  QString quantity, project, fitted, interval, unit;
};

// The measured channels (motor, load: shown; ratio: hidden until chosen in the legend) with
// their coherence, the project's ZOH model and the fitted model at the measured lines.
Result<BodeData> frfBodeData(const FrfAnalysis& analysis);
std::vector<FrfTableRow> frfTableRows(const FrfAnalysis& analysis);
QString frfSummary(const FrfAnalysis& analysis);

}  // namespace flexteach::ui
