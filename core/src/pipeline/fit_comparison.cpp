// compareFits: the FRF fit against identifyBelt's time-domain fit (fit_frf_run.hpp).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "flexteach/pipeline/fit_frf_run.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::finiteOrNull;
using detail::kNaN;

using identification::BeltParam;
using nlohmann::json;

struct Side {
  double value = kNaN, std_error = kNaN, ci_low = kNaN, ci_high = kNaN;
};

// A parameter as one fit has it: identified (with its interval) or fixed (SE 0).
Side paramSide(const std::vector<identification::IdentifiedParam>& identified,
               const belt::BeltParams& params, BeltParam p) {
  for (const auto& q : identified) {
    if (q.param == p) return {q.value, q.std_error, q.ci_low, q.ci_high};
  }
  const double v = identification::getParam(params, p);
  return {v, 0.0, v, v};
}

bool isFree(const std::vector<identification::IdentifiedParam>& identified, BeltParam p) {
  return std::any_of(identified.begin(), identified.end(),
                     [p](const auto& q) { return q.param == p; });
}

FitComparisonRow makeRow(std::string name, std::string unit, const Side& f, const Side& t) {
  FitComparisonRow r;
  r.name = std::move(name);
  r.unit = std::move(unit);
  r.frf_value = f.value;
  r.frf_std_error = f.std_error;
  r.frf_ci_low = f.ci_low;
  r.frf_ci_high = f.ci_high;
  r.time_value = t.value;
  r.time_std_error = t.std_error;
  r.time_ci_low = t.ci_low;
  r.time_ci_high = t.ci_high;
  r.relative_difference = std::isfinite(f.value) && std::isfinite(t.value) && t.value != 0.0
                              ? (f.value - t.value) / std::abs(t.value)
                              : kNaN;
  r.intervals_overlap = f.ci_low <= t.ci_high && t.ci_low <= f.ci_high;
  return r;
}

// √(K_L/J_L)/2π of the time-domain fit with its delta-method SE from the two SEs and their
// correlation: (σ_f/f)² = ¼((σ_K/K)² + (σ_J/J)² − 2ρ (σ_K/K)(σ_J/J)).
Side timeAntiresonance(const identification::IdentifyResult& t) {
  const double K = t.params.K_L, J = t.params.J_L;
  Side s;
  s.value = std::sqrt(K / J) / (2 * std::numbers::pi);
  const Side k = paramSide(t.identified, t.params, BeltParam::kK_L);
  const Side j = paramSide(t.identified, t.params, BeltParam::kJ_L);
  double rho = 0.0;
  const auto index = [&](std::string_view n) -> Eigen::Index {
    const auto it = std::find(t.names.begin(), t.names.end(), n);
    return it == t.names.end() ? -1 : static_cast<Eigen::Index>(it - t.names.begin());
  };
  const Eigen::Index ik = index("K_L"), ij = index("J_L");
  if (ik >= 0 && ij >= 0 && ik < t.correlation.rows() && ij < t.correlation.cols()) {
    rho = t.correlation(ik, ij);
  }
  const double rk = k.std_error / K, rj = j.std_error / J;
  const double rel2 = 0.25 * (rk * rk + rj * rj - 2.0 * rho * rk * rj);
  s.std_error = s.value * std::sqrt(std::max(rel2, 0.0));
  s.ci_low = s.value - t.t_quantile * s.std_error;
  s.ci_high = s.value + t.t_quantile * s.std_error;
  return s;
}

}  // namespace

Result<FitComparison> compareFits(const identification::FitFrfResult& frf,
                                  const identification::IdentifyResult& time) {
  auto time_model = belt::makeBeltModel(time.params);
  if (!time_model) {
    return fail(time_model.error().withContext("the time-domain fit's identified model"));
  }
  FitComparison out;
  for (std::size_t i = 0; i < identification::kBeltParamCount; ++i) {
    const auto p = static_cast<BeltParam>(i);
    if (!isFree(frf.identified, p) && !isFree(time.identified, p)) continue;
    out.rows.push_back(makeRow(std::string(identification::beltParamName(p)),
                               std::string(identification::beltParamUnit(p)),
                               paramSide(frf.identified, frf.params, p),
                               paramSide(time.identified, time.params, p)));
    if (isFree(frf.identified, p) && isFree(time.identified, p) &&
        std::isfinite(out.rows.back().relative_difference)) {
      out.max_relative_difference =
          std::max(out.max_relative_difference, std::abs(out.rows.back().relative_difference));
    }
  }
  const auto interval = [](double v, double se, double t) {
    return Side{v, se, v - t * se, v + t * se};
  };
  out.rows.push_back(makeRow("delay", "s",
                             interval(frf.delay_s, frf.delay_std_error, frf.t_quantile),
                             interval(time.offset_s, time.offset_std_error, time.t_quantile)));
  const auto& a = frf.antiresonance_hz;
  out.rows.push_back(makeRow("antiresonance_hz", "Hz", {a.value, a.std_error, a.ci_low, a.ci_high},
                             timeAntiresonance(time)));
  const auto& r = frf.resonance_hz;
  const double fr = time_model->resonance_hz > 0.0 ? time_model->resonance_hz : kNaN;
  out.rows.push_back(makeRow("resonance_hz", "Hz", {r.value, r.std_error, r.ci_low, r.ci_high},
                             {fr, kNaN, kNaN, kNaN}));
  return out;
}

json toJson(const FitComparison& c) {
  json rows = json::array();
  for (const auto& r : c.rows) {
    rows.push_back({{"name", r.name},
                    {"unit", r.unit},
                    {"frf",
                     {{"value", finiteOrNull(r.frf_value)},
                      {"std_error", finiteOrNull(r.frf_std_error)},
                      {"ci95", {finiteOrNull(r.frf_ci_low), finiteOrNull(r.frf_ci_high)}}}},
                    {"time",
                     {{"value", finiteOrNull(r.time_value)},
                      {"std_error", finiteOrNull(r.time_std_error)},
                      {"ci95", {finiteOrNull(r.time_ci_low), finiteOrNull(r.time_ci_high)}}}},
                    {"relative_difference", finiteOrNull(r.relative_difference)},
                    {"intervals_overlap", r.intervals_overlap}});
  }
  return {{"rows", rows}, {"max_relative_difference", finiteOrNull(c.max_relative_difference)}};
}

std::string formatComparison(const FitComparison& c) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-17s %-10s %14s %12s %14s %12s %10s %s\n", "quantity", "unit",
                "frf", "± (95 %)", "time", "± (95 %)", "rel. diff", "overlap");
  out += line;
  for (const auto& r : c.rows) {
    std::snprintf(line, sizeof line, "%-17s %-10s %14.6g %12.3g %14.6g %12.3g %10.3g %s\n",
                  r.name.c_str(), r.unit.c_str(), r.frf_value, 0.5 * (r.frf_ci_high - r.frf_ci_low),
                  r.time_value, 0.5 * (r.time_ci_high - r.time_ci_low), r.relative_difference,
                  r.intervals_overlap ? "yes" : "no");
    out += line;
  }
  return out;
}

}  // namespace flexteach::pipeline
