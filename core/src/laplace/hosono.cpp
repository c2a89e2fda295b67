#include "flexteach/laplace/hosono.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flexteach/common/parallel_for.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach::laplace {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The terms F_n = (−1)^n Im F(s_n), n = 1…, computed on demand and cached, with Σ|F(s_n)|.
class Terms {
 public:
  Terms(const Transform& F, double t, double a) : F_(F), t_(t), a_(a) { values_.push_back(0.0); }

  // Makes F_1 … F_n available; false when F is not finite (s_bad() tells where).
  bool ensure(int n) {
    values_.reserve(static_cast<std::size_t>(n) + 1);
    while (static_cast<int>(values_.size()) <= n) {
      const int i = static_cast<int>(values_.size());
      const Complex s((a_) / t_, (i - 0.5) * std::numbers::pi / t_);
      const Complex v = F_(s);
      if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
        bad_ = s;
        return false;
      }
      abs_sum_ += std::abs(v);
      values_.push_back((i % 2 == 0 ? 1.0 : -1.0) * v.imag());
    }
    return true;
  }
  [[nodiscard]] double operator[](int n) const { return values_[static_cast<std::size_t>(n)]; }
  [[nodiscard]] double absSum() const { return abs_sum_; }
  [[nodiscard]] Complex bad() const { return bad_; }

 private:
  const Transform& F_;
  double t_, a_;
  std::vector<double> values_;
  double abs_sum_ = 0.0;
  Complex bad_;
};

// (e^a/t)[Σ_{n<k} F_n + 2^(−m−1) Σ_{n≤m} A_{m,n} F_{k+n}], with the partial sum Σ_{n<k} given.
double eulerValue(const Terms& terms, double head, int k, const std::vector<double>& weights,
                  double scale) {
  const int m = static_cast<int>(weights.size()) - 1;
  double tail = 0.0;
  for (int n = m; n >= 0; --n) tail += weights[static_cast<std::size_t>(n)] * terms[k + n];
  return scale * (head + std::ldexp(tail, -(m + 1)));
}

struct Single {
  double f = 0.0, f_next_m = 0.0, roundoff = 0.0;
  int k = 0;
  bool converged = true;
};

// One inversion at time t with the options' a, m; k fixed or adaptive.
Result<Single> invertOne(const Transform& F, double t, const HosonoOptions& o, bool adaptive,
                         const std::vector<double>& w, const std::vector<double>& w1) {
  Terms terms(F, t, o.a);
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
    for (int n = head_to + 1; n <= k - 1; ++n) head += terms[n];
    head_to = k - 1;
    out.f = eulerValue(terms, head, k, w, scale);
    out.f_next_m = eulerValue(terms, head, k, w1, scale);
    out.k = k;
    out.roundoff = 8.0 * kEps * scale * terms.absSum();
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

}  // namespace

Result<void> HosonoOptions::validate() const {
  if (auto r = requireInRange("ilt.a", a, 1.0, 40.0, ""); !r) return r;
  if (k < 1)
    return fail(ErrorCode::kInvalidArgument, "ilt.k must be >= 1, got " + std::to_string(k));
  if (m < 0 || m > 60) {
    return fail(ErrorCode::kInvalidArgument, "ilt.m must be in [0, 60], got " + std::to_string(m));
  }
  if (adaptive) {
    if (auto r = requirePositive("ilt.tolerance", tolerance, ""); !r) return r;
    if (k_max < k) {
      return fail(ErrorCode::kInvalidArgument, "ilt.k_max must be >= ilt.k (" + std::to_string(k) +
                                                   "), got " + std::to_string(k_max));
    }
    if (k_max > 1 << 22) {
      return fail(ErrorCode::kInvalidArgument,
                  "ilt.k_max must be <= 4194304, got " + std::to_string(k_max));
    }
  }
  if (threads < 1 || threads > 64) {
    return fail(ErrorCode::kInvalidArgument,
                "ilt.threads must be in [1, 64], got " + std::to_string(threads));
  }
  if (correct_discretisation && !estimate_discretisation) {
    return fail(ErrorCode::kInvalidArgument,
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
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !(t[i] > 0)) {
      return fail(ErrorCode::kInvalidArgument,
                  "t[" + std::to_string(i) + "] must be > 0 s, got " + formatNumber(t[i]));
    }
  }
  const std::vector<double> w = eulerWeights(options.m);
  const std::vector<double> w1 = eulerWeights(options.m + 1);
  IltResult out;
  out.points.resize(t.size());
  std::vector<Error> errors(t.size());
  std::vector<char> failed(t.size(), 0);
  std::atomic<bool> stop{false};
  parallelFor(t.size(), options.threads, [&](std::size_t i) {
    if (stop.load(std::memory_order_relaxed)) return;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      errors[i] = Error{ErrorCode::kCancelled, "inverse Laplace transform cancelled"};
      failed[i] = 1;
      stop = true;
      return;
    }
    auto r = invertOne(F, t[i], options, options.adaptive, w, w1);
    if (!r) {
      errors[i] = r.error();
      failed[i] = 1;
      stop = true;
      return;
    }
    IltPoint& p = out.points[i];
    p.t = t[i];
    p.f = r->f;
    p.truncation_error = r->f_next_m - r->f;
    p.roundoff_error = r->roundoff;
    p.k = r->k;
    p.converged = r->converged;
    if (options.estimate_discretisation) {
      // Scaled by e^(−2a): the base k is accurate enough for f(3t) (and costs far less).
      const HosonoOptions& o3 = options;
      auto r3 = invertOne(F, 3.0 * t[i], o3, false, w, w1);
      if (!r3) {
        errors[i] = r3.error();
        failed[i] = 1;
        stop = true;
        return;
      }
      p.discretisation_error = -std::exp(-2.0 * options.a) * r3->f;
      if (options.correct_discretisation) {
        p.f -= p.discretisation_error;
        p.discretisation_error = std::exp(-4.0 * options.a) * r3->f;
      }
    }
    p.error_estimate =
        std::abs(p.discretisation_error) + std::abs(p.truncation_error) + p.roundoff_error;
  });
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (failed[i]) return fail(errors[i]);
  }
  for (const IltPoint& p : out.points) {
    out.k_reached = std::max(out.k_reached, p.k);
    out.tolerance_met = out.tolerance_met && p.converged;
    out.max_error_estimate = std::max(out.max_error_estimate, p.error_estimate);
  }
  return out;
}

}  // namespace flexteach::laplace
