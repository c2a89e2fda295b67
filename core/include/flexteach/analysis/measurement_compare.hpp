#pragma once
// Measured vs simulated (issue 6): one simulated channel, uniformly sampled, against the same
// channel measured on the axis (any strictly increasing sample times). Pure numerics, any thread.
//
// Method
// - Velocities: the measurement's by central differences on its own (possibly non-uniform)
//   times, second order (one-sided at the ends); the simulation's the same way on its grid.
//   Central differences have no phase, so neither side is delayed by differentiating.
// - Interpolation of the simulation between its samples: clamped cubic splines (end slopes from
//   4th-order one-sided differences) of position and velocity; error O(dt⁴·|x⁗|).
// - Time offset τ (the measurement is late by τ: measured(t) ≈ simulated(t − τ)): the normalised
//   cross-correlation of the velocities, Σ v_m(t_i)·v_s(t_i − τ) / √(Σv_m² Σv_s²), over the
//   measured samples that lie in the simulation's span for every |τ| <= max_offset_s (the same
//   samples for every τ, so the overlap cannot bias the peak). Evaluated at the lags j·dt
//   (j·max_offset_s when that is below dt), the best lag is refined by parabolic interpolation
//   through its neighbours, then by two further parabolic steps at 1/16 and 1/256 of the lag
//   step on the continuous correlation. A peak at the last lag gives offset_at_limit = true and
//   τ = that lag or ±max_offset_s (widen the bound).
// - Errors e_i = measured(t_i) − simulated(t_i − τ) over the measured samples whose aligned time
//   lies in the simulation's span (± 1e-6·dt): RMS, max |e| and the mean (a constant bias), after
//   aligning and, for reference, with τ = 0.
// - Peaks: max |v| of both in the aligned overlap; with a reference trajectory (what the channel
//   should follow, e.g. the ideal load H·r) the spike is the signed extreme of v − ṙ_ref, globally
//   and, with switches, per switch (cluster) with analysis::findSpikes; ṙ_ref is differentiated
//   like the simulation, so both sides see the same differentiator.
//
// Accuracy (tested in tests/core/analysis/measurement_compare_test.cpp)
// - Noise-free signals: |τ − τ_true| < 1e-6·dt (2e-8·dt measured for a quintic move of 6.28 rad
//   in 0.25 s at dt = 0.25 ms, shifts of 0.4 to 13 samples, integer or not; 1e-3·dt for a 5 Hz
//   sine on jittered, non-uniform times).
// - White noise σ on the measured position: |τ − τ_true| grows linearly with σ; 1.5e-3·dt for
//   σ = 1e-4 rad on that move (20 seeds), and the aligned RMS error then reads σ within 3 %.
// - Position errors: the spline's interpolation error (≈ dt⁴·|x⁗|/384, 1e-11 rad above) plus
//   |v|·|τ − τ_true|. Peaks are sample values (no interpolation between samples), and central
//   differences lower a peak of curvature v'' by dt²·|v''|/6.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::analysis {

// A uniformly sampled signal: values[k] at t0 + k·dt.
struct UniformSignal {
  double t0 = 0.0;                 // s
  double dt = 0.0;                 // s, > 0
  std::span<const double> values;  // rad (or rad/s for a reference velocity)
};

// Samples at strictly increasing times.
struct SampledSignal {
  std::span<const double> t;       // s
  std::span<const double> values;  // rad
};

struct CompareParams {
  double max_offset_s = 0.02;    // s, |τ| bound of the search, finite and in [0, 10]
  std::size_t min_samples = 16;  // fewest measured samples in the overlap, >= 4
  // Errors (kInvalidArgument) name the field, the value and the range.
  [[nodiscard]] Result<void> validate() const;
};

// Optional inputs for the spike comparison.
struct SpikeReference {
  UniformSignal position;                    // rad, on the simulation's grid (e.g. H·r)
  std::vector<trajectory::Switch> switches;  // empty: the global spike only
  double window = 0.0;                       // s, the spike window W (findSpikes), > 0 if switches
};

struct ErrorStats {
  double rms = 0.0;   // rad
  double max = 0.0;   // rad, max |e|
  double mean = 0.0;  // rad, mean e (a constant bias b gives rms = max = |mean| = |b|)
  std::size_t samples = 0;
  double overlap_s = 0.0;  // s, last − first aligned time used
};

struct Peak {
  double value = 0.0;  // rad/s, signed
  double t = 0.0;      // s, on the simulation's time axis (measured: t − τ)
};

struct SpikePair {
  double switch_time = 0.0;  // s
  int switch_count = 1;
  Peak simulated, measured;  // signed extreme of v − ṙ_ref in the spike window
};

struct ChannelComparison {
  double offset_s = 0.0;         // τ: measured(t) ≈ simulated(t − τ)
  bool offset_estimated = true;  // false: a side has no motion (zero velocity); τ = 0
  bool offset_at_limit = false;  // the correlation peaks at ±max_offset_s
  double correlation = 0.0;      // normalised cross-correlation at τ, in [−1, 1]
  ErrorStats aligned;            // with τ
  ErrorStats unaligned;          // with τ = 0
  Peak simulated_peak_velocity, measured_peak_velocity;  // largest |v| in the aligned overlap
  std::optional<Peak> simulated_spike, measured_spike;   // largest |v − ṙ_ref| (a reference)
  std::vector<SpikePair> spikes;                         // per switch (with switches)
};

// Errors (kInvalidArgument, naming the field and the value): params invalid, dt not finite > 0,
// t0 not finite, fewer than 4 simulated samples, t and values of different lengths, a non-finite
// value or time (its index), time not strictly increasing (index and both times), no overlap of
// the measured times with the simulation's span ± max_offset_s, fewer than min_samples measured
// samples in it, a reference of another grid than the simulation or with non-finite values.
Result<ChannelComparison> compareChannel(const UniformSignal& simulated,
                                         const SampledSignal& measured,
                                         const CompareParams& params = {},
                                         const SpikeReference* reference = nullptr);

}  // namespace flexteach::analysis
