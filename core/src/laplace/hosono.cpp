#include "flexteach/laplace/hosono.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/laplace/hosono_pair.hpp"

namespace flexteach::laplace {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The evaluations F(s_n), s_n = (a + j(n − ½)π)/t, n = 1…, made on demand and cached, and the
// two series built from them: F_n = (−1)^n Im F(s_n) (for f) and (−1)^n Im(s_n F(s_n)) (for the
// inverse of sF, i.e. f′ at t > 0), with Σ|F(s_n)| and Σ|s_n F(s_n)|. Sharing one cache between f
// and f′ halves the (transcendental) work when both are wanted at the same t.
class Terms {
 public:
  Terms(const Transform& F, double t, double a) : F_(F), t_(t), a_(a) {
    values_.push_back(0.0);
    derivative_.push_back(0.0);
  }

  // Makes the terms 1 … n available; false when F is not finite (bad() tells where).
  bool ensure(int n) {
    values_.reserve(static_cast<std::size_t>(n) + 1);
    derivative_.reserve(static_cast<std::size_t>(n) + 1);
    while (static_cast<int>(values_.size()) <= n) {
      const int i = static_cast<int>(values_.size());
      const Complex s((a_) / t_, (i - 0.5) * std::numbers::pi / t_);
      const Complex v = F_(s);
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
        bad_ = s;
        return false;
      }
      const double sign = i % 2 == 0 ? 1.0 : -1.0;
      const Complex sv = s * v;
      // |v| as √(norm): no hypot (terms below 1e−154 underflow to 0, irrelevant to the floor).
      const double av = std::sqrt(std::norm(v));
      abs_sum_ += av;
      derivative_abs_sum_ += std::sqrt(std::norm(s)) * av;
      values_.push_back(sign * v.imag());
      derivative_.push_back(sign * sv.imag());
    }
    return true;
  }
  [[nodiscard]] const std::vector<double>& series(bool derivative) const {
    return derivative ? derivative_ : values_;
  }
  [[nodiscard]] double absSum(bool derivative) const {
    return derivative ? derivative_abs_sum_ : abs_sum_;
  }
  [[nodiscard]] Complex bad() const { return bad_; }
  [[nodiscard]] double t() const { return t_; }

 private:
  const Transform& F_;
  double t_, a_;
  std::vector<double> values_, derivative_;
  double abs_sum_ = 0.0, derivative_abs_sum_ = 0.0;
  Complex bad_;
};

// (e^a/t)[Σ_{n<k} F_n + 2^(−m−1) Σ_{n≤m} A_{m,n} F_{k+n}], with the partial sum Σ_{n<k} given.
double eulerValue(const std::vector<double>& terms, double head, int k,
                  const std::vector<double>& weights, double scale) {
  const int m = static_cast<int>(weights.size()) - 1;
  double tail = 0.0;
  for (int n = m; n >= 0; --n) {
    tail += weights[static_cast<std::size_t>(n)] * terms[static_cast<std::size_t>(k + n)];
  }
  return scale * (head + std::ldexp(tail, -(m + 1)));
}

struct Single {
  double f = 0.0, f_next_m = 0.0, roundoff = 0.0;
  int k = 0;
  bool converged = true;
};

// One inversion (of F, or of sF when `derivative`) at the terms' time t with the options' a, m;
// k fixed or adaptive. The terms are extended as needed (and stay cached for the other series).
Result<Single> invertOne(Terms& terms, bool derivative, const HosonoOptions& o, bool adaptive,
                         const std::vector<double>& w, const std::vector<double>& w1) {
  const double t = terms.t();
  const double scale = std::exp(o.a) / t;
  int k = o.k;
  double head = 0.0;  // Σ_{n=1}^{k−1} F_n
  int head_to = 0;    // head sums n = 1 … head_to
  Single out;
  double previous = 0.0;  // f^(k/2,m) in the adaptive mode
  bool has_previous = false;
  double previous_step = HUGE_VAL;  // |f^(k/2,m) − f^(k/4,m)|
  for (;;) {
    if (!terms.ensure(k + o.m + 1)) {
      const Complex s = terms.bad();
      return fail(ErrorCode::kInvalidArgument,
                  "the transform F(s) is not finite at s = " + formatNumber(s.real()) + " + " +
                      formatNumber(s.imag()) + "j (t = " + formatNumber(t) + " s)");
    }
    const std::vector<double>& series = terms.series(derivative);
    for (int n = head_to + 1; n <= k - 1; ++n) head += series[static_cast<std::size_t>(n)];
    head_to = k - 1;
    out.f = eulerValue(series, head, k, w, scale);
    out.f_next_m = eulerValue(series, head, k, w1, scale);
    out.k = k;
    out.roundoff = 8.0 * kEps * scale * terms.absSum(derivative);
    double trunc = std::abs(out.f_next_m - out.f);
    double step = HUGE_VAL;
    if (adaptive && has_previous) {
      // Irregular F_n (delays, kinks): the m+1 difference under-reads; the change from k/2 to k
      // over-reads an algebraic rate. Use the larger.
      step = std::abs(out.f - previous);
      if (step > trunc) {
        trunc = step;
        out.f_next_m = out.f + (out.f_next_m >= out.f ? step : -step);
      }
    }
    // Two consecutive doublings must agree (an oscillating convergence can make one step small
    // by chance).
    if (!adaptive || (has_previous && trunc <= o.tolerance && previous_step <= 16 * o.tolerance)) {
      out.converged = true;
      return out;
    }
    previous_step = step;
    previous = out.f;
    has_previous = true;
    if (k >= o.k_max) {
      out.converged = false;
      return out;
    }
    k = std::min(2 * k, o.k_max);
  }
}

// The full point (value, estimates) of one series at t from its cached terms; the
// discretisation estimate uses a separate set of terms at 3t.
Result<IltPoint> invertPoint(Terms& terms, bool derivative, const Transform& F,
                             const HosonoOptions& o, const std::vector<double>& w,
                             const std::vector<double>& w1) {
  auto r = invertOne(terms, derivative, o, o.adaptive, w, w1);
  if (!r) return fail(r.error());
  IltPoint p;
  p.t = terms.t();
  p.f = r->f;
  p.truncation_error = r->f_next_m - r->f;
  p.roundoff_error = r->roundoff;
  p.k = r->k;
  p.converged = r->converged;
  if (o.estimate_discretisation) {
    // Scaled by e^(−2a): the base k is accurate enough for f(3t) (and costs far less).
    Terms terms3(F, 3.0 * p.t, o.a);
    auto r3 = invertOne(terms3, derivative, o, false, w, w1);
    if (!r3) return fail(r3.error());
    p.discretisation_error = -std::exp(-2.0 * o.a) * r3->f;
    if (o.correct_discretisation) {
      p.f -= p.discretisation_error;
      p.discretisation_error = std::exp(-4.0 * o.a) * r3->f;
    }
  }
  p.error_estimate =
      std::abs(p.discretisation_error) + std::abs(p.truncation_error) + p.roundoff_error;
  return p;
}

void summarise(IltResult& out, const std::vector<char>& want, char bit) {
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    if (!(want.empty() || (want[i] & bit))) continue;
    const IltPoint& p = out.points[i];
    out.k_reached = std::max(out.k_reached, p.k);
    out.tolerance_met = out.tolerance_met && p.converged;
    out.max_error_estimate = std::max(out.max_error_estimate, p.error_estimate);
  }
}

Result<void> checkTimes(const std::vector<double>& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !(t[i] > 0)) {
      return fail(ErrorCode::kInvalidArgument,
                  "t[" + std::to_string(i) + "] must be > 0 s, got " + formatNumber(t[i]));
    }
  }
  return {};
}

// The shared driver: for each t the wanted series (bit 1: f, bit 2: the inverse of sF) from one
// cache of evaluations. Time points are handed out dynamically (their cost varies by orders of
// magnitude in the adaptive mode: k from 20 to k_max), so the threads stay balanced.
Result<IltPairResult> invertShared(const Transform& F, const std::vector<double>& t,
                                   const std::vector<char>& want, const HosonoOptions& options,
                                   const HosonoOptions& derivative_options) {
  const std::vector<double> w = eulerWeights(options.m);
  const std::vector<double> w1 = eulerWeights(options.m + 1);
  const bool same_m = derivative_options.m == options.m;
  const std::vector<double> dw = same_m ? w : eulerWeights(derivative_options.m);
  const std::vector<double> dw1 = same_m ? w1 : eulerWeights(derivative_options.m + 1);
  IltPairResult out;
  out.value.points.resize(t.size());
  out.derivative.points.resize(t.size());
  std::vector<Error> errors(t.size());
  std::vector<char> failed(t.size(), 0);
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> next{0};
  // Every call of the body takes the next unprocessed index: each index exactly once.
  parallelFor(t.size(), options.threads, [&](std::size_t) {
    const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
    if (i >= t.size() || stop.load(std::memory_order_relaxed)) return;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      errors[i] = Error{ErrorCode::kCancelled, "inverse Laplace transform cancelled"};
      failed[i] = 1;
      stop = true;
      return;
    }
    const char bits = want.empty() ? char{3} : want[i];
    Terms terms(F, t[i], options.a);
    // One series at t[i] into `slot`; false (the error kept, the other threads stopped) on failure.
    auto one = [&](bool derivative, IltPoint& slot) {
      auto p = derivative ? invertPoint(terms, true, F, derivative_options, dw, dw1)
                          : invertPoint(terms, false, F, options, w, w1);
      if (!p) {
        errors[i] = p.error();
        failed[i] = 1;
        stop = true;
        return false;
      }
      slot = *p;
      return true;
    };
    if ((bits & 1) && !one(false, out.value.points[i])) return;
    if (bits & 2) one(true, out.derivative.points[i]);
  });
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (failed[i]) return fail(errors[i]);
  }
  summarise(out.value, want, 1);
  summarise(out.derivative, want, 2);
  return out;
}

}  // namespace

Result<void> HosonoOptions::validate() const {
  if (auto r = requireInRange("ilt.a", a, kHosonoMinA, kHosonoMaxA, ""); !r) return r;
  if (auto r = requireIntInRange("ilt.k", k, 1, kHosonoMaxTerms); !r) return r;
  if (auto r = requireIntInRange("ilt.m", m, 0, kHosonoMaxM); !r) return r;
  if (adaptive) {
    if (auto r = requirePositive("ilt.tolerance", tolerance, ""); !r) return r;
    if (auto r = requireIntInRange("ilt.k_max", k_max, k, kHosonoMaxTerms); !r) return r;
  }
  if (threads < 1 || threads > 64) {
    return failAt(ErrorCode::kInvalidArgument, "ilt.threads",
                  "ilt.threads must be in [1, 64], got " + std::to_string(threads));
  }
  if (correct_discretisation && !estimate_discretisation) {
    return failAt(ErrorCode::kInvalidArgument, "ilt.correct_discretisation",
                  "ilt.correct_discretisation needs ilt.estimate_discretisation");
  }
  return {};
}

std::vector<double> eulerWeights(int m) {
  std::vector<double> w(static_cast<std::size_t>(m) + 1);
  // A_{m,m} = 1, A_{m,n−1} = A_{m,n} + C(m+1, n).
  std::vector<double> binom(static_cast<std::size_t>(m) + 2, 1.0);  // C(m+1, q)
  for (int q = 1; q <= m + 1; ++q) {
    binom[static_cast<std::size_t>(q)] =
        binom[static_cast<std::size_t>(q) - 1] * (m + 2 - q) / static_cast<double>(q);
  }
  w[static_cast<std::size_t>(m)] = 1.0;
  for (int n = m; n >= 1; --n) {
    w[static_cast<std::size_t>(n) - 1] =
        w[static_cast<std::size_t>(n)] + binom[static_cast<std::size_t>(n)];
  }
  return w;
}

Result<IltResult> hosonoInvert(const Transform& F, const std::vector<double>& t,
                               const HosonoOptions& options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  if (!F) return fail(ErrorCode::kInvalidArgument, "the transform F(s) is empty");
  if (auto r = checkTimes(t); !r) return fail(r.error());
  auto r = invertShared(F, t, std::vector<char>(t.size(), 1), options, options);
  if (!r) return fail(r.error());
  return std::move(r->value);
}

Result<IltPairResult> hosonoInvertWithDerivative(const Transform& F, const std::vector<double>& t,
                                                 const std::vector<char>& want,
                                                 const HosonoOptions& options,
                                                 const HosonoOptions& derivative_options) {
  if (auto r = options.validate(); !r) return fail(r.error());
  if (auto r = derivative_options.validate(); !r) return fail(r.error());
  if (derivative_options.a != options.a) {
    return fail(ErrorCode::kInvalidArgument,
                "the derivative's ilt.a (" + formatNumber(derivative_options.a) +
                    ") must equal the value's (" + formatNumber(options.a) +
                    "): both use the same abscissae");
  }
  if (!F) return fail(ErrorCode::kInvalidArgument, "the transform F(s) is empty");
  if (!want.empty() && want.size() != t.size()) {
    return fail(ErrorCode::kInvalidArgument, "want has " + std::to_string(want.size()) +
                                                 " entries for " + std::to_string(t.size()) +
                                                 " times");
  }
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (want[i] < 0 || want[i] > 3) {
      return fail(ErrorCode::kInvalidArgument, "want[" + std::to_string(i) + "] must be 0…3, got " +
                                                   std::to_string(static_cast<int>(want[i])));
    }
  }
  if (auto r = checkTimes(t); !r) return fail(r.error());
  return invertShared(F, t, want, options, derivative_options);
}

}  // namespace flexteach::laplace
