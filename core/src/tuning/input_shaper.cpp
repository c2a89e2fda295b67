#include "flexteach/tuning/input_shaper.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "flexteach/common/validate.hpp"

namespace flexteach::tuning {

std::string_view shaperName(ShaperType type) {
  switch (type) {
    case ShaperType::kZv:
      return "ZV";
    case ShaperType::kZvd:
      return "ZVD";
    case ShaperType::kEi:
      return "EI";
    case ShaperType::kMzv:
      return "MZV";
  }
  return "?";
}

Result<void> ShaperParams::validate() const {
  if (!std::isfinite(frequency_hz) || frequency_hz <= 0) {
    return fail(
        ErrorCode::kInvalidArgument,
        "shaper.frequency must be a finite number > 0 Hz, got " + formatNumber(frequency_hz));
  }
  if (!std::isfinite(damping) || damping < 0 || damping >= 1) {
    return fail(ErrorCode::kInvalidArgument,
                "shaper.damping must be in [0, 1), got " + formatNumber(damping));
  }
  if (!std::isfinite(vibration_tolerance) || vibration_tolerance <= 0 || vibration_tolerance >= 1) {
    return fail(ErrorCode::kInvalidArgument, "shaper.vibration_tolerance must be in (0, 1), got " +
                                                 formatNumber(vibration_tolerance));
  }
  return {};
}

Result<InputShaper> designShaper(const ShaperParams& p) {
  if (auto v = p.validate(); !v) return fail(v.error());
  const double zeta = p.damping;
  const double df = std::sqrt(1.0 - zeta * zeta);
  const double td = 1.0 / (p.frequency_hz * df);  // damped period, s
  const double k = std::exp(-zeta * std::numbers::pi / df);
  InputShaper s{p.type, p.frequency_hz, zeta, {}};
  switch (p.type) {
    case ShaperType::kZv:
      s.impulses = {{0.0, 1.0}, {0.5 * td, k}};
      break;
    case ShaperType::kZvd:
      s.impulses = {{0.0, 1.0}, {0.5 * td, 2.0 * k}, {td, k * k}};
      break;
    case ShaperType::kEi: {
      const double v = p.vibration_tolerance;
      s.impulses = {
          {0.0, 0.25 * (1 + v)}, {0.5 * td, 0.5 * (1 - v) * k}, {td, 0.25 * (1 + v) * k * k}};
      break;
    }
    case ShaperType::kMzv: {
      const double km = std::exp(-0.75 * zeta * std::numbers::pi / df);
      const double a1 = 1.0 - 1.0 / std::numbers::sqrt2;
      s.impulses = {
          {0.0, a1}, {0.375 * td, (std::numbers::sqrt2 - 1.0) * km}, {0.75 * td, a1 * km * km}};
      break;
    }
  }
  double sum = 0.0;
  for (const Impulse& i : s.impulses) sum += i.a;
  for (Impulse& i : s.impulses) i.a /= sum;
  return s;
}

double residualVibrationRatio(const InputShaper& shaper, double frequency_hz, double damping) {
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  const double wd = w * std::sqrt(1.0 - damping * damping);
  const double tn = shaper.duration();
  std::complex<double> sum = 0.0;
  for (const Impulse& i : shaper.impulses) {
    // e^{−ζω(t_n − t_i)} keeps the exponent <= 0 (no overflow for long shapers).
    sum += i.a * std::exp(-damping * w * (tn - i.t)) * std::polar(1.0, wd * i.t);
  }
  return std::abs(sum);
}

Eigen::VectorXd shapeObjective(const InputShaper& shaper, const trajectory::PiecewiseQuadratic& r,
                               double T, Eigen::Index n) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  const double r0 = r.evaluate(0.0).pos;
  const double end = r.endTime();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = T * static_cast<double>(k);
    double v = 0.0;
    for (const Impulse& i : shaper.impulses) {
      const double tau = t - i.t;
      v += i.a * (tau <= 0.0 ? r0 : tau >= end ? r.finalPosition() : r.evaluate(tau).pos);
    }
    out[k] = v;
  }
  return out;
}

}  // namespace flexteach::tuning
