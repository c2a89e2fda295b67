#pragma once
// The metrics of one simulated belt run taken chunk by chunk as the simulation produces them
// (docs/design.md §7): the hold index and the states at it, at the end of the motion and at the
// end, the settling to each tolerance and the spikes. runBelt's fused pass feeds it, and so do
// the studies that apply a run's taught data to other plants (metricsOnPlant, compare-shapers),
// so their figures are the same computation, not a copy. Memory: O(switches + tolerances),
// independent of the sample count.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/analysis/belt_metrics.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"
#include "flexteach/trajectory/planner.hpp"

namespace flexteach::analysis {

// s: how long u is held after a run too short to tell whether the load has settled (runBelt's
// settling check and the studies' settling times).
inline constexpr double kSettleHorizon = 5.0;

// What the metrics read of the state at one sample (rad, rad/s).
struct BeltSample {
  double load_pos = 0.0, motor_vel = 0.0, load_vel = 0.0, stretch = 0.0, load_error = 0.0;
};

// The physical state relative to the rest at `position` (belt::stateRelativeTo).
Eigen::Vector4d stateRelativeTo(const BeltSample& s, double position);

// A bound (rad) on |θ_L − D| after the sample `end` when u is held at u_last: the belt mode's
// envelope about u_last, the load's offset and the stretch.
double settleBound(const ResidualProjector& residual, const BeltSample& end, double u_last);
// Whether a run ending with `bound` may still leave `tolerance` (rad) after its end, so that its
// settling needs u held for kSettleHorizon (heldForSettling).
[[nodiscard]] inline bool needsHeldSettling(double bound, double tolerance) {
  return bound > tolerance * 0.5;
}
// heldLoadError over kSettleHorizon.
Result<HeldLoadError> heldForSettling(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                      double T, double D);

// One chunk of a simulated run's series, indexed k − k0.
struct ChunkView {
  const double *load_pos = nullptr, *motor_vel = nullptr, *load_vel = nullptr;
  const double *stretch = nullptr, *stretch_rate = nullptr, *load_error = nullptr;
  [[nodiscard]] BeltSample at(Eigen::Index i) const {
    return {load_pos[i], motor_vel[i], load_vel[i], stretch[i], load_error[i]};
  }
};

struct BeltAccumulatorSetup {
  double u_last = 0.0;                       // rad, u's last sample (the rest the load settles to)
  double D = 0.0;                            // rad, the target
  double T = 0.0;                            // s, samples at t = kT
  Eigen::Index n = 0;                        // samples
  std::size_t motion_samples = 0;            // the motion's samples (its end: min(that, n − 1))
  std::vector<trajectory::Switch> switches;  // for the spikes
  double spike_window = 0.0;                 // s
  bool with_ideal = false;                   // ideal_dev given: the spikes' predicted peaks
  std::vector<double> tolerances;            // rad, settling
};

class BeltMetricsAccumulator {
 public:
  explicit BeltMetricsAccumulator(const BeltAccumulatorSetup& setup);
  // Samples [k0, k0 + count) of the run in order: its input u, series s, and the ideally
  // compensated stretch rate (null unless with_ideal), all indexed k − k0.
  void add(Eigen::Index k0, Eigen::Index count, const double* u, const ChunkView& s,
           const double* ideal_dev);
  // The same samples of the uncompensated run (u = r) on the same plant: its state at the end
  // of the motion.
  void addPlain(Eigen::Index k0, Eigen::Index count, const ChunkView& p);

  [[nodiscard]] Eigen::Index holdIndex() const { return hold_.index(); }
  [[nodiscard]] const BeltSample& atHold() const { return at_hold_; }
  [[nodiscard]] const BeltSample& atEnd() const { return at_end_; }
  [[nodiscard]] const BeltSample& atMotionEnd() const { return at_motion_; }
  [[nodiscard]] const BeltSample& plainAtMotionEnd() const { return plain_at_motion_; }
  [[nodiscard]] std::vector<Spike> spikes() const { return spikes_.result(); }
  // Settling times with the samples at t = kT (or at `time_of(k)`).
  [[nodiscard]] std::vector<SettlingTime> settling() const;
  template <typename TimeOf>
  [[nodiscard]] std::vector<SettlingTime> settling(TimeOf time_of) const {
    return settling_.result(n_, time_of);
  }

 private:
  double T_;
  Eigen::Index n_, n_motion_;
  HoldTracker hold_;
  SettlingTracker settling_;
  SpikeTracker spikes_;
  BeltSample at_hold_, at_end_, at_motion_, plain_at_motion_;
};

}  // namespace flexteach::analysis
