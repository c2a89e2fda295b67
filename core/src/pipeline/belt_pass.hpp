#pragma once
// Internal to runBelt: the numeric simulation of one input written straight into a run's series,
// with what runBelt reads of it taken in the same pass (bench/README.md: the separate passes for
// the torque, the load error and each maximum, and the stored stretch and the analytic run's
// series only read for a maximum, were a third of runBelt's time): the same arithmetic as
// simulateNumeric (τ_M by belt::servoTorque), hence the same values. The pass runs on consecutive
// chunks of samples and carries its state and maxima from one to the next, so one call on all
// samples and calls on any split of them give the same values bit for bit (a metrics-only run
// streams its chunks).

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "flexteach/analysis/belt_accumulator.hpp"
#include "flexteach/belt/belt_params.hpp"
#include "flexteach/belt/servo.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::pipeline::detail {

// Where one chunk's samples go, all indexed k − k0 (never null: a metrics-only run points them at
// scratch buffers).
struct ChunkSeries {
  double *motor_pos, *motor_vel, *motor_acc, *load_pos, *load_vel, *load_acc, *motor_torque,
      *load_error;
  double *stretch, *stretch_rate;  // θ_M − θ_L, θ̇_M − θ̇_L
  // What the metrics accumulator reads of it.
  [[nodiscard]] analysis::ChunkView view() const {
    return {load_pos, motor_vel, load_vel, stretch, stretch_rate, load_error};
  }
};

struct Pass {
  // Inputs of the metrics (per chunk, indexed k − k0).
  const double* r_pos = nullptr;  // the objective, for max |θ_L − r|
  const double* ideal = nullptr;  // H·r, for max |θ_L − H·r|
  // Carried from chunk to chunk.
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  simulation::AnalyticStepper analytic;
  bool started = false;
  double max_motor_vel = 0.0, max_motor_acc = 0.0, max_torque = 0.0;
  double max_vs_r = 0.0, max_vs_ideal = 0.0;
  double u_min = 0.0, u_max = 0.0;
  double max_pos_vs_analytic = 0.0, max_vel_vs_analytic = 0.0;
  bool finite = true;  // every u_k finite
};

// Samples [k0, k1) of the input u (indexed k − k0). kMetrics: the maxima; kAnalytic: the
// analytic stepper (pass.analytic, set by the caller before the first chunk) advanced alongside
// and compared, sample by sample, with positions and velocities (the cross-check).
template <bool kMetrics, bool kAnalytic>
void simulateChunk(const simulation::NumericStepper& stepper, const belt::BeltParams& p, double D,
                   Eigen::Index count, const double* u, const ChunkSeries& s, Pass& pass) {
  const simulation::NumericStepper step = stepper;  // locals: kept in registers
  simulation::AnalyticStepper an;
  if constexpr (kAnalytic) an = pass.analytic;
  double* const motor_pos = s.motor_pos;
  double* const motor_vel = s.motor_vel;
  double* const motor_acc = s.motor_acc;
  double* const load_pos = s.load_pos;
  double* const load_vel = s.load_vel;
  double* const load_acc = s.load_acc;
  double* const torque = s.motor_torque;
  double* const load_error = s.load_error;
  double* const stretch = s.stretch;
  double* const stretch_rate = s.stretch_rate;
  const double* const r_pos = pass.r_pos;
  const double* const ideal = pass.ideal;
  const belt::ServoGains gains = belt::servoGains(p);
  if (!pass.started && count > 0) {
    pass.u_min = pass.u_max = u[0];
    pass.started = true;
  }
  double max_vel = pass.max_motor_vel, max_acc = pass.max_motor_acc, max_torque = pass.max_torque;
  double max_vs_r = pass.max_vs_r, max_vs_ideal = pass.max_vs_ideal;
  double u_min = pass.u_min, u_max = pass.u_max;
  double max_pos_an = pass.max_pos_vs_analytic, max_vel_an = pass.max_vel_vs_analytic;
  bool finite = pass.finite;
  Eigen::Vector4d z = pass.z;
  for (Eigen::Index k = 0; k < count; ++k) {
    const double uk = u[k];
    const simulation::NumericStepper::Sample x = step.output(z, uk);
    load_pos[k] = x.load_pos;
    load_vel[k] = x.load_vel;
    motor_pos[k] = x.motor_pos;
    motor_vel[k] = x.motor_vel;
    load_acc[k] = x.load_acc;
    motor_acc[k] = x.motor_acc;
    const double tau = belt::servoTorque(gains, uk, x.load_pos, x.stretch, x.motor_vel);
    torque[k] = tau;
    load_error[k] = x.load_pos - D;
    stretch[k] = x.stretch;
    stretch_rate[k] = x.stretch_rate;
    step.advance(z, uk);
    finite &= std::isfinite(uk);
    if constexpr (kMetrics) {
      max_vel = std::max(max_vel, std::abs(x.motor_vel));
      max_acc = std::max(max_acc, std::abs(x.motor_acc));
      max_torque = std::max(max_torque, std::abs(tau));
      max_vs_r = std::max(max_vs_r, std::abs(x.load_pos - r_pos[k]));
      max_vs_ideal = std::max(max_vs_ideal, std::abs(x.load_pos - ideal[k]));
      u_min = std::min(u_min, uk);
      u_max = std::max(u_max, uk);
    }
    if constexpr (kAnalytic) {
      double y[2][2];  // [motor, load][θ, θ̇]
      an.step(uk, y);
      max_pos_an = std::max(
          max_pos_an, std::max(std::abs(x.load_pos - y[1][0]), std::abs(x.motor_pos - y[0][0])));
      max_vel_an = std::max(
          max_vel_an, std::max(std::abs(x.load_vel - y[1][1]), std::abs(x.motor_vel - y[0][1])));
    }
  }
  pass.z = z;
  pass.finite = finite;
  if constexpr (kMetrics) {
    pass.max_motor_vel = max_vel;
    pass.max_motor_acc = max_acc;
    pass.max_torque = max_torque;
    pass.max_vs_r = max_vs_r;
    pass.max_vs_ideal = max_vs_ideal;
    pass.u_min = u_min;
    pass.u_max = u_max;
  }
  if constexpr (kAnalytic) {
    pass.analytic = an;
    pass.max_pos_vs_analytic = max_pos_an;
    pass.max_vel_vs_analytic = max_vel_an;
  }
}

}  // namespace flexteach::pipeline::detail
