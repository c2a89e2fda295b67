#include "flexteach/laplace/talbot.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::laplace {

namespace {

struct TalbotValue {
  double f = 0.0;
  double roundoff = 0.0;
  bool finite = true;
  Complex bad;
};

TalbotValue talbotOne(const Transform& F, double t, int M) {
  TalbotValue out;
  const double r = 2.0 * M / (5.0 * t);
  const Complex f0 = F(Complex(r, 0.0));
  if (!std::isfinite(f0.real()) || !std::isfinite(f0.imag())) {
    out.finite = false;
    out.bad = Complex(r, 0.0);
    return out;
  }
  double sum = 0.5 * f0.real() * std::exp(r * t);
  double abs_max = std::abs(f0) * std::exp(r * t);
  for (int j = 1; j < M; ++j) {
    const double th = j * std::numbers::pi / M;
    const double cot = std::cos(th) / std::sin(th);
    const Complex s(r * th * cot, r * th);
    const double sig = th + (th * cot - 1.0) * cot;
    const Complex v = F(s);
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
      out.finite = false;
      out.bad = s;
      return out;
    }
    const Complex term = std::exp(t * s) * v * Complex(1.0, sig);
    abs_max = std::max(abs_max, std::abs(term));
    sum += term.real();
  }
  out.f = r / M * sum;
  out.roundoff = 4.0 * std::numeric_limits<double>::epsilon() * r * abs_max;
  return out;
}

}  // namespace

Result<void> TalbotOptions::validate() const {
  if (M < 12 || M > 80) {
    return failAt(ErrorCode::kInvalidArgument, "ilt.M",
                  "ilt.M must be in [12, 80], got " + std::to_string(M));
  }
  if (threads < 1 || threads > 64) {
    return failAt(ErrorCode::kInvalidArgument, "ilt.threads",
                  "ilt.threads must be in [1, 64], got " + std::to_string(threads));
  }
  return {};
}

Result<IltResult> talbotInvert(const Transform& F, const std::vector<double>& t,
                               const TalbotOptions& options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  if (!F) return fail(ErrorCode::kInvalidArgument, "the transform F(s) is empty");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !(t[i] > 0)) {
      return fail(ErrorCode::kInvalidArgument,
                  "t[" + std::to_string(i) + "] must be > 0 s, got " + formatNumber(t[i]));
    }
  }
  IltResult out;
  out.points.resize(t.size());
  std::vector<char> bad(t.size(), 0);
  std::vector<Complex> where(t.size());
  std::atomic<bool> cancelled{false};
  parallelFor(t.size(), options.threads, [&](std::size_t i) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      cancelled = true;
      return;
    }
    const TalbotValue v = talbotOne(F, t[i], options.M);
    const TalbotValue v8 = talbotOne(F, t[i], options.M - 8);
    if (!v.finite || !v8.finite) {
      bad[i] = 1;
      where[i] = v.finite ? v8.bad : v.bad;
      return;
    }
    IltPoint& p = out.points[i];
    p.t = t[i];
    p.f = v.f;
    p.truncation_error = v.f - v8.f;
    p.roundoff_error = v.roundoff;
    p.error_estimate = std::abs(p.truncation_error) + p.roundoff_error;
    p.k = options.M;
  });
  if (cancelled) return fail(ErrorCode::kCancelled, "inverse Laplace transform cancelled");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (bad[i]) {
      return fail(ErrorCode::kInvalidArgument,
                  "the transform F(s) is not finite at s = " + formatNumber(where[i].real()) +
                      " + " + formatNumber(where[i].imag()) + "j (t = " + formatNumber(t[i]) +
                      " s)");
    }
  }
  for (const IltPoint& p : out.points) {
    out.k_reached = std::max(out.k_reached, p.k);
    out.max_error_estimate = std::max(out.max_error_estimate, p.error_estimate);
  }
  return out;
}

}  // namespace flexteach::laplace
