// The closed forms of exact.cpp sampled at t_k = kT by recursion over the samples (sample,
// sampleTogether and the exactTaughtData / exactResponseSamples / exactSamples entry points);
// exact.cpp builds the responses and evaluates them at one time.
#include <algorithm>
#include <cmath>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "exact_recursion.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/compensation/compensator.hpp"

namespace flexteach::compensation {

namespace {

using detail::kMaxMultiplicity;
using detail::Samples;
using detail::Sink;
using lti::Complex;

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
  for (const SampleTarget& target : targets) {
    if (target.max_abs_vel) *target.max_abs_vel = 0.0;
    if (target.max_abs_acc) *target.max_abs_acc = 0.0;
  }
  const ObjectiveChunk all{0, static_cast<std::size_t>(r.t.size()), r.pos.data(), r.vel.data(),
                           r.acc.data()};
  sampleChunk(r, all, targets);
}

// Long (about 170 lines) on purpose for now: it reads the private terms of every target's
// response to group the sinks by pole, and its parts (grouping, the evaluate() fallback, the jerk
// samples, the dispatch to addTerm's instantiations) would need new private members of
// ExactResponse in compensator.hpp, which most of the tree includes; every step is commented.
void ExactResponse::sampleChunk(const trajectory::Trajectory& r, const ObjectiveChunk& chunk,
                                std::span<const SampleTarget> targets) {
  const double T = r.T;
  const auto k0 = static_cast<Eigen::Index>(chunk.k0);
  const auto k1 = static_cast<Eigen::Index>(chunk.k1);
  const Eigen::Index n = k1 - k0;
  const Samples objective{chunk.pos, chunk.vel, chunk.acc};
  const Eigen::Map<const Eigen::VectorXd> r_pos(chunk.pos, n), r_vel(chunk.vel, n),
      r_acc(chunk.acc, n);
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
  const trajectory::PiecewisePolynomial* jerk_of = nullptr;  // the objective, when it has jerk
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
    // Jerk jumps: ψ's terms must have φ's poles (they do: both are F's poles, make()).
    const bool jerk = resp.r_.hasJerk();
    if (jerk) {
      recursive &=
          !resp.derivatives_.empty() && resp.jerk_derivatives_.size() == resp.derivatives_.size();
      for (std::size_t i = 0; recursive && i < resp.derivatives_.size(); ++i) {
        recursive = resp.jerk_derivatives_[i].pole == resp.derivatives_[i].pole &&
                    resp.jerk_derivatives_[i].c[0].size() == resp.derivatives_[i].c[0].size();
      }
    }
    if (!recursive) {  // a 5-fold pole or another objective
      for (Eigen::VectorXd* v : series) {
        if (v) v->resize(n);
      }
      double peak[3] = {0.0, 0.0, 0.0};
      for (Eigen::Index k = k0; k < k1; ++k) {
        const trajectory::State y = resp.evaluate(static_cast<double>(k) * T);
        const Eigen::Index i = k - k0;
        if (target.pos) (*target.pos)[i] = y.pos;
        if (target.vel) (*target.vel)[i] = y.vel;
        if (target.acc) (*target.acc)[i] = y.acc;
        peak[1] = std::max(peak[1], std::abs(y.vel));
        peak[2] = std::max(peak[2], std::abs(y.acc));
      }
      for (int d = 1; d < 3; ++d) {
        if (max_abs[d]) *max_abs[d] = std::max(*max_abs[d], peak[d]);
      }
      continue;
    }
    switches = &resp.switches_;
    if (jerk && !jerk_of) jerk_of = &resp.r_;
    const Eigen::Vector4d& f = resp.f_;
    if (resp.derivatives_.empty()) {  // no pole: the objective's part alone
      if (target.pos) target.pos->noalias() = f[0] * r_pos + f[1] * r_vel + f[2] * r_acc;
      if (target.vel) target.vel->noalias() = f[0] * r_vel + f[1] * r_acc;
      if (target.acc) target.acc->noalias() = f[0] * r_acc;
      if (n > 0 && max_abs[1]) {
        *max_abs[1] = std::max(*max_abs[1], (f[0] * r_vel + f[1] * r_acc).cwiseAbs().maxCoeff());
      }
      if (n > 0 && max_abs[2]) {
        *max_abs[2] = std::max(*max_abs[2], (f[0] * r_acc).cwiseAbs().maxCoeff());
      }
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
    for (std::size_t i = 0; i < resp.derivatives_.size(); ++i) {
      const DerivativeCoeffs& term = resp.derivatives_[i];
      sink.coeffs = &term.c;
      sink.jerk_coeffs = jerk ? &resp.jerk_derivatives_[i].c : nullptr;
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
  // r⃛ at the samples (right-continuous: the segment holding t_k, 0 in a dwell or at rest), as
  // evaluate() takes it, by walking the segments along the samples.
  Eigen::VectorXd jerk_samples;
  Samples with_jerk = objective;
  if (jerk_of) {
    jerk_samples.resize(n);
    const auto& segs = jerk_of->segments();
    std::size_t si = 0;
    for (Eigen::Index k = k0; k < k1; ++k) {
      const double t = static_cast<double>(k) * T;
      while (si < segs.size() && t >= segs[si].t1) ++si;
      jerk_samples[k - k0] = si < segs.size() && t >= segs[si].t0 ? segs[si].j : 0.0;
    }
    with_jerk.jerk = jerk_samples.data();
  }
  const bool seeded = switches->size() > kMaxSwitchesForChunks;
  // The first group to run for a target writes its series (f-part + term), the others add.
  std::vector<bool> written(targets.size(), false);
  for (Group& g : groups) {
    for (std::size_t i = 0; i < g.sinks.size(); ++i) {
      g.sinks[i].first = !written[g.owners[i]];
      written[g.owners[i]] = true;
    }
  }
  for (const Group& g : groups) {
    auto run = [&]<std::size_t M, std::size_t C, bool kSeeded>() {
      if (g.pole.imag() == 0.0) {
        detail::addTerm<double, M, C, kSeeded>(g.pole.real(), 1.0, g.sinks, *switches, T, k0, k1,
                                               with_jerk);
      } else {  // Im p > 0: its conjugate is counted through 2 Re
        detail::addTerm<Complex, M, C, kSeeded>(g.pole, 2.0, g.sinks, *switches, T, k0, k1,
                                                with_jerk);
      }
    };
    auto add = [&]<std::size_t M>() {
      if (jerk_of) {
        seeded ? run.template operator()<M, 2, true>() : run.template operator()<M, 2, false>();
      } else {
        seeded ? run.template operator()<M, 1, true>() : run.template operator()<M, 1, false>();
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
  for (const Scratch& x : scratch) {
    if (n > 0) *x.max_abs = std::max(*x.max_abs, x.y.cwiseAbs().maxCoeff());
  }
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
