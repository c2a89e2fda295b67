// fitFrf's parameter checks, the checks of the measured FRF and its weights.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fit_frf_problem.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::identification {

std::string_view frfChannelName(FrfChannel c) {
  switch (c) {
    case FrfChannel::kMotor:
      return "motor";
    case FrfChannel::kLoad:
      return "load";
    case FrfChannel::kRatio:
      return "ratio";
  }
  return "?";
}

Result<void> FitFrfParams::validate() const {
  if (auto r = initial.validate(); !r) return r;
  if (auto r = detail::validateFreeParams("fit_frf", initial, free, bounds); !r) return r;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (channels[i] == channels[j]) {
        return fail(
            ErrorCode::kInvalidArgument,
            "fit_frf.channels lists " + std::string(frfChannelName(channels[i])) + " twice");
      }
    }
  }
  if (auto r = requireInRange("fit_frf.delay_initial_s", delay_initial_s, 0.0, 1.0, "s"); !r) {
    return r;
  }
  if (auto r = requireInRange("fit_frf.max_delay_samples", max_delay_samples, 0.0, 100.0, ""); !r) {
    return r;
  }
  if (auto r = requireNonNegative("fit_frf.f_min_hz", f_min_hz, "Hz"); !r) return r;
  if (!(f_max_hz > f_min_hz)) {
    return fail(ErrorCode::kInvalidArgument, "fit_frf.f_max_hz must be > f_min_hz (" +
                                                 formatNumber(f_min_hz) + " Hz), got " +
                                                 formatNumber(f_max_hz) + " Hz");
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    return fail(ErrorCode::kInvalidArgument,
                "fit_frf.rank_tolerance must be in (0, 1), got " + formatNumber(rank_tolerance));
  }
  if (auto r =
          requireInRange("fit_frf.noise_band_min_fraction", noise_band_min_fraction, 0.0, 1.0, "");
      !r) {
    return r;
  }
  if (!(max_noise_band > 0.0)) {  // +inf allowed: no line dropped
    return fail(ErrorCode::kInvalidArgument,
                "fit_frf.max_noise_band must be > 0 (inf: keep every line), got " +
                    formatNumber(max_noise_band));
  }
  if (max_evaluations < 0) {
    return fail(ErrorCode::kInvalidArgument,
                "fit_frf.max_evaluations must be >= 0, got " + std::to_string(max_evaluations));
  }
  return {};
}

namespace detail {

namespace {

tl::unexpected<Error> invalid(std::string message) {
  return fail(ErrorCode::kInvalidArgument, std::move(message));
}

Result<void> checkLines(const Eigen::VectorXd& f, double T) {
  if (f.size() == 0) return invalid("data.f_hz is empty: the FRF needs at least one line");
  const double nyquist = 0.5 / T;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const std::string at = "data.f_hz[" + std::to_string(i) + "]";
    if (!std::isfinite(f[i]) || !(f[i] > 0.0)) {
      return invalid(at + " must be finite and > 0 Hz, got " + formatNumber(f[i]));
    }
    if (f[i] > nyquist * (1.0 + 1e-12)) {
      return invalid(at + " = " + formatNumber(f[i]) + " Hz is above the Nyquist frequency " +
                     formatNumber(nyquist) + " Hz = 1/(2T)");
    }
    if (i > 0 && !(f[i] > f[i - 1])) {
      return invalid("data.f_hz is not strictly increasing at line " + std::to_string(i) + ": " +
                     formatNumber(f[i - 1]) + " Hz then " + formatNumber(f[i]) + " Hz");
    }
  }
  return {};
}

Result<void> checkChannel(std::string_view name, const FrfChannelData& c, Eigen::Index n) {
  const std::string ch = "data." + std::string(name);
  if (c.H.size() != n) {
    return invalid(ch + ".H has " + std::to_string(c.H.size()) + " lines but f_hz has " +
                   std::to_string(n));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(c.H[i].real()) || !std::isfinite(c.H[i].imag()) || std::abs(c.H[i]) == 0) {
      return invalid(ch + ".H[" + std::to_string(i) + "] must be finite and non-zero, got " +
                     formatNumber(c.H[i].real()) + " + " + formatNumber(c.H[i].imag()) + "j");
    }
  }
  if (c.coherence) {
    if (c.coherence->size() != n) {
      return invalid(ch + ".coherence has " + std::to_string(c.coherence->size()) +
                     " lines but f_hz has " + std::to_string(n));
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const double g = (*c.coherence)[i];
      if (!(g >= 0.0 && g <= 1.0)) {
        return invalid(ch + ".coherence[" + std::to_string(i) + "] must be in [0, 1], got " +
                       formatNumber(g));
      }
    }
  }
  if (c.noise_band) {
    if (c.noise_band->size() != n) {
      return invalid(ch + ".noise_band has " + std::to_string(c.noise_band->size()) +
                     " lines but f_hz has " + std::to_string(n));
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = (*c.noise_band)[i];
      if (!(e >= 0.0)) {
        return invalid(ch + ".noise_band[" + std::to_string(i) + "] must be >= 0 (or inf), got " +
                       formatNumber(e));
      }
    }
  }
  if (c.std_dev) {
    if (c.std_dev->size() != n) {
      return invalid(ch + ".std_dev has " + std::to_string(c.std_dev->size()) +
                     " lines but f_hz has " + std::to_string(n));
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = (*c.std_dev)[i];
      if (!(e >= 0.0)) {
        return invalid(ch + ".std_dev[" + std::to_string(i) + "] must be >= 0 (or inf), got " +
                       formatNumber(e));
      }
    }
  }
  if (c.averages && !(std::isfinite(*c.averages) && *c.averages >= 1.0)) {
    return invalid(ch + ".averages must be finite and >= 1, got " + formatNumber(*c.averages));
  }
  return {};
}

// σ/(√2|Ĥ|) for an absolute σ (the start of the reweighting), else the given noise band, else
// ε = √((1 − γ²)/(2 γ² N)) per line (∞ for γ² = 0); empty without coherence; N = 1 if absent.
Eigen::VectorXd relativeNoise(const FrfChannelData& c) {
  if (c.std_dev) {
    return (c.std_dev->array() / (std::sqrt(2.0) * c.H.array().abs())).matrix();
  }
  if (c.noise_band) return *c.noise_band;
  if (!c.coherence) return {};
  const double N = c.averages.value_or(1.0);
  Eigen::VectorXd eps(c.coherence->size());
  for (Eigen::Index i = 0; i < eps.size(); ++i) {
    const double g2 = (*c.coherence)[i];
    eps[i] = g2 > 0.0 ? std::sqrt(std::max(1.0 - g2, 1e-12) / (2.0 * g2 * N))
                      : std::numeric_limits<double>::infinity();
  }
  return eps;
}

// The channels to fit, in the order motor, load, ratio.
Result<std::vector<FrfChannel>> chosenChannels(const FrfData& d, const FitFrfParams& p) {
  std::vector<FrfChannel> out;
  for (FrfChannel c : {FrfChannel::kMotor, FrfChannel::kLoad, FrfChannel::kRatio}) {
    const bool given = c == FrfChannel::kMotor  ? d.motor.has_value()
                       : c == FrfChannel::kLoad ? d.load.has_value()
                                                : d.ratio.has_value();
    // By default a measured ratio is left out when motor and load are there: it carries their
    // information a second time (too narrow intervals) and the estimator's H1 ratio is biased.
    const bool asked = p.channels.empty()
                           ? given && !(c == FrfChannel::kRatio && d.motor && d.load)
                           : std::find(p.channels.begin(), p.channels.end(), c) != p.channels.end();
    if (!asked) continue;
    if (!given && !(c == FrfChannel::kRatio && d.motor && d.load)) {
      return invalid("fit_frf.channels asks for the " + std::string(frfChannelName(c)) +
                     " channel, which the data does not have" +
                     (c == FrfChannel::kRatio ? " (nor both motor and load to form it)" : ""));
    }
    out.push_back(c);
  }
  if (out.empty()) {
    return invalid("the FRF has no channel to fit: give data.motor, data.load or data.ratio");
  }
  return out;
}

// Coherence and N given for every source channel or for none.
Result<void> checkConsistent(
    const std::vector<std::pair<std::string_view, const FrfChannelData*>>& s) {
  for (bool coherence : {true, false}) {
    std::string with, without;
    for (const auto& [name, c] : s) {
      const bool has = c->noise_band.has_value() || c->std_dev.has_value() ||
                       (coherence ? c->coherence.has_value() : c->averages.has_value());
      std::string& list = has ? with : without;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (!with.empty() && !without.empty()) {
      const std::string what = coherence ? "coherence" : "averages (N)";
      return invalid(what + " is given for " + with + " but not for " + without +
                     ": give it for every fitted channel or for none (weighted and unweighted "
                     "channels have no common scale)");
    }
  }
  return {};
}

// The ratio alone fixes only K_L/J_L and D_L/J_L (in continuous time exactly).
Result<void> checkRatioIdentifiable(const FitFrfParams& p) {
  std::string list;
  int scale = 0;
  for (BeltParam q : p.free) {
    if (q == BeltParam::kKp || q == BeltParam::kKv || q == BeltParam::kJ_M) {
      list += (list.empty() ? "" : ", ") + std::string(beltParamName(q));
    } else {
      ++scale;
    }
  }
  if (!list.empty()) {
    return fail(ErrorCode::kInfeasible,
                "not identifiable from the ratio channel alone: " + list +
                    " (the ratio θ_L/θ_M = K_L/(J_L s² + D_L s + K_L) does not depend on them); "
                    "fix them at their project values, or fit the motor or load channel too");
  }
  if (scale == 3) {
    return fail(ErrorCode::kInfeasible,
                "not identifiable from the ratio channel alone: J_L, K_L, D_L together (the ratio "
                "fixes only K_L/J_L and D_L/J_L); fix one of them, or fit the motor or load "
                "channel too");
  }
  return {};
}

FrfFitChannel makeChannel(FrfChannel c, const FrfData& d, const Eigen::Array<bool, -1, 1>& band,
                          double max_eps) {
  FrfFitChannel out;
  out.channel = c;
  Eigen::VectorXd eps;
  bool has_n = false;
  if (c == FrfChannel::kRatio && !d.ratio) {
    out.measured = d.load->H.cwiseQuotient(d.motor->H);
    const Eigen::VectorXd em = relativeNoise(*d.motor), el = relativeNoise(*d.load);
    if (em.size() > 0) eps = (em.array().square() + el.array().square()).sqrt().matrix();
    has_n = d.motor->averages.has_value() || d.motor->noise_band.has_value() ||
            d.motor->std_dev.has_value();
  } else {
    const FrfChannelData& src = c == FrfChannel::kMotor  ? *d.motor
                                : c == FrfChannel::kLoad ? *d.load
                                                         : *d.ratio;
    out.measured = src.H;
    eps = relativeNoise(src);
    has_n = src.averages.has_value() || src.noise_band.has_value() || src.std_dev.has_value();
    if (src.std_dev) out.sigma = *src.std_dev;
  }
  out.log_measured = out.measured.array().log().matrix();
  const Eigen::Index n = out.measured.size();
  out.weight = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!band[i]) continue;
    out.weight[i] = eps.size() == 0 ? 1.0 : eps[i] > max_eps ? 0.0 : 1.0 / eps[i];  // ε = ∞: 0
    if (out.weight[i] > 0.0) out.lines.push_back(i);
  }
  if (has_n) out.eps = eps;
  return out;
}

}  // namespace

Result<FrfPrepared> prepareFrfData(const FrfData& d, const FitFrfParams& p) {
  if (auto r = requirePositive("data.T", d.T, "s"); !r) return fail(r.error());
  if (auto r = checkLines(d.f_hz, d.T); !r) return fail(r.error());
  const Eigen::Index n = d.f_hz.size();
  auto chosen = chosenChannels(d, p);
  if (!chosen) return fail(chosen.error());
  for (auto [name, c] :
       {std::pair{"motor", &d.motor}, std::pair{"load", &d.load}, std::pair{"ratio", &d.ratio}}) {
    if (!*c) continue;
    if (auto r = checkChannel(name, **c, n); !r) return fail(r.error());
  }
  std::vector<std::pair<std::string_view, const FrfChannelData*>> sources;
  for (FrfChannel c : *chosen) {
    if (c == FrfChannel::kMotor || (c == FrfChannel::kRatio && !d.ratio)) {
      sources.emplace_back("motor", &*d.motor);
    }
    if (c == FrfChannel::kLoad || (c == FrfChannel::kRatio && !d.ratio)) {
      sources.emplace_back("load", &*d.load);
    }
    if (c == FrfChannel::kRatio && d.ratio) sources.emplace_back("ratio", &*d.ratio);
  }
  if (auto r = checkConsistent(sources); !r) return fail(r.error());

  FrfPrepared out;
  out.T = d.T;
  out.omega = 2.0 * std::numbers::pi * d.f_hz;
  const Eigen::Array<bool, -1, 1> band =
      d.f_hz.array() >= p.f_min_hz && d.f_hz.array() <= p.f_max_hz;
  out.band_lines = static_cast<std::size_t>(band.count());
  Eigen::Array<bool, -1, 1> used = Eigen::Array<bool, -1, 1>::Constant(n, false);
  for (FrfChannel c : *chosen) {
    out.channels.push_back(makeChannel(c, d, band, p.max_noise_band));
    for (Eigen::Index i : out.channels.back().lines) used[i] = true;
    if (c != FrfChannel::kRatio) out.fit_delay = p.fit_delay;
  }
  const std::size_t p_count = p.free.size() + (out.fit_delay ? 1 : 0);
  const auto lines = static_cast<std::size_t>(used.count());
  if (lines < 2 * p_count) {
    return invalid("too few lines to fit: " + std::to_string(lines) + " lines with weight > 0 in " +
                   formatNumber(p.f_min_hz) + " … " + formatNumber(p.f_max_hz) +
                   " Hz, at least 2 × " + std::to_string(p_count) +
                   " (free parameters and delay) are needed");
  }
  if (chosen->size() == 1 && chosen->front() == FrfChannel::kRatio) {
    if (auto r = checkRatioIdentifiable(p); !r) return fail(r.error());
  }
  return out;
}

}  // namespace detail

}  // namespace flexteach::identification
