#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <optional>
#include <type_traits>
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

constexpr std::size_t kMaxMultiplicity = 4;  // a 4th-order model's poles

double realPart(double x) { return x; }
double realPart(const Complex& x) { return x.real(); }

// One pole term of the recursion, added to out.value[d]. Fixed-size state and coefficients, and
// double arithmetic for a real pole (complex with zero imaginary parts gives the same values),
// so that the inner loop neither indexes nested vectors nor multiplies zeros: it was most of
// simulateAnalytic's time (bench/README.md).
template <typename Scalar>
void addTerm(const lti::PoleTerm& term, double weight, const Eigen::VectorXd& u, double T,
             Superposition& out) {
  const std::size_t m = term.coeffs.size();
  const Eigen::Index n = u.size();
  // Coefficients of the derivatives (see ExactResponse::transient).
  Complex cc[3][kMaxMultiplicity];
  for (std::size_t i = 0; i < m; ++i) cc[0][i] = term.coeffs[i];
  for (int d = 1; d < 3; ++d) {
    for (std::size_t i = 0; i < m; ++i) {
      cc[d][i] = term.pole * cc[d - 1][i] + (i + 1 < m ? cc[d - 1][i + 1] : Complex(0));
    }
  }
  Scalar c[3][kMaxMultiplicity];
  Scalar decay;
  if constexpr (std::is_same_v<Scalar, double>) {
    for (int d = 0; d < 3; ++d) {
      for (std::size_t i = 0; i < m; ++i) c[d][i] = cc[d][i].real();
    }
    decay = std::exp(term.pole.real() * T);
  } else {
    for (int d = 0; d < 3; ++d) {
      for (std::size_t i = 0; i < m; ++i) c[d][i] = cc[d][i];
    }
    decay = std::exp(term.pole * T);
  }
  double tpow[kMaxMultiplicity];  // T^j / j!
  tpow[0] = 1.0;
  for (std::size_t j = 1; j < m; ++j) tpow[j] = tpow[j - 1] * T / static_cast<double>(j);
  Scalar S[kMaxMultiplicity] = {};
  double* const value[3] = {out.value[0].data(), out.value[1].data(), out.value[2].data()};
  double u_prev = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k > 0) {
      for (std::size_t l = m; l-- > 0;) {  // from the top: S_l needs the old S_0 … S_l
        Scalar acc = S[l];
        for (std::size_t j = 0; j < l; ++j) acc += tpow[l - j] * S[j];
        S[l] = decay * acc;
      }
    }
    S[0] += u[k] - u_prev;
    u_prev = u[k];
    for (int d = 0; d < 3; ++d) {
      Scalar v = c[d][0] * S[0];
      for (std::size_t l = 1; l < m; ++l) v += c[d][l] * S[l];
      value[d][k] += weight * realPart(v);
    }
  }
}

// A simple pole of the step responses: one state S(k) = Σ_i Δu_i e^{p(k−i)T} for both models
// (their poles are Q's roots, and the input is the same), with each model's coefficients of
// s, ṡ, s̈ (zero where a model lacks the pole; doubled for a pole counted with its conjugate).
template <typename Scalar>
struct SimpleMode {
  Scalar pole{}, decay{};
  Scalar c[2][3] = {};
  Scalar S{};
};

// The modes of both models' step responses (0: motor, 1: load): the simple poles merged into one
// state per pole, the repeated ones as separate terms. nullopt when a pole's multiplicity
// exceeds kMaxMultiplicity.
struct Repeated {
  int model;
  const lti::PoleTerm* term;
  double weight;
};
struct Modes {
  std::vector<SimpleMode<double>> real_modes;
  std::vector<SimpleMode<Complex>> complex_modes;
  std::vector<Repeated> repeated;
};

std::optional<Modes> collectModes(const lti::StepResponse (&steps)[2], double T) {
  Modes out;
  auto& real_modes = out.real_modes;
  auto& complex_modes = out.complex_modes;
  auto& repeated = out.repeated;
  auto isConjugate = [](const lti::PoleTerm& a, const lti::PoleTerm& b) {
    if (a.pole != std::conj(b.pole) || a.coeffs.size() != b.coeffs.size()) return false;
    for (std::size_t i = 0; i < a.coeffs.size(); ++i) {
      if (a.coeffs[i] != std::conj(b.coeffs[i])) return false;
    }
    return true;
  };
  auto modeFor = [T](auto& modes, auto pole) -> auto& {
    for (auto& m : modes) {
      if (m.pole == pole) return m;
    }
    auto& m = modes.emplace_back();
    m.pole = pole;
    m.decay = std::exp(pole * T);
    return m;
  };
  for (int i = 0; i < 2; ++i) {
    const auto& terms = steps[i].modes.terms;
    for (const auto& term : terms) {
      if (term.coeffs.size() > kMaxMultiplicity) return std::nullopt;
      // A complex pole whose exact conjugate (with exactly conjugate coefficients) is also a
      // term is counted twice through 2 Re and its conjugate skipped: half the work, the same
      // values (conjugate arithmetic is exactly conjugate).
      double weight = 1.0;
      if (term.pole.imag() != 0.0 &&
          std::any_of(terms.begin(), terms.end(),
                      [&](const lti::PoleTerm& o) { return isConjugate(o, term); })) {
        if (term.pole.imag() < 0.0) continue;
        weight = 2.0;
      }
      if (term.coeffs.size() > 1) {
        repeated.push_back({i, &term, weight});
        continue;
      }
      // The coefficients of the derivatives: c^(d+1) = p c^(d) for a simple pole.
      const Complex c0 = weight * term.coeffs[0];
      const Complex c[3] = {c0, term.pole * c0, term.pole * (term.pole * c0)};
      if (term.pole.imag() == 0.0) {
        auto& m = modeFor(real_modes, term.pole.real());
        for (int d = 0; d < 3; ++d) m.c[i][d] = c[d].real();
      } else {
        auto& m = modeFor(complex_modes, term.pole);
        for (int d = 0; d < 3; ++d) m.c[i][d] = c[d];
      }
    }
  }
  return out;
}

// Σ_{i<=k} Δu_i s^{(d)}((k−i)T) for both models' step responses (0: motor, 1: load). The simple
// poles, which a 4th-order model's are unless two coincide, are advanced together in one pass
// over the samples, each output written once (one pass per term with three read-modify-write
// streams each was most of simulateAnalytic's time); a repeated pole gets its own pass
// (addTerm). nullopt when a pole's multiplicity exceeds kMaxMultiplicity.
std::optional<std::pair<Superposition, Superposition>> superposeBoth(
    const lti::StepResponse (&steps)[2], const Eigen::VectorXd& u, double T) {
  const Eigen::Index n = u.size();
  auto modes = collectModes(steps, T);
  if (!modes) return std::nullopt;
  auto& real_modes = modes->real_modes;
  auto& complex_modes = modes->complex_modes;
  const auto& repeated = modes->repeated;
  std::pair<Superposition, Superposition> out;
  Superposition* sp[2] = {&out.first, &out.second};
  double* v[2][3];
  for (int i = 0; i < 2; ++i) {
    for (int d = 0; d < 3; ++d) {
      sp[i]->value[d].resize(n);
      v[i][d] = sp[i]->value[d].data();
    }
  }
  const double dc[2] = {steps[0].dc_gain, steps[1].dc_gain};
  double u_prev = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double du = u[k] - u_prev;
    u_prev = u[k];
    // The constant part G(0) Σ Δu_i = G(0) u_k, then the modes.
    double acc[2][3] = {{dc[0] * u[k], 0.0, 0.0}, {dc[1] * u[k], 0.0, 0.0}};
    for (auto& m : real_modes) {
      m.S = m.decay * m.S + du;
      for (int i = 0; i < 2; ++i) {
        for (int d = 0; d < 3; ++d) acc[i][d] += m.c[i][d] * m.S;
      }
    }
    for (auto& m : complex_modes) {
      m.S = m.decay * m.S + du;
      for (int i = 0; i < 2; ++i) {
        for (int d = 0; d < 3; ++d) acc[i][d] += realPart(m.c[i][d] * m.S);
      }
    }
    for (int i = 0; i < 2; ++i) {
      for (int d = 0; d < 3; ++d) v[i][d][k] = acc[i][d];
    }
  }
  for (const Repeated& r : repeated) {
    if (r.term->pole.imag() == 0.0) {
      addTerm<double>(*r.term, r.weight, u, T, *sp[r.model]);
    } else {
      addTerm<Complex>(*r.term, r.weight, u, T, *sp[r.model]);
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
  const lti::StepResponse steps[2] = {std::move(*sm), std::move(*sl)};
  auto both = superposeBoth(steps, u, T);
  if (!both) {
    return fail(ErrorCode::kUnsupported,
                "the analytic simulation supports poles of multiplicity up to 4");
  }
  Superposition& motor = both->first;
  Superposition& load = both->second;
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

namespace {

// The inputs of AnalyticStepper::make, compared bit for bit: equal keys give the same stepper.
std::vector<double> stepperKey(const belt::BeltModel& model, double T) {
  std::vector<double> key{T};
  for (const lti::Polynomial* p :
       {&model.G_M.num, &model.G_M.den, &model.G_L.num, &model.G_L.den}) {
    key.push_back(static_cast<double>(p->coefficients().size()));
    key.insert(key.end(), p->coefficients().begin(), p->coefficients().end());
  }
  return key;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

Result<std::optional<AnalyticStepper>> AnalyticStepper::make(const belt::BeltModel& model,
                                                             double T) {
  if (auto r = requirePositive("motion.T", T, "s"); !r) return fail(r.error());
  // The partial fractions of both step responses (two root findings, most of the cost of a
  // short run: bench/README.md) depend on the model and T only: the last stepper made on this
  // thread is reused when they are the same bit for bit (the GUI re-runs the same drive on
  // every edit of the motion or the compensation; tuneGamma runs one drive many times).
  thread_local std::vector<double> last_key;
  thread_local std::optional<AnalyticStepper> last;
  std::vector<double> key = stepperKey(model, T);
  if (last && sameBits(key, last_key)) return std::optional<AnalyticStepper>(last);
  auto sm = lti::stepResponse(model.G_M);
  if (!sm) return fail(sm.error().withContext("motor step response"));
  auto sl = lti::stepResponse(model.G_L);
  if (!sl) return fail(sl.error().withContext("load step response"));
  const lti::StepResponse steps[2] = {std::move(*sm), std::move(*sl)};
  auto modes = collectModes(steps, T);
  std::optional<AnalyticStepper> out;
  if (!modes || !modes->repeated.empty() || modes->real_modes.size() > kMaxReal ||
      modes->complex_modes.size() > kMaxComplex) {
    return out;
  }
  out.emplace();
  for (const auto& m : modes->real_modes) {
    RealMode& x = out->real_[out->n_real_++];
    x.decay = m.decay;
    for (int i = 0; i < 2; ++i) {
      for (int d = 0; d < 2; ++d) x.c[i][d] = m.c[i][d];
    }
  }
  for (const auto& m : modes->complex_modes) {
    ComplexMode& x = out->complex_[out->n_complex_++];
    x.decay = m.decay;
    for (int i = 0; i < 2; ++i) {
      for (int d = 0; d < 2; ++d) x.c[i][d] = m.c[i][d];
    }
  }
  out->dc_[0] = steps[0].dc_gain;
  out->dc_[1] = steps[1].dc_gain;
  last = out;
  last_key = std::move(key);
  return out;
}

}  // namespace flexteach::simulation
