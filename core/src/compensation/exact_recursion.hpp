#pragma once
// Internal to exact_sampling.cpp: the recursion that samples one pole term of the closed forms
// over a range of samples (addTerm) and what it reads and writes.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation::detail {

using lti::Complex;

// How often sample() recomputes each pole's sums from the switches with std::exp instead of
// advancing them: the recursion's rounding grows about one ulp per step, so this bounds the
// drift to ~kReseedInterval ulps of a transient (far below 1e-12 of |y|), and costs one
// exponential per switch every kReseedInterval samples instead of one every sample.
inline constexpr Eigen::Index kReseedInterval = 64;
inline constexpr std::size_t kMaxMultiplicity =
    4;  // the 4-fold pole of (s+γ)⁴; R's roots are simple

inline double realPart(double x) { return x; }
inline double realPart(const Complex& x) { return x.real(); }

// One pole term's contribution Σ_{t_j <= t_k} Δa_j φ^(d)(t_k − t_j) at every sample, added to
// the sinks' series. With S_l(k) = Σ_j Δa_j τ^l/l! e^{pτ} (τ = t_k − t_j) the contribution is
// Σ_l c^(d)_l S_l(k), and since τ grows by exactly T from one sample to the next,
//   S_l(k+1) = e^{pT} Σ_{i<=l} T^{l−i}/(l−i)! S_i(k)   (binomial theorem)
// plus the terms of the switches passed in (t_k, t_{k+1}]: O(m²) per sample whatever the number
// of switches, and no exponential per sample. S depends only on the pole, the multiplicity and
// the switches, so the responses that share a pole (runBelt's F, H and ideal-spike filter all
// have just the 4-fold pole at −γ) share one recursion: one sink each. Scalar is double for a
// real pole (the complex arithmetic with zero imaginary parts gives the same values at half the
// cost); M is the multiplicity, a template parameter so that the loops over it unroll.
// The objective's part f0 r + f1 ṙ + f2 r̈ (and its derivatives) is formed in the same loop, as
// evaluate() forms it, from the samples of r (the planner's r.pos etc. are r_.evaluate(kT),
// without the per-sample segment search): by the first pole group that writes a series, which
// then adds its term; later groups add theirs. A series whose only maximum is wanted is not
// stored when one group forms it completely (`max_abs`).
struct Sink {
  const std::vector<Complex> (*coeffs)[3] = nullptr;       // c^(d), d = 0, 1, 2
  const std::vector<Complex> (*jerk_coeffs)[3] = nullptr;  // ψ's (jerk jumps), with the jerk
  double* out[3] = {nullptr, nullptr, nullptr};  // y, ẏ, ÿ to add to (null: not wanted)
  bool first = false;                            // out[d] not yet written: f-part + term
  Eigen::Vector4d f = Eigen::Vector4d::Zero();
  double* max_abs[3] = {nullptr, nullptr, nullptr};  // where out[d] is null: max |y^(d)|
};

struct Samples {  // the objective's samples k0 … (index k − k0)
  const double *pos, *vel, *acc;
  const double* jerk = nullptr;  // with jerk jumps: r⃛ (right-continuous, as evaluate() has it)
};

// The f-part of y^(d) at sample k.
inline double objectivePart(const Eigen::Vector4d& f, const Samples& r, int d, Eigen::Index k) {
  switch (d) {
    case 0:
      return f[0] * r.pos[k] + f[1] * r.vel[k] + f[2] * r.acc[k];
    case 1:
      return f[0] * r.vel[k] + f[1] * r.acc[k];
    default:
      return f[0] * r.acc[k];
  }
}

// The f-part with the jerk term (f3 r⃛, f2 r⃛, f1 r⃛), added as evaluate() adds it.
inline double objectivePartWithJerk(const Eigen::Vector4d& f, const Samples& r, int d,
                                    Eigen::Index k) {
  double y = objectivePart(f, r, d, k);
  if (r.jerk && r.jerk[k] != 0.0) y += f[3 - d] * r.jerk[k];
  return y;
}

// Max |x_i| over a short buffer with independent accumulators (max is exact: any order gives
// the same value), so that no per-sample dependency chain runs through the maximum.
inline double maxAbsOf(const double* x, std::size_t len) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= len; i += 4) {
    for (std::size_t j = 0; j < 4; ++j) m[j] = std::max(m[j], std::abs(x[i + j]));
  }
  for (; i < len; ++i) m[0] = std::max(m[0], std::abs(x[i]));
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

// Samples k0 <= k < k1, written at k − k0 (the sinks' series and `objective` start at k0).
// C channels of sums: S[0] weighted by the acceleration jumps Δa_j (φ's coefficients) and, for a
// jerk-limited objective (C = 2), S[1] by the jerk jumps Δj_j (ψ's). kSeeded (more than
// kMaxSwitchesForChunks switches): a reseed advances the previous seed by the samples since in
// one step of the same recursion and adds only the switches passed since, so a reseed costs
// O(M²) plus those switches instead of one exponential per switch passed; its rounding grows
// about an ulp per reseed, as the per-sample recursion's does per sample.
// One function (about 165 lines) for now: its per-sample loop is the hot path of every belt run
// (~45 ns/sample for the whole run, bench_belt), and it is not split until a benchmark shows the
// split costs nothing there; the set-up is the lambdas before the loop, each step commented.
template <typename Scalar, std::size_t M, std::size_t C, bool kSeeded>
void addTerm(Scalar pole, double weight, const std::vector<Sink>& sinks,
             const std::vector<trajectory::Switch>& switches, double T, Eigen::Index k0,
             Eigen::Index k1, const Samples& objective) {
  constexpr std::size_t m = M;
  // One entry per series (or maximum) to form: a flat list, so that the per-sample loop does
  // not test which derivatives each sink wants.
  enum class Mode { kAdd, kFirst, kMax };
  struct Output {
    Scalar c[C][M];
    int d;
    Mode mode;
    Eigen::Vector4d f;
    double* out;      // kAdd, kFirst: the series
    double* max_out;  // kMax: where the maximum goes
    double max_abs;
  };
  std::vector<Output> outputs;
  for (const Sink& sink : sinks) {
    for (int d = 0; d < 3; ++d) {
      if (sink.out[d] == nullptr && sink.max_abs[d] == nullptr) continue;
      Output o{};
      o.d = d;
      o.mode = sink.out[d] == nullptr ? Mode::kMax : sink.first ? Mode::kFirst : Mode::kAdd;
      o.f = sink.f;
      o.out = sink.out[d];
      o.max_out = sink.max_abs[d];
      for (std::size_t ch = 0; ch < C; ++ch) {
        const auto& coeffs = ch == 0 ? *sink.coeffs : *sink.jerk_coeffs;
        for (std::size_t i = 0; i < m; ++i) {
          if constexpr (std::is_same_v<Scalar, double>) {
            o.c[ch][i] = coeffs[d][i].real();
          } else {
            o.c[ch][i] = coeffs[d][i];
          }
        }
      }
      outputs.push_back(o);
    }
  }
  // |y| of the kMax outputs for the current block of kReseedInterval samples, reduced at its end.
  std::vector<double> block(outputs.size() * static_cast<std::size_t>(kReseedInterval));
  // e^{ph} and h^j/j!: one step of h.
  struct Step {
    Scalar decay;
    double pow[M];
  };
  auto stepOf = [&](double h) {
    Step st;
    st.pow[0] = 1.0;
    for (std::size_t j = 1; j < m; ++j) st.pow[j] = st.pow[j - 1] * h / static_cast<double>(j);
    st.decay = std::exp(pole * h);
    return st;
  };
  const Step one = stepOf(T);
  // S_l ← e^{ph} Σ_{i<=l} h^{l−i}/(l−i)! S_i, from the top: S_l needs the old S_0 … S_l.
  auto advance = [m](Scalar(&S)[C][M], const Step& st) {
    for (std::size_t ch = 0; ch < C; ++ch) {
#pragma GCC unroll 4
      for (std::size_t q = 0; q < m; ++q) {
        const std::size_t l = m - 1 - q;
        Scalar acc = S[ch][l];
#pragma GCC unroll 4
        for (std::size_t i = 0; i < l; ++i) acc += st.pow[l - i] * S[ch][i];
        S[ch][l] = st.decay * acc;
      }
    }
  };
  // Adds switch s's terms at time t (exactly, with its own exponential).
  auto addSwitch = [&](Scalar(&S)[C][M], const trajectory::Switch& s, double t) {
    const double tau = t - s.t;
    if constexpr (C == 1) {
      const Scalar e = s.delta_a * std::exp(pole * tau);
      double p = 1.0;
      for (std::size_t l = 0; l < m; ++l) {
        if (l > 0) p *= tau / static_cast<double>(l);
        S[0][l] += e * p;
      }
    } else {
      const Scalar x = std::exp(pole * tau);
      const Scalar ea = s.delta_a * x, ej = s.delta_j * x;
      double p = 1.0;
      for (std::size_t l = 0; l < m; ++l) {
        if (l > 0) p *= tau / static_cast<double>(l);
        S[0][l] += ea * p;
        S[1][l] += ej * p;
      }
    }
  };
  Scalar S[C][M] = {};
  Scalar seed[C][M] = {};  // kSeeded: S at sample seed_k, with the first seed_passed switches
  Eigen::Index seed_k = k0;
  std::size_t seed_passed = 0;
  const Step block_step = stepOf(static_cast<double>(kReseedInterval) * T);
  std::size_t passed = 0;  // switches with t_j <= t_k
  for (Eigen::Index k = k0; k < k1; ++k) {
    const double tk = static_cast<double>(k) * T;
    const Eigen::Index at = k - k0;
    const auto in_block = static_cast<std::size_t>(k % kReseedInterval);
    if (k == k0 || (in_block == 0 && !kSeeded)) {
      for (auto& row : S) {
        for (auto& x : row) x = Scalar(0);
      }
      passed = 0;
    } else if (in_block == 0) {  // kSeeded: the seed moved to t_k, the switches since added
      advance(seed, k - seed_k == kReseedInterval ? block_step
                                                  : stepOf(static_cast<double>(k - seed_k) * T));
      for (; seed_passed < switches.size() && switches[seed_passed].t <= tk; ++seed_passed) {
        addSwitch(seed, switches[seed_passed], tk);
      }
      std::copy(&seed[0][0], &seed[0][0] + C * M, &S[0][0]);
      seed_k = k;
      passed = seed_passed;
    } else {
      advance(S, one);
    }
    for (; passed < switches.size() && switches[passed].t <= tk; ++passed) {
      addSwitch(S, switches[passed], tk);
    }
    if (kSeeded && k == k0) {
      std::copy(&S[0][0], &S[0][0] + C * M, &seed[0][0]);
      seed_passed = passed;
    }
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      const Output& o = outputs[j];
      Scalar v = o.c[0][0] * S[0][0];
#pragma GCC unroll 4
      for (std::size_t l = 1; l < m; ++l) v += o.c[0][l] * S[0][l];
      if constexpr (C == 2) {
#pragma GCC unroll 4
        for (std::size_t l = 0; l < m; ++l) v += o.c[1][l] * S[1][l];
      }
      switch (o.mode) {
        case Mode::kAdd:
          o.out[at] += weight * realPart(v);
          break;
        case Mode::kFirst: {
          double y = C == 2 ? objectivePartWithJerk(o.f, objective, o.d, at)
                            : objectivePart(o.f, objective, o.d, at);
          y += weight * realPart(v);
          o.out[at] = y;
          break;
        }
        case Mode::kMax: {  // only the maximum: the f-part and this (only) term
          double y = C == 2 ? objectivePartWithJerk(o.f, objective, o.d, at)
                            : objectivePart(o.f, objective, o.d, at);
          y += weight * realPart(v);
          block[j * static_cast<std::size_t>(kReseedInterval) + in_block] = y;
          break;
        }
      }
    }
    if (in_block + 1 == static_cast<std::size_t>(kReseedInterval) || k + 1 == k1) {
      for (std::size_t j = 0; j < outputs.size(); ++j) {
        Output& o = outputs[j];
        if (o.mode != Mode::kMax) continue;
        o.max_abs =
            std::max(o.max_abs,
                     maxAbsOf(&block[j * static_cast<std::size_t>(kReseedInterval)], in_block + 1));
      }
    }
  }
  for (const Output& o : outputs) {
    if (o.mode == Mode::kMax) *o.max_out = std::max(*o.max_out, o.max_abs);
  }
}

}  // namespace flexteach::compensation::detail
