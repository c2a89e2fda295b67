#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::excitation {

namespace {
constexpr double kMinAmplitude = 1e-12;  // rad: below this a limit allows no excitation

Result<void> validateLimits(const trajectory::MotorLimits& limits) {
  if (limits.velocity) {
    if (auto r = requirePositive("motor_limits.velocity", *limits.velocity, "rad/s"); !r) return r;
  }
  if (limits.acceleration) {
    if (auto r = requirePositive("motor_limits.acceleration", *limits.acceleration, "rad/s²"); !r) {
      return r;
    }
  }
  if (limits.torque) {
    if (auto r = requirePositive("motor_limits.torque", *limits.torque, "N·m"); !r) return r;
  }
  return {};
}

ExcitationPeaks scaled(const ExcitationPeaks& p, double a) {
  return {p.command_velocity * a, p.command_acceleration * a, p.motor_velocity * a,
          p.motor_acceleration * a, p.motor_torque * a};
}
}  // namespace

Result<SimulatedPeaks> simulatePeaks(const belt::BeltModel& model, const Eigen::VectorXd& x,
                                     double T) {
  const auto tail = static_cast<Eigen::Index>(std::ceil(kPeakTailSeconds / T));
  Eigen::VectorXd u(x.size() + tail);
  u.head(x.size()) = x;
  u.tail(tail).setConstant(x.size() > 0 ? x[x.size() - 1] : 0.0);
  SimulatedPeaks s;
  ExcitationPeaks& p = s.peaks;
  double prev = 0.0, prev_vel = 0.0;  // at rest at 0 before the signal
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    const double vel = (u[k] - prev) / T;
    p.command_velocity = std::max(p.command_velocity, std::abs(vel));
    p.command_acceleration = std::max(p.command_acceleration, std::abs(vel - prev_vel) / T);
    prev = u[k];
    prev_vel = vel;
  }
  auto sim = simulation::simulateNumeric(model, u, T);
  if (!sim) return fail(sim.error());
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    p.motor_velocity = std::max(p.motor_velocity, std::abs(sim->motor_vel[k]));
    p.motor_acceleration = std::max(p.motor_acceleration, std::abs(sim->motor_acc[k]));
    const double tau = belt::motorTorque(model.params, u[k], sim->motor_pos[k], sim->motor_vel[k]);
    p.motor_torque = std::max(p.motor_torque, std::abs(tau));
  }
  s.motor_pos = sim->motor_pos.head(x.size());
  s.load_pos = sim->load_pos.head(x.size());
  return s;
}

Result<ExcitationDesign> designExcitation(const belt::BeltModel& model,
                                          const trajectory::MotorLimits& limits,
                                          const DesignParams& params) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = validateLimits(limits); !r) return fail(r.error());
  const double requested = params.signal.amplitude;
  if (requested == 0.0 && !limits.any()) {
    return failAt(ErrorCode::kInvalidArgument, "excitation.amplitude",
                  "excitation.amplitude must be > 0 rad when no motor limit is given (0 means as "
                  "large as the limits allow), got 0 rad");
  }
  SignalParams unit = params.signal;
  unit.amplitude = 1.0;
  auto signal = makeSignal(unit);
  if (!signal) return fail(signal.error());
  auto unit_sim = simulatePeaks(model, signal->e, unit.T);
  if (!unit_sim) return fail(unit_sim.error());
  const ExcitationPeaks& peaks = unit_sim->peaks;

  // Largest amplitude each limit allows: margin·L / (peak at unit amplitude).
  struct Bound {
    const char* name;
    double allowed;
  };
  std::vector<Bound> bounds;
  const auto add = [&](const char* name, const std::optional<double>& lim, double unit_peak) {
    if (lim && unit_peak > 0.0) bounds.push_back({name, params.margin * *lim / unit_peak});
  };
  add("motor_limits.velocity", limits.velocity,
      std::max(peaks.command_velocity, peaks.motor_velocity));
  add("motor_limits.acceleration", limits.acceleration,
      std::max(peaks.command_acceleration, peaks.motor_acceleration));
  add("motor_limits.torque", limits.torque, peaks.motor_torque);

  ExcitationDesign d;
  d.amplitude = requested > 0.0 ? requested : HUGE_VAL;
  for (const Bound& b : bounds) {
    if (b.allowed < d.amplitude) {
      d.amplitude = b.allowed;
      d.binding_limit = b.name;
    }
  }
  if (!std::isfinite(d.amplitude)) {
    return failAt(ErrorCode::kInvalidArgument, "excitation.amplitude",
                  "excitation.amplitude must be > 0 rad: the given limits do not bound the signal");
  }
  if (d.amplitude < kMinAmplitude) {
    return fail(ErrorCode::kInfeasible, d.binding_limit + " allows an amplitude of only " +
                                            formatNumber(d.amplitude) + " rad (< 1e-12 rad)");
  }
  if (requested > 0.0 && !d.binding_limit.empty()) {
    d.warnings.push_back({"excitation_amplitude_reduced",
                          "amplitude reduced from " + formatNumber(requested) + " rad to " +
                              formatNumber(d.amplitude) + " rad by " + d.binding_limit});
  }
  d.peaks = scaled(peaks, d.amplitude);
  d.signal = std::move(*signal);
  d.signal.e *= d.amplitude;
  const auto P = static_cast<Eigen::Index>(d.signal.period_samples);
  d.spectrum = amplitudeSpectrum(
      d.signal.periodic ? Eigen::VectorXd(d.signal.e.tail(P)) : d.signal.e, d.signal.T);
  return d;
}

}  // namespace flexteach::excitation
