#include <cmath>
#include <utility>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::simulation {

namespace {

using lti::Complex;

// Σ_{i<=k} Δu_i s^{(d)}((k−i)T) for d = 0, 1, 2 by one recursion per pole term:
// S_l(k) = Σ_i Δu_i ((k−i)T)^l/l! e^{p(k−i)T},
// S_l(k+1) = e^{pT} Σ_{j<=l} T^{l−j}/(l−j)! S_j(k) + [l = 0] Δu_{k+1}.
struct Superposition {
  Eigen::VectorXd value[3];
};

Superposition superpose(const lti::StepResponse& step, const Eigen::VectorXd& u, double T) {
  const Eigen::Index n = u.size();
  Superposition out;
  for (auto& v : out.value) v = Eigen::VectorXd::Zero(n);
  // The constant part G(0) Σ Δu_i = G(0) u_k.
  out.value[0] = step.dc_gain * u;
  for (const auto& term : step.modes.terms) {
    const std::size_t m = term.coeffs.size();
    // Coefficients of the derivatives (see ExactResponse::transient).
    std::vector<std::vector<Complex>> c(3, term.coeffs);
    for (int d = 1; d < 3; ++d) {
      for (std::size_t i = 0; i < m; ++i) {
        c[d][i] = term.pole * c[d - 1][i] + (i + 1 < m ? c[d - 1][i + 1] : Complex(0));
      }
    }
    const Complex decay = std::exp(term.pole * T);
    std::vector<double> tpow(m, 1.0);  // T^j / j!
    for (std::size_t j = 1; j < m; ++j) tpow[j] = tpow[j - 1] * T / static_cast<double>(j);
    std::vector<Complex> S(m, Complex(0)), next(m);
    double u_prev = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k > 0) {
        for (std::size_t l = 0; l < m; ++l) {
          Complex acc(0);
          for (std::size_t j = 0; j <= l; ++j) acc += tpow[l - j] * S[j];
          next[l] = decay * acc;
        }
        S.swap(next);
      }
      S[0] += u[k] - u_prev;
      u_prev = u[k];
      for (int d = 0; d < 3; ++d) {
        Complex v(0);
        for (std::size_t l = 0; l < m; ++l) v += c[d][l] * S[l];
        out.value[d][k] += v.real();
      }
    }
  }
  return out;
}

}  // namespace

Result<BeltResponse> simulateAnalytic(const belt::BeltModel& model, const Eigen::VectorXd& u,
                                      double T) {
  if (auto r = requirePositive("motion.T", T, "s"); !r) return fail(r.error());
  if (!u.allFinite()) {
    return fail(ErrorCode::kInvalidArgument, "the taught data u contains NaN or infinity");
  }
  auto sm = lti::stepResponse(model.G_M);
  if (!sm) return fail(sm.error().withContext("motor step response"));
  auto sl = lti::stepResponse(model.G_L);
  if (!sl) return fail(sl.error().withContext("load step response"));
  Superposition motor = superpose(*sm, u, T);
  Superposition load = superpose(*sl, u, T);
  BeltResponse out;  // moved, not copied: the peak memory of a long run (bench/README.md)
  out.motor_pos = std::move(motor.value[0]);
  out.motor_vel = std::move(motor.value[1]);
  out.motor_acc = std::move(motor.value[2]);
  out.load_pos = std::move(load.value[0]);
  out.load_vel = std::move(load.value[1]);
  out.load_acc = std::move(load.value[2]);
  out.stretch = out.motor_pos - out.load_pos;
  out.stretch_rate = out.motor_vel - out.load_vel;
  return out;
}

}  // namespace flexteach::simulation
