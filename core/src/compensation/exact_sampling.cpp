// The closed forms of exact.cpp sampled at t_k = kT by recursion over the samples (sample,
// sampleTogether and the exactTaughtData / exactResponseSamples / exactSamples entry points);
// exact.cpp builds the responses and evaluates them at one time.
#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {

namespace {

using lti::Complex;

// How often sample() recomputes each pole's sums from the switches with std::exp instead of
// advancing them: the recursion's rounding grows about one ulp per step, so this bounds the
// drift to ~kReseedInterval ulps of a transient (far below 1e-12 of |y|), and costs one
// exponential per switch every kReseedInterval samples instead of one every sample.
constexpr Eigen::Index kReseedInterval = 64;
constexpr std::size_t kMaxMultiplicity = 4;  // the 4-fold pole of (s+γ)⁴; R's roots are simple

double realPart(double x) { return x; }
double realPart(const Complex& x) { return x.real(); }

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
  const std::vector<Complex> (*coeffs)[3] = nullptr;  // c^(d), d = 0, 1, 2
  double* out[3] = {nullptr, nullptr, nullptr};       // y, ẏ, ÿ to add to (null: not wanted)
  bool first = false;                                 // out[d] not yet written: f-part + term
  Eigen::Vector4d f = Eigen::Vector4d::Zero();
  double* max_abs[3] = {nullptr, nullptr, nullptr};  // where out[d] is null: max |y^(d)|
};

struct Samples {  // the objective's samples
  const double *pos, *vel, *acc;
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

// Max |x_i| over a short buffer with independent accumulators (max is exact: any order gives
// the same value), so that no per-sample dependency chain runs through the maximum.
double maxAbsOf(const double* x, std::size_t len) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= len; i += 4) {
    for (std::size_t j = 0; j < 4; ++j) m[j] = std::max(m[j], std::abs(x[i + j]));
  }
  for (; i < len; ++i) m[0] = std::max(m[0], std::abs(x[i]));
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

template <typename Scalar, std::size_t M>
void addTerm(Scalar pole, double weight, const std::vector<Sink>& sinks,
             const std::vector<trajectory::Switch>& switches, double T, Eigen::Index n,
             const Samples& objective) {
  constexpr std::size_t m = M;
  // One entry per series (or maximum) to form: a flat list, so that the per-sample loop does
  // not test which derivatives each sink wants.
  enum class Mode { kAdd, kFirst, kMax };
  struct Output {
    Scalar c[M];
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
      for (std::size_t i = 0; i < m; ++i) {
        if constexpr (std::is_same_v<Scalar, double>) {
          o.c[i] = (*sink.coeffs)[d][i].real();
        } else {
          o.c[i] = (*sink.coeffs)[d][i];
        }
      }
      outputs.push_back(o);
    }
  }
  // |y| of the kMax outputs for the current block of kReseedInterval samples, reduced at its end.
  std::vector<double> block(outputs.size() * static_cast<std::size_t>(kReseedInterval));
  double tpow[M];  // T^j / j!
  tpow[0] = 1.0;
  for (std::size_t j = 1; j < m; ++j) tpow[j] = tpow[j - 1] * T / static_cast<double>(j);
  const Scalar decay = std::exp(pole * T);
  // Adds switch s's terms at time t (exactly, with its own exponential).
  auto addSwitch = [&](Scalar(&S)[M], const trajectory::Switch& s, double t) {
    const double tau = t - s.t;
    const Scalar e = s.delta_a * std::exp(pole * tau);
    double p = 1.0;
    for (std::size_t l = 0; l < m; ++l) {
      if (l > 0) p *= tau / static_cast<double>(l);
      S[l] += e * p;
    }
  };
  Scalar S[M] = {};
  std::size_t passed = 0;  // switches with t_j <= t_k
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tk = static_cast<double>(k) * T;
    const auto in_block = static_cast<std::size_t>(k % kReseedInterval);
    if (in_block == 0) {
      for (auto& x : S) x = Scalar(0);
      passed = 0;
    } else {
#pragma GCC unroll 4
      for (std::size_t q = 0; q < m; ++q) {  // from the top: S_l needs the old S_0 … S_l
        const std::size_t l = m - 1 - q;
        Scalar acc = S[l];
#pragma GCC unroll 4
        for (std::size_t i = 0; i < l; ++i) acc += tpow[l - i] * S[i];
        S[l] = decay * acc;
      }
    }
    for (; passed < switches.size() && switches[passed].t <= tk; ++passed) {
      addSwitch(S, switches[passed], tk);
    }
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      const Output& o = outputs[j];
      Scalar v = o.c[0] * S[0];
#pragma GCC unroll 4
      for (std::size_t l = 1; l < m; ++l) v += o.c[l] * S[l];
      switch (o.mode) {
        case Mode::kAdd:
          o.out[k] += weight * realPart(v);
          break;
        case Mode::kFirst: {
          double y = objectivePart(o.f, objective, o.d, k);
          y += weight * realPart(v);
          o.out[k] = y;
          break;
        }
        case Mode::kMax: {  // only the maximum: the f-part and this (only) term
          double y = objectivePart(o.f, objective, o.d, k);
          y += weight * realPart(v);
          block[j * static_cast<std::size_t>(kReseedInterval) + in_block] = y;
          break;
        }
      }
    }
    if (in_block + 1 == static_cast<std::size_t>(kReseedInterval) || k + 1 == n) {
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
    if (o.mode == Mode::kMax) *o.max_out = o.max_abs;
  }
}

bool sameSwitches(const std::vector<trajectory::Switch>& a,
                  const std::vector<trajectory::Switch>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.t == y.t && x.delta_a == y.delta_a && x.delta_j == y.delta_j;
  });
}

}  // namespace

void ExactResponse::sample(const trajectory::Trajectory& r, Eigen::VectorXd* pos,
                           Eigen::VectorXd* vel, Eigen::VectorXd* acc) const {
  const SampleTarget target{this, pos, vel, acc, nullptr, nullptr};
  sampleTogether(r, std::span<const SampleTarget>(&target, 1));
}

void ExactResponse::sampleTogether(const trajectory::Trajectory& r,
                                   std::span<const SampleTarget> targets) {
  const double T = r.T;
  const Eigen::Index n = r.t.size();
  const Samples objective{r.pos.data(), r.vel.data(), r.acc.data()};
  struct Group {
    Complex pole;
    std::size_t multiplicity;
    std::vector<Sink> sinks;
    std::vector<std::size_t> owners;  // the target of each sink
  };
  std::vector<Group> groups;
  // Series whose maximum only is wanted but that several pole groups form: stored for the
  // groups to add to, their maxima taken at the end (target, derivative, series).
  struct Scratch {
    double* max_abs;
    Eigen::VectorXd y;
  };
  std::vector<Scratch> scratch;
  scratch.reserve(2 * targets.size());  // stable addresses
  const std::vector<trajectory::Switch>* switches = nullptr;
  for (std::size_t ti = 0; ti < targets.size(); ++ti) {
    const SampleTarget& target = targets[ti];
    const ExactResponse& resp = *target.response;
    Eigen::VectorXd* series[3] = {target.pos, target.vel, target.acc};
    double* max_abs[3] = {nullptr, target.vel ? nullptr : target.max_abs_vel,
                          target.acc ? nullptr : target.max_abs_acc};
    bool recursive = true;
    for (const auto& term : resp.derivatives_) {
      recursive &= term.c[0].size() <= kMaxMultiplicity;
    }
    if (switches && !sameSwitches(*switches, resp.switches_)) recursive = false;
    // The recursion adds acceleration jumps only; a jerk-limited objective takes evaluate().
    if (resp.r_.hasJerk()) recursive = false;
    if (!recursive) {  // a 5-fold pole, another objective, or jerk jumps
      for (Eigen::VectorXd* v : series) {
        if (v) v->resize(n);
      }
      double peak[3] = {0.0, 0.0, 0.0};
      for (Eigen::Index k = 0; k < n; ++k) {
        const trajectory::State y = resp.evaluate(static_cast<double>(k) * T);
        if (target.pos) (*target.pos)[k] = y.pos;
        if (target.vel) (*target.vel)[k] = y.vel;
        if (target.acc) (*target.acc)[k] = y.acc;
        peak[1] = std::max(peak[1], std::abs(y.vel));
        peak[2] = std::max(peak[2], std::abs(y.acc));
      }
      for (int d = 1; d < 3; ++d) {
        if (max_abs[d]) *max_abs[d] = peak[d];
      }
      continue;
    }
    switches = &resp.switches_;
    const Eigen::Vector4d& f = resp.f_;
    if (resp.derivatives_.empty()) {  // no pole: the objective's part alone
      if (target.pos) target.pos->noalias() = f[0] * r.pos + f[1] * r.vel + f[2] * r.acc;
      if (target.vel) target.vel->noalias() = f[0] * r.vel + f[1] * r.acc;
      if (target.acc) target.acc->noalias() = f[0] * r.acc;
      if (max_abs[1]) *max_abs[1] = (f[0] * r.vel + f[1] * r.acc).cwiseAbs().maxCoeff();
      if (max_abs[2]) *max_abs[2] = (f[0] * r.acc).cwiseAbs().maxCoeff();
      continue;
    }
    if (resp.derivatives_.size() > 1) {  // several groups form the series: store it
      for (int d = 1; d < 3; ++d) {
        if (max_abs[d]) {
          scratch.push_back({max_abs[d], Eigen::VectorXd()});
          series[d] = &scratch.back().y;
          max_abs[d] = nullptr;
        }
      }
    }
    Sink sink;
    sink.f = f;
    for (int d = 0; d < 3; ++d) {
      if (series[d]) series[d]->resize(n);  // written by the first group (below)
      sink.out[d] = series[d] ? series[d]->data() : nullptr;
      sink.max_abs[d] = max_abs[d];
    }
    for (const auto& term : resp.derivatives_) {
      sink.coeffs = &term.c;
      const std::size_t m = term.c[0].size();
      auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
        return x.pole == term.pole && x.multiplicity == m;
      });
      if (g == groups.end()) g = groups.insert(groups.end(), Group{term.pole, m, {}, {}});
      g->sinks.push_back(sink);
      g->owners.push_back(ti);
    }
  }
  if (switches == nullptr) return;
  // The first group to run for a target writes its series (f-part + term), the others add.
  std::vector<bool> written(targets.size(), false);
  for (Group& g : groups) {
    for (std::size_t i = 0; i < g.sinks.size(); ++i) {
      g.sinks[i].first = !written[g.owners[i]];
      written[g.owners[i]] = true;
    }
  }
  for (const Group& g : groups) {
    auto add = [&]<std::size_t M>() {
      if (g.pole.imag() == 0.0) {
        addTerm<double, M>(g.pole.real(), 1.0, g.sinks, *switches, T, n, objective);
      } else {  // Im p > 0: its conjugate is counted through 2 Re
        addTerm<Complex, M>(g.pole, 2.0, g.sinks, *switches, T, n, objective);
      }
    };
    switch (g.multiplicity) {
      case 1:
        add.template operator()<1>();
        break;
      case 2:
        add.template operator()<2>();
        break;
      case 3:
        add.template operator()<3>();
        break;
      default:
        add.template operator()<4>();
        break;  // <= kMaxMultiplicity, checked above
    }
  }
  for (const Scratch& x : scratch) *x.max_abs = x.y.cwiseAbs().maxCoeff();
}

Result<TaughtData> exactTaughtData(const Compensator& f, const trajectory::Trajectory& r) {
  auto resp = ExactResponse::make(f, r.exact);
  if (!resp) return fail(resp.error());
  TaughtData out;
  resp->sample(r, &out.u, &out.u_vel, &out.u_acc);
  return out;
}

Result<Eigen::VectorXd> exactResponseSamples(const Compensator& f,
                                             const trajectory::Trajectory& r) {
  auto resp = ExactResponse::make(f, r.exact);
  if (!resp) return fail(resp.error());
  Eigen::VectorXd y;
  resp->sample(r, &y, nullptr, nullptr);
  return y;
}

Result<std::vector<TaughtData>> exactSamples(std::span<const ExactRequest> requests,
                                             const trajectory::Trajectory& r) {
  std::vector<ExactResponse> responses;
  responses.reserve(requests.size());
  for (const ExactRequest& q : requests) {
    auto resp = ExactResponse::make(q.f, r.exact);
    if (!resp) return fail(resp.error());
    responses.push_back(std::move(*resp));
  }
  std::vector<TaughtData> out(requests.size());
  std::vector<ExactResponse::SampleTarget> targets;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const bool d = requests[i].derivatives;
    const bool m = !d && requests[i].derivative_maxima;
    targets.push_back({&responses[i], &out[i].u, d ? &out[i].u_vel : nullptr,
                       d ? &out[i].u_acc : nullptr, m ? &out[i].max_abs_vel : nullptr,
                       m ? &out[i].max_abs_acc : nullptr});
  }
  ExactResponse::sampleTogether(r, targets);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (requests[i].derivatives && out[i].u_vel.size() > 0) {
      out[i].max_abs_vel = out[i].u_vel.cwiseAbs().maxCoeff();
      out[i].max_abs_acc = out[i].u_acc.cwiseAbs().maxCoeff();
    }
  }
  return out;
}

}  // namespace flexteach::compensation
