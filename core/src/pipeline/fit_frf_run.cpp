#include "flexteach/pipeline/fit_frf_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "flexteach/belt/belt_model.hpp"
#include "record_support.hpp"

namespace flexteach::pipeline {

namespace {
using detail::finiteOrNull;
using detail::kNaN;

using identification::BeltParam;
using nlohmann::json;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(finiteOrNull(v[i]));
  return a;
}

// arg H in degrees, unwrapped along the lines.
Eigen::VectorXd phaseDeg(const Eigen::VectorXcd& H) {
  Eigen::VectorXd p(H.size());
  double offset = 0.0;
  for (Eigen::Index i = 0; i < H.size(); ++i) {
    const double a = std::arg(H[i]);
    if (i > 0) {
      const double prev = p[i - 1] / kRadToDeg - offset;
      const double jump = a - prev;
      if (jump > std::numbers::pi) offset -= 2 * std::numbers::pi;
      if (jump < -std::numbers::pi) offset += 2 * std::numbers::pi;
    }
    p[i] = (a + offset) * kRadToDeg;
  }
  return p;
}

// σ_i = √(mean σ_H²) over the lines i − h … i + h (clipped at the ends); see
// FrfChannelRoles::noise_half_width for why the spread is averaged and not divided by |Ĥ| here.
Eigen::VectorXd smoothedStdDev(const excitation::FrfChannel& c, int half_width) {
  const Eigen::Index n = c.H.size();
  Eigen::VectorXd var(n), sd(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = c.std_dev[i];
    var[i] = std::isfinite(s) ? s * s : std::numeric_limits<double>::infinity();
  }
  const Eigen::Index h = half_width;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, i - h), hi = std::min(n - 1, i + h);
    const auto k = static_cast<double>(hi - lo + 1);
    sd[i] = std::sqrt(var.segment(lo, hi - lo + 1).sum() / k);
    if (!(sd[i] >= 0.0)) sd[i] = std::numeric_limits<double>::infinity();
  }
  return sd;
}

Result<identification::FrfChannelData> mapChannel(const excitation::FrfChannel& c,
                                                  Eigen::Index lines, int averages, bool spread,
                                                  int half_width, const char* what) {
  if (c.H.size() != lines || c.coherence.size() != lines) {
    return fail(ErrorCode::kInvalidArgument, std::string("frf.f_hz: the ") + what +
                                                 " channel has " + std::to_string(c.H.size()) +
                                                 " lines, f_hz " + std::to_string(lines));
  }
  identification::FrfChannelData d;
  d.H = c.H;
  d.coherence = c.coherence;
  d.averages = static_cast<double>(averages);
  if (spread && c.std_dev.size() == lines && averages >= 2) {
    d.std_dev = smoothedStdDev(c, half_width);
  }
  return d;
}

json modal(const identification::ModalEstimate& m) {
  return {{"value", finiteOrNull(m.value)},
          {"std_error", finiteOrNull(m.std_error)},
          {"ci95", {finiteOrNull(m.ci_low), finiteOrNull(m.ci_high)}}};
}

json fitChannelJson(const identification::FrfChannelFit& c, const Eigen::VectorXd& f_hz) {
  json lines = {{"f_hz", vec(f_hz)},
                {"measured_magnitude", vec(c.measured.cwiseAbs())},
                {"measured_phase_deg", vec(phaseDeg(c.measured))},
                {"model_magnitude", vec(c.model.cwiseAbs())},
                {"model_phase_deg", vec(phaseDeg(c.model))},
                {"noise_band", vec(c.noise_band)},
                {"weight", vec(c.weight)}};
  return {{"channel", identification::frfChannelName(c.channel)},
          {"rms_log_magnitude", finiteOrNull(c.rms_log_magnitude)},
          {"rms_phase_rad", finiteOrNull(c.rms_phase_rad)},
          {"within_noise_band", finiteOrNull(c.within_noise_band)},
          {"lines", lines}};
}

json matrixJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(finiteOrNull(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

Result<identification::FrfData> frfDataFromEstimate(const excitation::Frf& frf, double T,
                                                    const FrfChannelRoles& roles) {
  if (!(std::isfinite(T) && T > 0.0)) {
    return fail(ErrorCode::kInvalidArgument, "T must be finite and > 0 s");
  }
  const Eigen::Index n = frf.f_hz.size();
  if (n == 0) return fail(ErrorCode::kInvalidArgument, "frf.f_hz: the estimate has no line");
  if (roles.noise_half_width < 0 || roles.noise_half_width > 1000) {
    return fail(ErrorCode::kInvalidArgument, "roles.noise_half_width must be in [0, 1000], got " +
                                                 std::to_string(roles.noise_half_width));
  }
  if (frf.averages < 1) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.averages must be >= 1, got " + std::to_string(frf.averages));
  }
  const FrfChannelRoles defaults;
  identification::FrfData data;
  data.f_hz = frf.f_hz;
  data.T = T;
  const auto pick = [&](const std::optional<std::size_t>& index,
                        const std::optional<std::size_t>& default_index, const char* what,
                        std::optional<identification::FrfChannelData>& out) -> Result<void> {
    if (!index) return {};
    if (*index >= frf.channels.size()) {
      if (index == default_index) return {};  // a default role the estimate does not have
      return fail(ErrorCode::kInvalidArgument,
                  std::string("roles.") + what + " = " + std::to_string(*index) +
                      " is not a channel of the estimate (" + std::to_string(frf.channels.size()) +
                      " channels)");
    }
    auto c = mapChannel(frf.channels[*index], n, frf.averages, roles.period_spread,
                        roles.noise_half_width, what);
    if (!c) return fail(c.error());
    out = std::move(*c);
    return {};
  };
  if (auto r = pick(roles.motor, defaults.motor, "motor", data.motor); !r) return fail(r.error());
  if (auto r = pick(roles.load, defaults.load, "load", data.load); !r) return fail(r.error());
  if (roles.ratio && frf.ratio) {
    auto c = mapChannel(*frf.ratio, n, frf.averages, roles.period_spread, roles.noise_half_width,
                        "ratio");
    if (!c) return fail(c.error());
    data.ratio = std::move(*c);
  }
  if (!data.motor && !data.load && !data.ratio) {
    return fail(ErrorCode::kInvalidArgument, "roles: no channel of the estimate is mapped");
  }
  return data;
}

json toJson(const identification::FitFrfResult& f) {
  json params = json::array();
  for (const auto& p : f.identified) {
    params.push_back({{"name", identification::beltParamName(p.param)},
                      {"unit", identification::beltParamUnit(p.param)},
                      {"initial", p.initial},
                      {"value", p.value},
                      {"std_error", finiteOrNull(p.std_error)},
                      {"ci95", {finiteOrNull(p.ci_low), finiteOrNull(p.ci_high)}},
                      {"at_bound", p.at_bound}});
  }
  json channels = json::array();
  json fractions = json::object();
  for (const auto& c : f.channels) {
    channels.push_back(fitChannelJson(c, f.f_hz));
    fractions[std::string(identification::frfChannelName(c.channel))] =
        finiteOrNull(c.within_noise_band);
  }
  json warnings = json::array();
  for (const auto& w : f.warnings) warnings.push_back({{"code", w.code}, {"message", w.message}});
  const auto& d = f.params;
  return {
      {"parameters", params},
      {"delay",
       {{"s", f.delay_s},
        {"initial_s", f.delay_initial_s},
        {"std_error", finiteOrNull(f.delay_std_error)},
        {"fitted", f.delay_fitted}}},
      {"resonance",
       {{"has", f.has_resonance},
        {"hz", modal(f.resonance_hz)},
        {"zeta", modal(f.resonance_zeta)}}},
      {"antiresonance", {{"hz", modal(f.antiresonance_hz)}, {"zeta", modal(f.antiresonance_zeta)}}},
      {"noise_band",
       {{"within_2_bands", finiteOrNull(f.within_noise_band)}, {"channels", fractions}}},
      {"channels", channels},
      {"correlation", {{"names", f.names}, {"matrix", matrixJson(f.correlation)}}},
      {"band_lines", f.band_lines},
      {"condition_number", finiteOrNull(f.condition_number)},
      {"sigma", finiteOrNull(f.sigma)},
      {"t_quantile", finiteOrNull(f.t_quantile)},
      {"residuals", f.residuals},
      {"starts", f.starts},
      {"iterations", f.iterations},
      {"evaluations", f.evaluations},
      {"converged", f.converged},
      {"stop_reason", f.stop_reason},
      {"drive",
       {{"Kp", d.Kp},
        {"Kv", d.Kv},
        {"J_M", d.J_M},
        {"J_L", d.J_L},
        {"K_L", d.K_L},
        {"D_L", d.D_L}}},
      {"warnings", warnings}};
}

}  // namespace flexteach::pipeline
