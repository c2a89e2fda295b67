#include "flexteach/pipeline/tune_gamma.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/analysis/motor_limits.hpp"
#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "require_belt.hpp"
#include "study_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::kSettleGammas;

constexpr int kBoundaryIterations = 40;  // bisection cap; stops earlier at kRefineRelative
constexpr double kRefineRelative = 1e-3;
constexpr double kMaxScale = 64.0;  // maxLimits brackets up to this factor

std::string exceeds(std::string_view what, double value, double limit, std::string_view unit) {
  return std::string(what) + " " + formatNumber(value) + " " + std::string(unit) +
         " exceeds the limit " + formatNumber(limit) + " " + std::string(unit);
}

TuneLimits appliedLimits(const io::Project& project, const TuneParams& params) {
  TuneLimits l = params.limits ? *params.limits : limitsOverProject(project, {});
  const double k = 1.0 - params.margin;
  for (std::optional<double>* x :
       {&l.velocity, &l.acceleration, &l.torque, &l.torque_rate, &l.spike}) {
    if (*x) **x *= k;
  }
  return l;
}

// The figures of one run, and the limits it breaks.
Result<TunePoint> evaluate(const io::Project& project, double gamma, const TuneParams& params,
                           const TuneLimits& lim, const std::atomic<bool>* cancel) {
  io::Project p = project;
  p.belt.compensation.gamma = gamma;
  // H's step response is within 1e-9 of its end 30/γ after the move: the run must last that
  // long, or the taught data is cut while still moving and the load settles to the wrong place.
  p.belt.motion.settle_time = std::max(p.belt.motion.settle_time, kSettleGammas / gamma);
  BeltRunOptions options;
  options.cancel = cancel;
  // A point reads the compensated run's metrics, its settling time and its torque rate only: no
  // u = r run, no analytic cross-check, no stored series (the tracker takes what it needs as the
  // chunks go by).
  options.uncompensated = false;
  options.analytic_check = false;
  options.series = false;
  auto tracker = std::make_shared<detail::RunTracker>(params.tolerance);
  options.chunk_sink = [tracker](const BeltChunk& c) -> Result<void> {
    tracker->add(c);
    return {};
  };
  if (p.belt.compensation.method == compensation::Method::kNone) {
    options.method = compensation::Method::kExact;  // γ means nothing without compensation
  }
  auto run = runBelt(p, options);
  if (!run) return fail(run.error());
  const analysis::BeltMetrics& m = run->metrics;
  TunePoint pt;
  pt.gamma = gamma;
  auto settle =
      tracker->settlingTime(run->model, run->objective.T, run->objective.exact.finalPosition());
  if (!settle) return fail(settle.error());
  pt.settling_time = *settle;
  pt.peak_torque = m.motor_max_abs_torque;
  pt.peak_torque_rate = tracker->peakTorqueRate(run->objective.T);
  pt.taught_peak_velocity = m.taught_max_abs_velocity;
  pt.taught_peak_acceleration = m.taught_max_abs_acceleration;
  pt.motor_peak_velocity = m.motor_max_velocity;
  pt.motor_peak_acceleration = m.motor_max_abs_acceleration;
  pt.spike_height = detail::spikeHeight(m.spikes);
  pt.residual_vibration = m.residual_vibration_compensated;
  auto& v = pt.violations;
  const trajectory::MotorLimits motor{lim.velocity, lim.acceleration, lim.torque};
  for (const analysis::MotorLimitViolation& x : analysis::checkMotorLimits(motor, m)) {
    switch (x.quantity) {
      case analysis::MotorQuantity::kVelocity:
        v.push_back(exceeds("velocity", x.value, x.limit, "rad/s"));
        break;
      case analysis::MotorQuantity::kAcceleration:
        v.push_back(exceeds("acceleration", x.value, x.limit, "rad/s²"));
        break;
      case analysis::MotorQuantity::kTorque:
        v.push_back(exceeds("torque", x.value, x.limit, "N·m"));
        break;
    }
  }
  if (lim.torque_rate && pt.peak_torque_rate > *lim.torque_rate) {
    v.push_back(exceeds("torque rate", pt.peak_torque_rate, *lim.torque_rate, "N·m/s"));
  }
  if (lim.spike && pt.spike_height > *lim.spike) {
    v.push_back(exceeds("spike height", pt.spike_height, *lim.spike, "rad/s"));
  }
  return pt;
}

// Settling time as the objective; a run that breaks a limit or never settles ranks last.
double cost(const TunePoint& p) {
  return p.feasible() && p.settling_time ? *p.settling_time
                                         : std::numeric_limits<double>::infinity();
}

bool better(const TunePoint& a, const TunePoint& b) {
  const double ca = cost(a), cb = cost(b);
  if (ca != cb) return ca < cb;
  return a.peak_torque < b.peak_torque;
}

}  // namespace

TuneLimits limitsOverProject(const io::Project& project, const TuneLimits& given) {
  const auto& m = project.belt.motion.motor_limits;
  TuneLimits l = given;
  if (!l.velocity) l.velocity = m.velocity;
  if (!l.acceleration) l.acceleration = m.acceleration;
  if (!l.torque) l.torque = m.torque;
  return l;
}

GammaRange defaultGammaRange(const io::Project& project, double move_time) {
  return {2.0 / move_time, std::min(0.2 * std::numbers::pi / project.belt.motion.T,
                                    10.0 * belt::freeBeltFrequency(project.belt.drive))};
}

namespace {

// The project checked, the γ range resolved (gamma_min/max 0: from the move and the drive) and
// the limits applied.
Result<TuneResult> tuneSetUp(const io::Project& project, const TuneParams& params) {
  if (auto k = detail::requireBeltKind(project, "tune"); !k) return fail(k.error());
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  auto objective = trajectory::planTrajectory(project.belt.motion);
  if (!objective) return fail(objective.error());
  TuneResult out;
  out.params = params;
  const GammaRange range = defaultGammaRange(project, objective->move_time);
  if (out.params.gamma_min == 0) out.params.gamma_min = range.min;
  if (out.params.gamma_max == 0) out.params.gamma_max = range.max;
  if (out.params.gamma_max <= out.params.gamma_min) {
    return fail(ErrorCode::kInvalidArgument,
                "tune: the γ range is empty (gamma_min " + formatNumber(out.params.gamma_min) +
                    " rad/s, gamma_max " + formatNumber(out.params.gamma_max) +
                    " rad/s); set tune.gamma_min / tune.gamma_max");
  }
  out.limits = appliedLimits(project, params);
  return out;
}

// The log-spaced scan (in parallel) into out.scan and the project's own γ into
// out.project_point; returns the runs done.
Result<int> scanGamma(const io::Project& project, const StudyProgress& progress,
                      const std::atomic<bool>* cancel, TuneResult& out) {
  const TuneParams& tp = out.params;
  const int n = tp.scan_points;
  std::vector<Result<TunePoint>> scan(static_cast<std::size_t>(n), fail(ErrorCode::kCancelled, ""));
  std::atomic<int> done{0};
  // The scan and the project's own γ; the refinement's length is not known in advance, so it
  // reports one run more than done until the end.
  const int planned = n + 1;
  parallelFor(static_cast<std::size_t>(n), detail::studyThreads(tp.threads), [&](std::size_t i) {
    const double g =
        tp.gamma_min * std::pow(tp.gamma_max / tp.gamma_min, static_cast<double>(i) / (n - 1));
    scan[i] = evaluate(project, g, tp, out.limits, cancel);
    const int d = ++done;
    if (progress) progress(d, planned);
  });
  for (auto& s : scan) {
    if (!s) return fail(s.error());
    out.scan.push_back(std::move(*s));
  }
  auto own = evaluate(project, project.belt.compensation.gamma, tp, out.limits, cancel);
  if (!own) return fail(own.error());
  out.project_point = std::move(*own);
  const int count = ++done;
  if (progress) progress(count, planned);
  return count;
}

// The refinement around the scan's best point: every run goes to out.refinement and is
// reported; `best` the best point so far.
struct Refiner {
  const io::Project& project;
  const StudyProgress& progress;
  const std::atomic<bool>* cancel;
  TuneResult& out;
  int count;
  TunePoint best;

  Result<TunePoint> refine(double g) {
    auto pt = evaluate(project, g, out.params, out.limits, cancel);
    if (!pt) return pt;
    out.refinement.push_back(*pt);
    ++count;
    if (progress) progress(count, count + 1);
    return pt;
  }
  // Towards an infeasible neighbour: bisect the feasibility boundary (in log γ).
  Result<void> bisect(double ok, double bad) {
    for (int it = 0; it < kBoundaryIterations && std::abs(std::log(bad / ok)) > kRefineRelative;
         ++it) {
      const double mid = std::sqrt(ok * bad);
      auto pt = refine(mid);
      if (!pt) return fail(pt.error());
      if (pt->feasible()) {
        ok = mid;
        if (better(*pt, best)) best = *pt;
      } else {
        bad = mid;
      }
    }
    return {};
  }
  // Between feasible neighbours: golden-section search on the settling time over
  // [lo, hi] (log γ).
  Result<void> golden(double lo, double hi) {
    const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    auto p1 = refine(std::exp(x1));
    if (!p1) return fail(p1.error());
    auto p2 = refine(std::exp(x2));
    if (!p2) return fail(p2.error());
    while (hi - lo > kRefineRelative) {
      if (better(*p1, *p2)) {
        hi = x2, x2 = x1, p2 = p1, x1 = hi - phi * (hi - lo);
        p1 = refine(std::exp(x1));
        if (!p1) return fail(p1.error());
      } else {
        lo = x1, x1 = x2, p1 = p2, x2 = lo + phi * (hi - lo);
        p2 = refine(std::exp(x2));
        if (!p2) return fail(p2.error());
      }
    }
    for (const auto* p : {&*p1, &*p2}) {
      if (better(*p, best)) best = *p;
    }
    return {};
  }
};

}  // namespace

// Set up → scan → the best scan point → refine around it (bisection towards an infeasible
// neighbour, else golden section) → the recommendation and why.
Result<TuneResult> tuneGamma(const io::Project& project, const TuneParams& params,
                             const StudyProgress& progress, const std::atomic<bool>* cancel) {
  auto set_up = tuneSetUp(project, params);
  if (!set_up) return fail(set_up.error());
  TuneResult out = std::move(*set_up);
  const TuneParams& tp = out.params;
  auto done = scanGamma(project, progress, cancel, out);
  if (!done) return fail(done.error());

  std::size_t b = 0;
  for (std::size_t i = 1; i < out.scan.size(); ++i) {
    if (better(out.scan[i], out.scan[b])) b = i;
  }
  if (!std::isfinite(cost(out.scan[b]))) {
    const auto feasible =
        std::find_if(out.scan.begin(), out.scan.end(), [](const auto& p) { return p.feasible(); });
    out.reason = feasible == out.scan.end()
                     ? "no γ in [" + formatNumber(tp.gamma_min) + ", " +
                           formatNumber(tp.gamma_max) +
                           "] rad/s fits the limits; at the gentlest γ: " +
                           out.scan.front().violations.front()
                     : "no γ that fits the limits lets the load settle to " +
                           formatNumber(tp.tolerance) + " rad within the run";
    return out;
  }
  Refiner rf{project, progress, cancel, out, *done, out.scan[b]};
  const bool right_bad = b + 1 < out.scan.size() && !out.scan[b + 1].feasible();
  const bool left_bad = b > 0 && !out.scan[b - 1].feasible();
  if (right_bad) {
    if (auto r = rf.bisect(out.scan[b].gamma, out.scan[b + 1].gamma); !r) return fail(r.error());
  }
  if (left_bad) {
    if (auto r = rf.bisect(out.scan[b].gamma, out.scan[b - 1].gamma); !r) return fail(r.error());
  }
  if (!right_bad && !left_bad && b > 0 && b + 1 < out.scan.size()) {
    if (auto r = rf.golden(std::log(out.scan[b - 1].gamma), std::log(out.scan[b + 1].gamma)); !r) {
      return fail(r.error());
    }
  }
  out.at_scan_edge = b + 1 == out.scan.size() && rf.best.gamma >= out.scan.back().gamma;
  out.reason = right_bad ? "the largest γ that fits the limits (" +
                               out.scan[b + 1].violations.front() + " just above it)"
               : out.at_scan_edge ? "no limit binds up to the scan's end: the load settles "
                                    "sooner the larger γ; give a torque or torque-rate limit"
                                  : "the fastest settling γ within the limits";
  out.recommended = std::move(rf.best);
  if (progress) progress(rf.count, rf.count);
  return out;
}

Result<MaxLimitsResult> maxLimits(const io::Project& project, double gamma,
                                  const TuneParams& params, const std::atomic<bool>* cancel) {
  if (auto k = detail::requireBeltKind(project, "max-limits"); !k) return fail(k.error());
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  if (auto r = requireInRange("tune.gamma", gamma, compensation::kMinGamma, compensation::kMaxGamma,
                              "rad/s");
      !r)
    return fail(r.error());
  const TuneLimits lim = appliedLimits(project, params);
  MaxLimitsResult out;
  out.gamma = gamma;
  // Largest factor k on one limit (a_max or v_max, the moves' own ones too) whose run fits.
  auto largest = [&](bool accel, bool& unbounded) -> Result<std::optional<double>> {
    auto fits = [&](double k) -> Result<bool> {
      io::Project p = project;
      auto& m = p.belt.motion;
      (accel ? m.a_max : m.v_max) *= k;
      for (auto& mv : m.moves) {
        auto& x = accel ? mv.a_max : mv.v_max;
        if (x) *x *= k;
      }
      auto pt = evaluate(p, gamma, params, lim, cancel);
      if (!pt) return fail(pt.error());
      return pt->feasible();
    };
    double ok = 0, bad = 0;
    auto f1 = fits(1.0);
    if (!f1) return fail(f1.error());
    if (*f1) {
      ok = 1.0;
      for (double k = 2.0; k <= kMaxScale; k *= 2.0) {
        auto f = fits(k);
        if (!f) return fail(f.error());
        if (!*f) {
          bad = k;
          break;
        }
        ok = k;
      }
      if (bad == 0) {
        unbounded = true;
        return ok;
      }
    } else {
      bad = 1.0;
      for (double k = 0.5; k >= 1e-3; k *= 0.5) {
        auto f = fits(k);
        if (!f) return fail(f.error());
        if (*f) {
          ok = k;
          break;
        }
        bad = k;
      }
      if (ok == 0) return std::optional<double>{};
    }
    while (bad / ok - 1.0 > kRefineRelative) {
      const double mid = std::sqrt(ok * bad);
      auto f = fits(mid);
      if (!f) return fail(f.error());
      (*f ? ok : bad) = mid;
    }
    return ok;
  };
  auto ka = largest(true, out.a_max_unbounded);
  if (!ka) return fail(ka.error());
  if (*ka) out.max_a_max = **ka * project.belt.motion.a_max;
  auto kv = largest(false, out.v_max_unbounded);
  if (!kv) return fail(kv.error());
  if (*kv) out.max_v_max = **kv * project.belt.motion.v_max;
  return out;
}

}  // namespace flexteach::pipeline
