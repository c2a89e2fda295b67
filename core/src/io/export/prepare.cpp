#include "flexteach/io/export/prepare.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr double kRelTol = 1e-9;
constexpr double kMaxPoints = 1e8;

// Linear interpolation of samples x(kT) at t, held constant outside [0, (N−1)T].
double interpolate(const Eigen::VectorXd& x, double T, double t) {
  const Eigen::Index n = x.size();
  if (t <= 0.0) return x[0];
  const double pos = t / T;
  const auto i = static_cast<Eigen::Index>(std::floor(pos));
  if (i >= n - 1) return x[n - 1];
  const double f = pos - static_cast<double>(i);
  return x[i] + f * (x[i + 1] - x[i]);
}

// Central differences (one-sided at the ends), rad/s.
Eigen::VectorXd centralDifference(const Eigen::VectorXd& x, double T) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd v(n);
  v[0] = (x[1] - x[0]) / T;
  v[n - 1] = (x[n - 1] - x[n - 2]) / T;
  for (Eigen::Index k = 1; k + 1 < n; ++k) v[k] = (x[k + 1] - x[k - 1]) / (2.0 * T);
  return v;
}

bool sameTime(double a, double b) { return std::abs(a - b) <= kRelTol * std::max(a, b); }

// Grid 0, c, 2c, … covering [0, span]: a last point beyond the span when it is not a multiple.
Result<Eigen::Index> gridPoints(double span, double c, std::string_view what) {
  if (c > span * (1.0 + kRelTol)) {
    return fail(ErrorCode::kInvalidArgument, std::string(what) + " must be <= the signal's span " +
                                                 formatNumber(span) + " s, got " + formatNumber(c) +
                                                 " s");
  }
  const double whole = std::floor(span / c + kRelTol);
  if (whole + 2.0 > kMaxPoints) {
    return fail(ErrorCode::kInvalidArgument,
                std::string(what) + " " + formatNumber(c) + " s gives more than 1e8 points");
  }
  auto m = static_cast<Eigen::Index>(whole) + 1;
  if (span - whole * c > kRelTol * c) ++m;
  return m;
}
}  // namespace

Result<PreparedSignal> prepareSignal(const ExportData& data, const ExportParams& params,
                                     double cycle, bool need_velocity, bool relative_counts) {
  if (auto r = data.validate(); !r) return fail(r.error());
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = requireInRange("cycle", cycle, 1e-7, 10.0, "s"); !r) return fail(r.error());
  const ExportSignal& s = data.signal;
  const double T = s.T;
  const Eigen::Index n = s.values.size();
  const double span = static_cast<double>(n - 1) * T;
  const bool has_exact = static_cast<bool>(s.exact_position);

  PreparedSignal p;
  p.source_T = T;
  p.scale = params.scale();
  if (sameTime(cycle, T)) {
    p.cycle = T;
    p.resampling = "none";
    p.t.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) p.t[k] = static_cast<double>(k) * T;
    p.value = s.values;
  } else {
    auto m = gridPoints(span, cycle, "cycle");
    if (!m) return fail(m.error());
    p.cycle = cycle;
    p.resampling = has_exact ? "exact" : "linear";
    p.t.resize(*m);
    p.value.resize(*m);
    for (Eigen::Index k = 0; k < *m; ++k) {
      const double t = static_cast<double>(k) * cycle;
      p.t[k] = t;
      p.value[k] = has_exact ? s.exact_position(t) : interpolate(s.values, T, t);
    }
    if (!has_exact) {
      p.warnings.push_back(
          {"resampled_linear", "resampled from T = " + formatNumber(T) + " s to " +
                                   formatNumber(cycle) +
                                   " s by linear interpolation (the signal has no closed form)"});
    }
  }
  if (need_velocity) {
    if (has_exact) {
      p.velocity.resize(p.t.size());
      for (Eigen::Index k = 0; k < p.t.size(); ++k) p.velocity[k] = s.exact_velocity(p.t[k]);
      p.velocity_source = "exact";
    } else {
      const Eigen::VectorXd v = s.velocity.size() ? s.velocity : centralDifference(s.values, T);
      p.velocity_source = s.velocity.size() ? "series" : "central_difference";
      if (p.resampling == "none") {
        p.velocity = v;
      } else {
        p.velocity.resize(p.t.size());
        for (Eigen::Index k = 0; k < p.t.size(); ++k) p.velocity[k] = interpolate(v, T, p.t[k]);
        if (s.velocity.size()) p.velocity_source = "series_linear";
      }
    }
    p.velocity *= p.scale;
  } else {
    p.velocity_source = "none";
  }
  p.value *= p.scale;
  if (params.unit == Unit::kCounts) {
    auto c = roundCounts(p.value, relative_counts, p.cycle);
    if (!c) return fail(c.error());
    p.counts = std::move(*c);
  }
  return p;
}

Eigen::VectorXd resampleLinear(const Eigen::VectorXd& x, double T, const Eigen::VectorXd& t) {
  Eigen::VectorXd out(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) out[k] = interpolate(x, T, t[k]);
  return out;
}

Result<PvtPoints> pvtPoints(const ExportData& data, const ExportParams& params) {
  if (auto r = data.validate(); !r) return fail(r.error());
  if (auto r = params.validate(); !r) return fail(r.error());
  const ExportSignal& s = data.signal;
  const double T = s.T;
  const double ts = params.pvt.segment_time;
  const double span = static_cast<double>(s.values.size() - 1) * T;
  if (ts < T * (1.0 - kRelTol)) {
    return fail(ErrorCode::kInvalidArgument,
                "pvt.segment_time must be >= the signal's period T = " + formatNumber(T) +
                    " s, got " + formatNumber(ts) + " s");
  }
  auto m = gridPoints(span, ts, "pvt.segment_time");
  if (!m) return fail(m.error());
  const bool has_exact = static_cast<bool>(s.exact_position);
  const double ratio = ts / T;
  const bool on_grid = std::abs(ratio - std::round(ratio)) <= kRelTol * ratio;
  PvtPoints out;
  out.resampling = on_grid ? "none" : (has_exact ? "exact" : "linear");
  out.velocity_source = has_exact ? "exact" : (s.velocity.size() ? "series" : "central_difference");
  const Eigen::VectorXd v = has_exact
                                ? Eigen::VectorXd()
                                : (s.velocity.size() ? s.velocity : centralDifference(s.values, T));
  out.t.resize(*m);
  out.position.resize(*m);
  out.velocity.resize(*m);
  out.segment_time.resize(*m);
  const double scale = params.scale();
  const auto step = static_cast<Eigen::Index>(std::round(ratio));
  Eigen::Index k_prev = 0;
  for (Eigen::Index j = 0; j < *m; ++j) {
    // On the grid the times are whole multiples of T (no accumulated rounding in the segment
    // times); off it, full segments are exactly segment_time and the last one is what remains.
    const Eigen::Index k = std::min<Eigen::Index>(j * step, s.values.size() - 1);
    const bool last_partial = j == *m - 1 && static_cast<double>(j) * ts > span;
    const double t =
        on_grid ? static_cast<double>(k) * T : (last_partial ? span : static_cast<double>(j) * ts);
    out.t[j] = t;
    if (j == 0) {
      out.segment_time[j] = 0.0;
    } else if (on_grid) {
      out.segment_time[j] = static_cast<double>(k - k_prev) * T;
    } else {
      out.segment_time[j] = last_partial ? span - static_cast<double>(j - 1) * ts : ts;
    }
    k_prev = k;
    double pos = 0.0, vel = 0.0;
    if (on_grid) {
      pos = s.values[k];
      vel = has_exact ? s.exact_velocity(t) : v[k];
    } else {
      pos = has_exact ? s.exact_position(t) : interpolate(s.values, T, t);
      vel = has_exact ? s.exact_velocity(t) : interpolate(v, T, t);
    }
    out.position[j] = scale * pos;
    out.velocity[j] = scale * vel;
  }
  return out;
}

}  // namespace flexteach::io::exporting
