#pragma once
// A measurement of the experiment log against its run's simulation (issue 6): pairs the measured
// channels with the run's series and compares each with analysis::compareChannel
// (analysis/measurement_compare.hpp states the method and its accuracy).
//
// Pairing (measurement series → run series):
// - belt: "motor_pos" → "comp_motor_pos", "load_pos" → "comp_load_pos"; the spikes are those of
//   v minus the velocity of the ideal load H·r ("load_ideal"): for the motor ≈ θ̇_M − θ̇_L, the
//   belt stretch rate where docs/design.md §7 measures the spikes; for the load its residual
//   vibration. Per switch of the objective re-planned from the run's project (window
//   W = spike_window_gamma/γ) when the run has its project; else the global extreme only.
// - arm: "motor_pos" → "motor" (gear_ratio·θ), "load_pos" → "hub" (θ); no spikes.
// Both sides in SI units (rad, s); the measurement's times are its series "t".

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "flexteach/analysis/measurement_compare.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/storage/records.hpp"

namespace flexteach::pipeline {

struct ChannelComparison {
  std::string channel;    // measurement series: "motor_pos" or "load_pos"
  std::string simulated;  // run series it is compared with
  double dt = 0.0;        // s, the simulated series' sample period
  analysis::ChannelComparison result;
};

struct MeasurementComparison {
  std::int64_t run_id = 0, measurement_id = 0;
  std::string kind;  // the run's kind
  analysis::CompareParams params;
  std::vector<ChannelComparison> channels;  // one per measured channel, motor first
};

// `run` must be loaded with its series (ExperimentLog::loadRun(id, true)). Errors
// (kInvalidArgument): the measurement belongs to another run, a kind other than belt or arm,
// no "t" series or no motor_pos/load_pos in the measurement, the run lacks the paired series
// (or it is not uniformly sampled), and every error of analysis::compareChannel, prefixed with
// the channel ("load_pos: measured.t must be strictly increasing: …").
Result<MeasurementComparison> compareMeasurement(const storage::RunRecord& run,
                                                 const storage::MeasurementRecord& measurement,
                                                 const analysis::CompareParams& params = {});

// {"run_id", "measurement_id", "kind", "max_offset_s", "channels": [{"channel", "simulated",
//  "offset_s", "offset_samples", "offset_estimated", "offset_at_limit", "correlation",
//  "aligned": {"rms", "max", "mean", "samples", "overlap_s"}, "unaligned": {…},
//  "peak_velocity": {"simulated": {"value", "t"}, "measured": {…}},
//  "spike": {"simulated", "measured"} or null, "spikes": [{"switch_time", "switch_count",
//  "simulated", "measured"}]}]}. SI units: s, rad, rad/s; times on the run's time axis.
nlohmann::json toJson(const MeasurementComparison& comparison);

}  // namespace flexteach::pipeline
