#include "flexteach/pipeline/tune_gamma.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "flexteach/analysis/belt_analysis.hpp"
#include "flexteach/analysis/motor_limits.hpp"
#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/pipeline/run_belt.hpp"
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
  TuneLimits l = params.limits.value_or(TuneLimits{});
  if (!params.limits) {
    const auto& m = project.belt.motion.motor_limits;
    l.velocity = m.velocity;
    l.acceleration = m.acceleration;
    l.torque = m.torque;
  }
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
  // A point reads the compensated run's metrics and series only (below): no u = r run, no
  // analytic cross-check.
  options.uncompensated = false;
  options.analytic_check = false;
  if (p.belt.compensation.method == compensation::Method::kNone) {
    options.method = compensation::Method::kExact;  // γ means nothing without compensation
  }
  auto run = runBelt(p, options);
  if (!run) return fail(run.error());
  const analysis::BeltMetrics& m = run->metrics;
  TunePoint pt;
  pt.gamma = gamma;
  auto settle = detail::settlingTime(*run, params.tolerance);
  if (!settle) return fail(settle.error());
  pt.settling_time = *settle;
  pt.peak_torque = m.motor_max_abs_torque;
  pt.peak_torque_rate = detail::peakRate(run->compensated.motor_torque, run->objective.T);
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

double resolvedGammaMax(const io::Project& project) {
  const belt::BeltParams& d = project.belt.drive;
  const double omega_belt = std::sqrt(d.K_L * (d.J_M + d.J_L) / (d.J_M * d.J_L));
  return std::min(0.2 * std::numbers::pi / project.belt.motion.T, 10.0 * omega_belt);
}

}  // namespace

Result<void> TuneParams::validate() const {
  if (auto r = requirePositive("tune.tolerance", tolerance, "rad"); !r) return r;
  if (auto r = requireNonNegative("tune.gamma_min", gamma_min, "rad/s"); !r) return r;
  if (auto r = requireNonNegative("tune.gamma_max", gamma_max, "rad/s"); !r) return r;
  if (gamma_min > 0 && gamma_max > 0 && gamma_max <= gamma_min) {
    return fail(ErrorCode::kInvalidArgument, "tune.gamma_max (" + formatNumber(gamma_max) +
                                                 " rad/s) must exceed tune.gamma_min (" +
                                                 formatNumber(gamma_min) + " rad/s)");
  }
  if (scan_points < 5 || scan_points > 401) {
    return fail(ErrorCode::kInvalidArgument,
                "tune.scan_points must be in [5, 401], got " + std::to_string(scan_points));
  }
  if (auto r = requireInRange("tune.margin", margin, 0.0, 0.5, ""); !r) return r;
  if (threads < 0 || threads > 256) {
    return fail(ErrorCode::kInvalidArgument,
                "tune.threads must be in [0, 256], got " + std::to_string(threads));
  }
  if (limits) {
    const std::pair<const char*, const std::optional<double>*> fields[] = {
        {"tune.limits.velocity", &limits->velocity},
        {"tune.limits.acceleration", &limits->acceleration},
        {"tune.limits.torque", &limits->torque},
        {"tune.limits.torque_rate", &limits->torque_rate},
        {"tune.limits.spike", &limits->spike}};
    for (const auto& [name, value] : fields) {
      if (*value) {
        if (auto r = requirePositive(name, **value, ""); !r) return r;
      }
    }
  }
  return {};
}

Result<TuneResult> tuneGamma(const io::Project& project, const TuneParams& params,
                             const StudyProgress& progress, const std::atomic<bool>* cancel) {
  if (project.kind != io::ProjectKind::kBelt) {
    return fail(ErrorCode::kInvalidArgument, "tune needs a belt project");
  }
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  auto objective = trajectory::planTrajectory(project.belt.motion);
  if (!objective) return fail(objective.error());
  TuneResult out;
  out.params = params;
  if (out.params.gamma_min == 0) out.params.gamma_min = 2.0 / objective->move_time;
  if (out.params.gamma_max == 0) out.params.gamma_max = resolvedGammaMax(project);
  if (out.params.gamma_max <= out.params.gamma_min) {
    return fail(ErrorCode::kInvalidArgument,
                "tune: the γ range is empty (gamma_min " + formatNumber(out.params.gamma_min) +
                    " rad/s, gamma_max " + formatNumber(out.params.gamma_max) +
                    " rad/s); set tune.gamma_min / tune.gamma_max");
  }
  out.limits = appliedLimits(project, params);
  const TuneParams& tp = out.params;
  const int threads = detail::studyThreads(tp.threads);

  // Scan.
  const int n = tp.scan_points;
  std::vector<Result<TunePoint>> scan(static_cast<std::size_t>(n), fail(ErrorCode::kCancelled, ""));
  std::atomic<int> done{0};
  // The scan and the project's own γ; the refinement's length is not known in advance, so it
  // reports one run more than done until the end.
  const int planned = n + 1;
  parallelFor(static_cast<std::size_t>(n), threads, [&](std::size_t i) {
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
  {
    auto own = evaluate(project, project.belt.compensation.gamma, tp, out.limits, cancel);
    if (!own) return fail(own.error());
    out.project_point = std::move(*own);
  }
  int count = ++done;
  if (progress) progress(count, planned);
  auto refine = [&](double g) -> Result<TunePoint> {
    auto pt = evaluate(project, g, tp, out.limits, cancel);
    if (!pt) return pt;
    out.refinement.push_back(*pt);
    ++count;
    if (progress) progress(count, count + 1);
    return pt;
  };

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
  TunePoint best = out.scan[b];

  // Refinement: towards an infeasible neighbour, bisect the feasibility boundary (in log γ);
  // between feasible neighbours, golden-section search on the settling time.
  auto bisect = [&](double ok, double bad) -> Result<void> {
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
  };
  const bool right_bad = b + 1 < out.scan.size() && !out.scan[b + 1].feasible();
  const bool left_bad = b > 0 && !out.scan[b - 1].feasible();
  if (right_bad) {
    if (auto r = bisect(out.scan[b].gamma, out.scan[b + 1].gamma); !r) return fail(r.error());
  }
  if (left_bad) {
    if (auto r = bisect(out.scan[b].gamma, out.scan[b - 1].gamma); !r) return fail(r.error());
  }
  if (!right_bad && !left_bad && b > 0 && b + 1 < out.scan.size()) {
    double lo = std::log(out.scan[b - 1].gamma), hi = std::log(out.scan[b + 1].gamma);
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
  }
  out.at_scan_edge = b + 1 == out.scan.size() && best.gamma >= out.scan.back().gamma;
  out.reason = right_bad ? "the largest γ that fits the limits (" +
                               out.scan[b + 1].violations.front() + " just above it)"
               : out.at_scan_edge ? "no limit binds up to the scan's end: the load settles "
                                    "sooner the larger γ; give a torque or torque-rate limit"
                                  : "the fastest settling γ within the limits";
  out.recommended = std::move(best);
  if (progress) progress(count, count);
  return out;
}

Result<MaxLimitsResult> maxLimits(const io::Project& project, double gamma,
                                  const TuneParams& params, const std::atomic<bool>* cancel) {
  if (project.kind != io::ProjectKind::kBelt) {
    return fail(ErrorCode::kInvalidArgument, "max-limits needs a belt project");
  }
  if (auto v = project.belt.validate(); !v) return fail(v.error());
  if (auto v = params.validate(); !v) return fail(v.error());
  if (auto r = requireInRange("tune.gamma", gamma, 1e-3, 1e6, "rad/s"); !r) return fail(r.error());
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

nlohmann::json toJson(const TunePoint& p) {
  return {{"gamma_rad_s", p.gamma},
          {"settling_time_s", p.settling_time ? nlohmann::json(*p.settling_time) : nullptr},
          {"peak_torque_Nm", p.peak_torque},
          {"peak_torque_rate_Nm_s", p.peak_torque_rate},
          {"taught_peak_velocity_rad_s", p.taught_peak_velocity},
          {"taught_peak_acceleration_rad_s2", p.taught_peak_acceleration},
          {"motor_peak_velocity_rad_s", p.motor_peak_velocity},
          {"motor_peak_acceleration_rad_s2", p.motor_peak_acceleration},
          {"spike_height_rad_s", p.spike_height},
          {"residual_vibration_rad", p.residual_vibration},
          {"feasible", p.feasible()},
          {"violations", p.violations}};
}

nlohmann::json toJson(const TuneResult& r) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  nlohmann::json scan = nlohmann::json::array(), refinement = nlohmann::json::array();
  for (const auto& p : r.scan) scan.push_back(toJson(p));
  for (const auto& p : r.refinement) refinement.push_back(toJson(p));
  return {{"tolerance_rad", r.params.tolerance},
          {"gamma_min_rad_s", r.params.gamma_min},
          {"gamma_max_rad_s", r.params.gamma_max},
          {"margin", r.params.margin},
          {"limits",
           {{"velocity_rad_s", opt(r.limits.velocity)},
            {"acceleration_rad_s2", opt(r.limits.acceleration)},
            {"torque_Nm", opt(r.limits.torque)},
            {"torque_rate_Nm_s", opt(r.limits.torque_rate)},
            {"spike_rad_s", opt(r.limits.spike)}}},
          {"recommended", r.recommended ? toJson(*r.recommended) : nlohmann::json(nullptr)},
          {"reason", r.reason},
          {"at_scan_edge", r.at_scan_edge},
          {"project", r.project_point ? toJson(*r.project_point) : nlohmann::json(nullptr)},
          {"scan", scan},
          {"refinement", refinement}};
}

nlohmann::json toJson(const MaxLimitsResult& r) {
  auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nullptr; };
  return {{"gamma_rad_s", r.gamma},
          {"max_a_max_rad_s2", opt(r.max_a_max)},
          {"a_max_unbounded", r.a_max_unbounded},
          {"max_v_max_rad_s", opt(r.max_v_max)},
          {"v_max_unbounded", r.v_max_unbounded}};
}

}  // namespace flexteach::pipeline
