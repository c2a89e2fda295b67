#include "flexteach/analysis/measurement_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/common/sampled_series.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::analysis {

namespace {

Error invalid(std::string message) {
  return Error{ErrorCode::kInvalidArgument, std::move(message)};
}

Result<void> requireFiniteValues(std::string_view field, std::span<const double> v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      return fail(invalid(std::string(field) + "[" + std::to_string(i) + "] must be finite, got " +
                          formatNumber(v[i])));
    }
  }
  return {};
}

// The measured-series rule shared with the log importer (common/sampled_series.hpp).
Result<void> checkMeasured(const SampledSignal& meas) {
  const std::span<const double> channels[] = {meas.values};
  const common::SampleCheck check = common::checkSampledSeries(meas.t, channels, 1);
  if (check.ok()) return {};
  const common::SampleIssue& e = check.issues.front();
  const std::string i = std::to_string(e.index);
  switch (e.kind) {
    case common::SampleIssueKind::kTimeNotFinite:
      return fail(invalid("measured.t[" + i + "] must be finite, got " + formatNumber(e.value)));
    case common::SampleIssueKind::kValueNotFinite:
      return fail(
          invalid("measured.values[" + i + "] must be finite, got " + formatNumber(e.value)));
    case common::SampleIssueKind::kTimeNotIncreasing:
      break;
  }
  return fail(invalid("measured.t must be strictly increasing: t[" + i +
                      "] = " + formatNumber(e.value) + " s <= t[" + std::to_string(e.index - 1) +
                      "] = " + formatNumber(e.previous) + " s"));
}

// Second-order derivative by central differences on any strictly increasing times (one-sided,
// second order, at the ends). n >= 3.
std::vector<double> differentiate(std::span<const double> t, std::span<const double> x) {
  const std::size_t n = x.size();
  std::vector<double> v(n, 0.0);
  if (n < 3) return v;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    v[i] = -h2 / (h1 * (h1 + h2)) * x[i - 1] + (h2 - h1) / (h1 * h2) * x[i] +
           h1 / (h2 * (h1 + h2)) * x[i + 1];
  }
  {
    const double h1 = t[1] - t[0], h2 = t[2] - t[1];
    v[0] = -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * x[0] + (h1 + h2) / (h1 * h2) * x[1] -
           h1 / (h2 * (h1 + h2)) * x[2];
  }
  {
    const double h1 = t[n - 2] - t[n - 3], h2 = t[n - 1] - t[n - 2];
    v[n - 1] = h2 / (h1 * (h1 + h2)) * x[n - 3] - (h1 + h2) / (h1 * h2) * x[n - 2] +
               (2.0 * h2 + h1) / (h2 * (h1 + h2)) * x[n - 1];
  }
  return v;
}

std::vector<double> uniformTimes(const UniformSignal& s) {
  std::vector<double> t(s.values.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = s.t0 + static_cast<double>(k) * s.dt;
  return t;
}

// Clamped cubic spline through uniformly spaced samples; end slopes from one-sided differences
// (4th order when n >= 5). Evaluates the end cubics slightly outside the span.
class UniformSpline {
 public:
  UniformSpline(double t0, double h, std::span<const double> f)
      : t0_(t0), h_(h), f_(f.begin(), f.end()), m_(f.size(), 0.0) {
    const std::size_t n = f_.size();
    double d0 = 0.0, dn = 0.0;
    if (n >= 5) {
      d0 = (-25.0 * f_[0] + 48.0 * f_[1] - 36.0 * f_[2] + 16.0 * f_[3] - 3.0 * f_[4]) / (12.0 * h);
      dn = (25.0 * f_[n - 1] - 48.0 * f_[n - 2] + 36.0 * f_[n - 3] - 16.0 * f_[n - 4] +
            3.0 * f_[n - 5]) /
           (12.0 * h);
    } else {
      d0 = (-3.0 * f_[0] + 4.0 * f_[1] - f_[2]) / (2.0 * h);
      dn = (3.0 * f_[n - 1] - 4.0 * f_[n - 2] + f_[n - 3]) / (2.0 * h);
    }
    // Thomas algorithm on the (scaled by 6/h) system for the second derivatives M.
    std::vector<double> c(n, 0.0), d(n, 0.0);
    auto rhs = [&](std::size_t i) {
      if (i == 0) return 6.0 * ((f_[1] - f_[0]) / h - d0) / h;
      if (i == n - 1) return 6.0 * (dn - (f_[n - 1] - f_[n - 2]) / h) / h;
      return 6.0 * (f_[i + 1] - 2.0 * f_[i] + f_[i - 1]) / (h * h);
    };
    double b = 2.0;
    c[0] = 1.0 / b;
    d[0] = rhs(0) / b;
    for (std::size_t i = 1; i < n; ++i) {
      const double diag = (i == n - 1) ? 2.0 : 4.0;
      const double upper = (i == n - 1) ? 0.0 : 1.0;
      b = diag - c[i - 1];
      c[i] = upper / b;
      d[i] = (rhs(i) - d[i - 1]) / b;
    }
    m_[n - 1] = d[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) m_[i] = d[i] - c[i] * m_[i + 1];
  }

  [[nodiscard]] double operator()(double t) const {
    const double x = (t - t0_) / h_;
    const auto last = static_cast<double>(f_.size() - 2);
    const double kf = std::clamp(std::floor(x), 0.0, last);
    const auto k = static_cast<std::size_t>(kf);
    const double u = x - kf, w = 1.0 - u;
    return w * f_[k] + u * f_[k + 1] +
           h_ * h_ / 6.0 * ((w * w * w - w) * m_[k] + (u * u * u - u) * m_[k + 1]);
  }

 private:
  double t0_, h_;
  std::vector<double> f_, m_;
};

// The signal moves: its range exceeds round-off (a signal at rest has no offset to estimate).
bool moves(std::span<const double> x, const std::vector<std::size_t>* index = nullptr) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, mag = 1.0;
  auto visit = [&](double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    mag = std::max(mag, std::abs(v));
  };
  if (index != nullptr) {
    for (std::size_t i : *index) visit(x[i]);
  } else {
    for (double v : x) visit(v);
  }
  return hi - lo > 1e-12 * mag;
}

struct Correlation {
  const std::vector<std::size_t>& index;  // measured samples used
  std::span<const double> t;              // measured times
  const std::vector<double>& vm;          // measured velocity
  const UniformSpline& vs;                // simulated velocity
  double norm_m = 0.0;                    // Σ v_m²
  // Normalised correlation at τ; nullopt when the simulated side has no motion there.
  [[nodiscard]] std::optional<double> operator()(double tau) const {
    double sab = 0.0, sbb = 0.0;
    for (std::size_t i : index) {
      const double b = vs(t[i] - tau);
      sab += vm[i] * b;
      sbb += b * b;
    }
    if (!(sbb > 0.0)) return std::nullopt;
    return sab / std::sqrt(norm_m * sbb);
  }
};

// Vertex offset of the parabola through (−h, a), (0, b), (h, c); 0 when it is not a maximum.
double parabolaVertex(double a, double b, double c, double h) {
  const double den = a - 2.0 * b + c;
  if (!(den < 0.0)) return 0.0;
  return std::clamp(0.5 * h * (a - c) / den, -h, h);
}

ErrorStats errorStats(const UniformSignal& sim, const UniformSpline& xs, const SampledSignal& m,
                      double tau, std::vector<std::size_t>* used = nullptr) {
  const double t_end = sim.t0 + static_cast<double>(sim.values.size() - 1) * sim.dt;
  const double tol = 1e-6 * sim.dt;
  ErrorStats s;
  double sum2 = 0.0, sum = 0.0, first = 0.0, last = 0.0;
  for (std::size_t i = 0; i < m.t.size(); ++i) {
    const double ta = m.t[i] - tau;
    if (ta < sim.t0 - tol || ta > t_end + tol) continue;
    const double e = m.values[i] - xs(ta);
    if (s.samples == 0) first = ta;
    last = ta;
    ++s.samples;
    sum += e;
    sum2 += e * e;
    s.max = std::max(s.max, std::abs(e));
    if (used != nullptr) used->push_back(i);
  }
  if (s.samples > 0) {
    const auto n = static_cast<double>(s.samples);
    s.rms = std::sqrt(sum2 / n);
    s.mean = sum / n;
    s.overlap_s = last - first;
  }
  return s;
}

std::vector<Spike> spikesOf(const std::vector<double>& t, const std::vector<double>& dev,
                            const SpikeReference& ref) {
  const auto n = static_cast<Eigen::Index>(t.size());
  const Eigen::VectorXd te = Eigen::Map<const Eigen::VectorXd>(t.data(), n);
  const Eigen::VectorXd de = Eigen::Map<const Eigen::VectorXd>(dev.data(), n);
  return findSpikes(te, de, ref.switches, ref.window);
}

}  // namespace

Result<void> CompareParams::validate() const {
  if (auto r = requireInRange("compare.max_offset_s", max_offset_s, 0.0, 10.0, "s"); !r) return r;
  if (min_samples < 4) {
    return fail(invalid("compare.min_samples must be >= 4, got " + std::to_string(min_samples)));
  }
  return {};
}

namespace {

// The inputs' own checks: lengths, finite values, the reference on the simulation's grid.
Result<void> checkCompareInputs(const UniformSignal& sim, const SampledSignal& meas,
                                const CompareParams& params, const SpikeReference* reference) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = requirePositive("simulated.dt", sim.dt, "s"); !r) return fail(r.error());
  if (auto r = requireFinite("simulated.t0", sim.t0, "s"); !r) return fail(r.error());
  if (sim.values.size() < 4) {
    return fail(
        invalid("simulated.values needs >= 4 samples, got " + std::to_string(sim.values.size())));
  }
  if (auto r = requireFiniteValues("simulated.values", sim.values); !r) return fail(r.error());
  if (meas.t.size() != meas.values.size()) {
    return fail(invalid("measured.t and measured.values must have the same length, got " +
                        std::to_string(meas.t.size()) + " and " +
                        std::to_string(meas.values.size())));
  }
  if (auto r = checkMeasured(meas); !r) return fail(r.error());
  if (reference != nullptr) {
    const UniformSignal& r = reference->position;
    if (r.values.size() != sim.values.size() || std::abs(r.dt - sim.dt) > 1e-9 * sim.dt ||
        std::abs(r.t0 - sim.t0) > 1e-9 * sim.dt) {
      return fail(invalid(
          "reference.position must be on the simulation's grid (t0 = " + formatNumber(sim.t0) +
          " s, dt = " + formatNumber(sim.dt) + " s, " + std::to_string(sim.values.size()) +
          " samples), got t0 = " + formatNumber(r.t0) + " s, dt = " + formatNumber(r.dt) + " s, " +
          std::to_string(r.values.size()) + " samples"));
    }
    if (auto v = requireFiniteValues("reference.position", r.values); !v) return fail(v.error());
    if (!reference->switches.empty()) {
      if (auto w = requirePositive("reference.window", reference->window, "s"); !w) {
        return fail(w.error());
      }
    }
  }
  return {};
}

// The measured samples inside the simulation's span for every |τ| <= max_offset; errors when
// fewer than compare.min_samples are.
Result<std::vector<std::size_t>> innerSamples(const UniformSignal& sim, const SampledSignal& meas,
                                              const CompareParams& params) {
  const double t_end = sim.t0 + static_cast<double>(sim.values.size() - 1) * sim.dt;
  const double mo = params.max_offset_s;
  std::vector<std::size_t> inner;
  const double tol = 1e-6 * sim.dt;
  for (std::size_t i = 0; i < meas.t.size(); ++i) {
    if (meas.t[i] >= sim.t0 + mo - tol && meas.t[i] <= t_end - mo + tol) inner.push_back(i);
  }
  const std::string span = "[" + formatNumber(sim.t0 + mo) + ", " + formatNumber(t_end - mo) +
                           "] s (the simulation's span ± max_offset_s " + formatNumber(mo) + " s)";
  if (inner.empty()) {
    const std::string got = meas.t.empty() ? std::string("no samples")
                                           : "[" + formatNumber(meas.t.front()) + ", " +
                                                 formatNumber(meas.t.back()) + "] s";
    return fail(invalid("measured.t does not overlap " + span + ": the measurement covers " + got));
  }
  if (inner.size() < params.min_samples) {
    return fail(
        invalid("measured.t has " + std::to_string(inner.size()) + " samples in " + span +
                ", fewer than compare.min_samples = " + std::to_string(params.min_samples)));
  }
  return inner;
}

// The offset τ that maximises the velocities' correlation: the best lag of a grid of steps
// (dt, or max_offset itself when that is below a sample), refined by parabolas; at the grid's
// edge the bound itself when it correlates better (offset_at_limit).
double bestOffset(const Correlation& corr, double dt, double mo, ChannelComparison& out) {
  double tau = 0.0;
  // Lags j·step, |j| <= J; step = dt, or max_offset itself when that is below a sample.
  const double step = std::min(dt, mo);
  const auto J = static_cast<long>(std::floor(mo / step * (1.0 + 1e-12)));
  std::vector<double> c(static_cast<std::size_t>(2 * J + 1), -2.0);
  long best = 0;
  for (long j = -J; j <= J; ++j) {
    const auto v = corr(static_cast<double>(j) * step);
    c[static_cast<std::size_t>(j + J)] = v.value_or(-2.0);
    if (c[static_cast<std::size_t>(j + J)] > c[static_cast<std::size_t>(best + J)]) best = j;
  }
  tau = static_cast<double>(best) * step;
  if (best == J || best == -J) {
    // At the edge of the lags: the bound itself when it correlates better.
    out.offset_at_limit = true;
    const double bound = best > 0 ? mo : -mo;
    if (corr(bound).value_or(-2.0) >= c[static_cast<std::size_t>(best + J)]) tau = bound;
  } else {
    const auto b = static_cast<std::size_t>(best + J);
    tau += parabolaVertex(c[b - 1], c[b], c[b + 1], step);
    for (double h : {step / 16.0, step / 256.0}) {
      const auto lo = corr(tau - h), mid = corr(tau), hi = corr(tau + h);
      if (!lo || !mid || !hi) break;
      tau = std::clamp(tau + parabolaVertex(*lo, *mid, *hi, h), -mo, mo);
    }
    out.offset_at_limit = std::abs(tau) >= mo * (1.0 - 1e-12);
  }
  return tau;
}

// The largest |value| over [first, last), with its time.
template <typename It, typename Value, typename Time>
Peak largest(It first, It last, Value value, Time time) {
  Peak p;
  double best = -1.0;
  for (auto it = first; it != last; ++it) {
    const double v = value(*it);
    if (std::abs(v) > best) {
      best = std::abs(v);
      p = Peak{v, time(*it)};
    }
  }
  return p;
}

// The spikes, θ̇ − θ̇_reference, of both sides in the aligned overlap: the largest of each and,
// with the reference's switches, the spikes per switch found on both.
void compareSpikes(const SpikeReference& reference, const UniformSignal& sim,
                   const std::vector<double>& ts, const std::vector<double>& vs_nodes,
                   const std::vector<std::size_t>& sim_nodes, const SampledSignal& meas,
                   const std::vector<double>& vm, const std::vector<std::size_t>& used, double tau,
                   ChannelComparison& out) {
  const std::vector<double> vr_nodes = differentiate(ts, reference.position.values);
  const UniformSpline vr(sim.t0, sim.dt, vr_nodes);
  std::vector<double> st, sd, mt, md;
  for (std::size_t k : sim_nodes) {
    st.push_back(ts[k]);
    sd.push_back(vs_nodes[k] - vr_nodes[k]);
  }
  for (std::size_t i : used) {
    mt.push_back(meas.t[i] - tau);
    md.push_back(vm[i] - vr(meas.t[i] - tau));
  }
  auto idx = [](const std::vector<double>& v) {
    std::vector<std::size_t> i(v.size());
    for (std::size_t k = 0; k < i.size(); ++k) i[k] = k;
    return i;
  };
  const auto si = idx(st), mi = idx(mt);
  out.simulated_spike = largest(
      si.begin(), si.end(), [&](std::size_t k) { return sd[k]; },
      [&](std::size_t k) { return st[k]; });
  out.measured_spike = largest(
      mi.begin(), mi.end(), [&](std::size_t k) { return md[k]; },
      [&](std::size_t k) { return mt[k]; });
  if (!reference.switches.empty() && st.size() >= 2 && mt.size() >= 2) {
    const auto ss = spikesOf(st, sd, reference);
    const auto ms = spikesOf(mt, md, reference);
    for (const Spike& s : ss) {
      const auto m = std::find_if(ms.begin(), ms.end(),
                                  [&](const Spike& x) { return x.switch_time == s.switch_time; });
      if (m == ms.end()) continue;
      out.spikes.push_back(
          {s.switch_time, s.switch_count, {s.peak, s.t_peak}, {m->peak, m->t_peak}});
    }
  }
}

}  // namespace

Result<ChannelComparison> compareChannel(const UniformSignal& sim, const SampledSignal& meas,
                                         const CompareParams& params,
                                         const SpikeReference* reference) {
  if (auto r = checkCompareInputs(sim, meas, params, reference); !r) return fail(r.error());

  const double mo = params.max_offset_s;
  const double tol = 1e-6 * sim.dt;
  auto inner_or = innerSamples(sim, meas, params);
  if (!inner_or) return fail(inner_or.error());
  const std::vector<std::size_t>& inner = *inner_or;

  const std::vector<double> ts = uniformTimes(sim);
  const std::vector<double> vs_nodes = differentiate(ts, sim.values);
  const std::vector<double> vm = differentiate(meas.t, meas.values);
  const UniformSpline xs(sim.t0, sim.dt, sim.values);
  const UniformSpline vs(sim.t0, sim.dt, vs_nodes);

  ChannelComparison out;
  double norm_m = 0.0;
  for (std::size_t i : inner) norm_m += vm[i] * vm[i];
  const Correlation corr{inner, meas.t, vm, vs, norm_m};
  double tau = 0.0;
  if (!(norm_m > 0.0) || !corr(0.0) || !moves(sim.values) || !moves(meas.values, &inner)) {
    out.offset_estimated = false;
  } else if (mo > 0.0) {
    tau = bestOffset(corr, sim.dt, mo, out);
  }
  out.offset_s = tau;
  out.correlation = corr(tau).value_or(0.0);

  std::vector<std::size_t> used;
  out.aligned = errorStats(sim, xs, meas, tau, &used);
  out.unaligned = errorStats(sim, xs, meas, 0.0);

  // Peaks in the aligned overlap (used is not empty: it contains `inner`).
  const double a0 = meas.t[used.front()] - tau, a1 = meas.t[used.back()] - tau;
  std::vector<std::size_t> sim_nodes;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (ts[k] >= a0 - tol && ts[k] <= a1 + tol) sim_nodes.push_back(k);
  }
  if (sim_nodes.empty()) {  // an overlap shorter than one simulated step
    sim_nodes.push_back(static_cast<std::size_t>(
        std::clamp(std::lround((a0 - sim.t0) / sim.dt), 0L, static_cast<long>(ts.size()) - 1)));
  }
  out.simulated_peak_velocity = largest(
      sim_nodes.begin(), sim_nodes.end(), [&](std::size_t k) { return vs_nodes[k]; },
      [&](std::size_t k) { return ts[k]; });
  out.measured_peak_velocity = largest(
      used.begin(), used.end(), [&](std::size_t i) { return vm[i]; },
      [&](std::size_t i) { return meas.t[i] - tau; });

  if (reference != nullptr) {
    compareSpikes(*reference, sim, ts, vs_nodes, sim_nodes, meas, vm, used, tau, out);
  }
  return out;
}

}  // namespace flexteach::analysis
