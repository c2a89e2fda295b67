#include "flexteach/analysis/belt_accumulator.hpp"

#include <algorithm>
#include <cmath>

#include "flexteach/belt/servo.hpp"

namespace flexteach::analysis {

namespace {
using Index = Eigen::Index;

SpikeTracker makeSpikes(const BeltAccumulatorSetup& s) {
  const double T = s.T;
  const Index n = s.n;
  const auto time_of = [T](Index k) { return static_cast<double>(k) * T; };
  return {s.switches, s.spike_window, time_of(n - 1), n > 1 ? T : 0.0, s.with_ideal, [&](double x) {
            Index lo = 0, hi = n;  // lower_bound on k·T
            while (lo < hi) {
              const Index mid = lo + (hi - lo) / 2;
              if (time_of(mid) < x)
                lo = mid + 1;
              else
                hi = mid;
            }
            return lo;
          }};
}
}  // namespace

Eigen::Vector4d stateRelativeTo(const BeltSample& s, double position) {
  return belt::stateRelativeTo(s.load_pos, s.stretch, s.motor_vel, s.load_vel, position);
}

double settleBound(const ResidualProjector& residual, const BeltSample& end, double u_last) {
  return residual.envelope(stateRelativeTo(end, u_last)) + std::abs(end.load_error) +
         std::abs(end.stretch);
}

Result<HeldLoadError> heldForSettling(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                      double T, double D) {
  return heldLoadError(model, u, T, D, kSettleHorizon);
}

BeltMetricsAccumulator::BeltMetricsAccumulator(const BeltAccumulatorSetup& setup)
    : T_(setup.T),
      n_(setup.n),
      n_motion_(static_cast<Index>(
          std::min<std::size_t>(setup.motion_samples, static_cast<std::size_t>(setup.n - 1)))),
      hold_(setup.u_last, setup.D, setup.n),
      settling_(setup.tolerances),
      spikes_(makeSpikes(setup)) {}

void BeltMetricsAccumulator::add(Index k0, Index count, const double* u, const ChunkView& s,
                                 const double* ideal_dev) {
  const Index k1 = k0 + count;
  for (Index k = k0; k < k1; ++k) {
    if (hold_.add(k, u[k - k0])) at_hold_ = s.at(k - k0);
    settling_.add(k, s.load_error[k - k0]);
  }
  if (n_ - 1 >= k0 && n_ - 1 < k1) at_end_ = s.at(n_ - 1 - k0);
  if (n_motion_ >= k0 && n_motion_ < k1) at_motion_ = s.at(n_motion_ - k0);
  const double T = T_;
  spikes_.add(
      k0, k1, [T](Index k) { return static_cast<double>(k) * T; }, s.stretch_rate, ideal_dev);
}

void BeltMetricsAccumulator::addPlain(Index k0, Index count, const ChunkView& p) {
  if (n_motion_ >= k0 && n_motion_ < k0 + count) plain_at_motion_ = p.at(n_motion_ - k0);
}

std::vector<SettlingTime> BeltMetricsAccumulator::settling() const {
  const double T = T_;
  return settling_.result(n_, [T](Index k) { return static_cast<double>(k) * T; });
}

}  // namespace flexteach::analysis
