#pragma once
// The experiment log's records as the preview needs them: a pipeline run as a RunRecord, and a
// stored run with its latest measurement as curves over the live run (PlotOverlay). Pure
// functions of their inputs, called on the experiments presenter's worker.

#include <cstdint>
#include <memory>
#include <vector>

#include <QString>

#include "flexteach/common/error.hpp"
#include "flexteach/storage/records.hpp"
#include "flexteach/ui/presenters/experiments_presenter.hpp"

namespace flexteach::storage {
class ExperimentLog;
}
namespace flexteach::pipeline {
struct MeasurementComparison;
}

namespace flexteach::ui {

// The record `log add` would store for this run: its project as run (RunOutcome::project) and
// the belt or arm run. kInvalidArgument when the outcome has no project or no belt/arm run.
Result<storage::RunRecord> runRecord(const RunOutcome& outcome);

struct OverlayBundle {
  std::vector<PlotOverlay> overlays;
  QString comparison;  // measured vs simulated, one line per channel; "" without measurement
};

// Each run's motor and load curves (position, velocity, load error), and its latest measurement
// (position). Errors: those of ExperimentLog::loadRun / loadMeasurement (no such run, corrupt).
Result<OverlayBundle> loadOverlays(storage::ExperimentLog& log,
                                   const std::vector<std::int64_t>& ids);

// One line per channel: time offset, RMS/max error (aligned and not), spike heights.
QString comparisonText(const pipeline::MeasurementComparison& comparison);

// The curves of one stored run and of one measurement, colour `index` of the overlay palette.
PlotOverlay runOverlay(const storage::RunRecord& run, int index);
PlotOverlay measurementOverlay(const storage::MeasurementRecord& m, int index);

}  // namespace flexteach::ui
