#pragma once
// Use case "fit the belt model to the measured frequency response of an excitation run"
// (issue 24): the FRF of a measurement imported on a run of kind "excitation"
// (pipeline/frf_measurement.hpp), mapped to the fit's input (frfDataFromEstimate) and fitted
// by identification::fitFrf (its header states the method and accuracy), starting from the
// drive stored with the run; optionally compared with the time-domain fit (identifyBelt) of the
// same samples. One place for this sequence: the CLI (`fit-frf`) and the GUI call it. Pure
// numerics on the given records; any thread; cancellable through params.fit.cancel.

#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/common/error.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/fit_frf_run.hpp"
#include "flexteach/pipeline/frf_measurement.hpp"

namespace flexteach::storage {
struct RunRecord;
struct MeasurementRecord;
}  // namespace flexteach::storage

namespace flexteach::pipeline {

struct FitFrfMeasurementParams {
  FrfMeasurementParams frf{};  // how the FRF is estimated
  // The fit's settings; `initial` is replaced by the drive of the run's stored project (the
  // parameters not free keep those values).
  identification::FitFrfParams fit{};
  FrfChannelRoles roles{};
  // Also run identifyBelt on the same samples (u of the run, the measured positions) and
  // tabulate both fits. Needs a measurement that starts at u's first sample (t0 = 0).
  bool compare_time_domain = false;
  [[nodiscard]] Result<void> validate() const;  // frf's and fit's (the fit's initial excluded)
};

struct FitFrfMeasurement {
  FrfMeasurement frf;        // the estimate that was fitted
  belt::BeltParams initial;  // the run's stored drive
  io::Project fitted;  // the run's stored project with drive = fit.params, \"<name> (FRF fit)\"
  identification::FitFrfResult fit;                           // fitted drive: fit.params
  std::optional<FitComparison> comparison;                    // with compare_time_domain
  std::optional<identification::IdentifyResult> time_domain;  // with compare_time_domain
  std::vector<Warning> warnings;                              // the FRF's and the fit's
};

// Errors: those of frfOfMeasurement, frfDataFromEstimate and identification::fitFrf; the run
// has no stored belt project (kInvalidArgument); with compare_time_domain a measurement whose
// t0 is not 0 (kInvalidArgument naming it) and identifyBelt's errors (context "time domain").
Result<FitFrfMeasurement> fitFrfOfMeasurement(const storage::RunRecord& run,
                                              const storage::MeasurementRecord& measurement,
                                              const FitFrfMeasurementParams& params = {});

// {"run_id", "measurement_id", "frf": {method, averages, …settings}, "initial": {drive},
//  "fit": toJson(FitFrfResult), "comparison": toJson(FitComparison) (when made),
//  "warnings": [...]}.
nlohmann::json toJson(const FitFrfMeasurement& result);

}  // namespace flexteach::pipeline
