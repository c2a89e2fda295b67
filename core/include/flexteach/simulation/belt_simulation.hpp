#pragma once
// Responses of the belt drive to a ZOH taught-data input u(kT) (P1 §2.4, docs/design.md §6),
// computed two independent ways.

#include <complex>
#include <optional>

#include <Eigen/Core>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/common/error.hpp"

namespace flexteach::simulation {

// Samples k = 0 … N−1 at t = kT, starting at rest at 0. Accelerations are right-continuous
// (u_k already applied).
struct BeltResponse {
  Eigen::VectorXd motor_pos, motor_vel, motor_acc;  // rad, rad/s, rad/s²
  Eigen::VectorXd load_pos, load_vel, load_acc;     // rad, rad/s, rad/s²
  Eigen::VectorXd stretch, stretch_rate;  // θ_M − θ_L (rad), θ̇_M − θ̇_L (rad/s)
  [[nodiscard]] Eigen::Index size() const { return load_pos.size(); }
  // Physical state x = [θ_M, θ̇_M, θ_L, θ̇_L] at sample k relative to the rest at `position`,
  // formed without cancelling the belt stretch.
  [[nodiscard]] Eigen::Vector4d stateRelativeTo(Eigen::Index k, double position) const;
};

// The recursion of simulateNumeric one sample at a time, for callers that fuse their own
// per-sample work into it (runBelt writes its series and takes its maxima in the same loop):
// simulateNumeric itself runs on it, so the values are the same bit for bit. The state z is the
// caller's (a local, so that it stays in registers). make() does the matrix exponential (~µs):
// make one stepper per model and period and run it on as many inputs as needed.
class NumericStepper {
 public:
  // Errors: T <= 0 or non-finite (kInvalidArgument), those of the discretisation.
  static Result<NumericStepper> make(const belt::BeltModel& model, double T);
  struct Sample {
    double load_pos, load_vel, load_acc;     // rad, rad/s, rad/s²
    double motor_pos, motor_vel, motor_acc;  // rad, rad/s, rad/s²
    double stretch, stretch_rate;            // θ_M − θ_L (rad), θ̇_M − θ̇_L (rad/s)
  };
  // The outputs at scaled state z with the input u_k already applied (accelerations
  // right-continuous).
  [[nodiscard, gnu::always_inline]] Sample output(const Eigen::Vector4d& z, double u_k) const {
    Sample s;
    s.load_vel = W_ * z[1];
    s.stretch_rate = W_ * z[3];
    s.motor_vel = s.load_vel + s.stretch_rate;
    s.load_pos = z[0];
    s.stretch = z[2];
    s.motor_pos = z[0] + z[2];
    s.load_acc = (K_L_ * z[2] - D_L_ * s.load_vel) / J_L_;
    const double following = (u_k - z[0]) - z[2];  // u − θ_M
    s.motor_acc = (KpKv_ * following - Kv_ * s.motor_vel - K_L_ * z[2]) / J_M_;
    return s;
  }
  // z ← A_d z + B_d u_k, written out in the order of Eigen's fixed-size product (Σ_j in
  // ascending j, then + B_d u_k: the values of `Ad * z + Bd * u_k`), so that it inlines.
  [[gnu::always_inline]] void advance(Eigen::Vector4d& z, double u_k) const {
    const double z0 = z[0], z1 = z[1], z2 = z[2], z3 = z[3];
    for (int i = 0; i < 4; ++i) {
      z[i] = (((Ad_(i, 0) * z0 + Ad_(i, 1) * z1) + Ad_(i, 2) * z2) + Ad_(i, 3) * z3) + Bd_[i] * u_k;
    }
  }

 private:
  Eigen::Matrix4d Ad_;
  Eigen::Vector4d Bd_;
  double W_ = 0, K_L_ = 0, D_L_ = 0, J_L_ = 0, J_M_ = 0, KpKv_ = 0, Kv_ = 0;
};

// Exact ZOH recursion z_{k+1} = A_d z_k + B_d u_k on the scaled states
// z = [θ_L, θ̇_L/Ω, θ_M − θ_L, (θ̇_M − θ̇_L)/Ω]; A_d, B_d from the matrix exponential.
// Accuracy: ~1e-13 relative to max|u| over thousands of samples (rounding of A_d).
// Errors: T <= 0 or non-finite, non-finite u (kInvalidArgument).
Result<BeltResponse> simulateNumeric(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                     double T);

// Superposition of time-shifted step responses θ(kT) = Σ_{i<=k} Δu_i s((k−i)T) with
// s(t) = G(0) + Σ_j ρ_j(t) e^{p_j t}, evaluated by a first-order recursion per pole (O(N)).
// Fills positions, velocities and accelerations (stretch from their differences).
// Accuracy: agrees with simulateNumeric to ~1e-12 rad on the paper's case.
Result<BeltResponse> simulateAnalytic(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                      double T);

// The recursion of simulateAnalytic for positions and velocities only, one sample at a time,
// for a caller that compares it with another simulation in the same loop without storing it
// (runBelt's cross-check). Available when all poles of the step responses are simple (a
// 4th-order model with distinct roots: two real poles and a pair, four real or two pairs);
// make() returns nullopt otherwise (use simulateAnalytic). The same arithmetic in the same order
// as simulateAnalytic, hence the same values bit for bit.
class AnalyticStepper {
 public:
  // Errors: T <= 0, those of the step responses (partial fractions of G_M, G_L).
  static Result<std::optional<AnalyticStepper>> make(const belt::BeltModel& model, double T);
  // Advances to sample k with the input u_k (u_{−1} = 0) and returns θ and θ̇ of the motor
  // (index 0) and the load (1): out[model][0] in rad, out[model][1] in rad/s.
  [[gnu::always_inline]] void step(double u_k, double (&out)[2][2]) {
    const double du = u_k - u_prev_;
    u_prev_ = u_k;
    double acc[2][2] = {{dc_[0] * u_k, 0.0}, {dc_[1] * u_k, 0.0}};
    for (int j = 0; j < n_real_; ++j) {
      RealMode& m = real_[j];
      m.S = m.decay * m.S + du;
      for (int i = 0; i < 2; ++i) {
        for (int d = 0; d < 2; ++d) acc[i][d] += m.c[i][d] * m.S;
      }
    }
    for (int j = 0; j < n_complex_; ++j) {
      ComplexMode& m = complex_[j];
      m.S = m.decay * m.S + du;
      for (int i = 0; i < 2; ++i) {
        for (int d = 0; d < 2; ++d) acc[i][d] += (m.c[i][d] * m.S).real();
      }
    }
    for (int i = 0; i < 2; ++i) {
      for (int d = 0; d < 2; ++d) out[i][d] = acc[i][d];
    }
  }

 private:
  struct RealMode {
    double decay = 0, S = 0;
    double c[2][2] = {};
  };
  struct ComplexMode {
    std::complex<double> decay, S;
    std::complex<double> c[2][2] = {};
  };
  static constexpr std::size_t kMaxReal = 4, kMaxComplex = 2;  // a 4th-order model's
  RealMode real_[kMaxReal];
  ComplexMode complex_[kMaxComplex];
  int n_real_ = 0, n_complex_ = 0;
  double dc_[2] = {0, 0};
  double u_prev_ = 0;
};

}  // namespace flexteach::simulation
