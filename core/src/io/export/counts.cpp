#include "flexteach/io/export/counts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::io::exporting {

namespace {
constexpr double kInt32Max = 2147483647.0;
constexpr double kInt32Min = -2147483648.0;
constexpr double kCountsRelTol = 1e-9;

// 10^k for k = 0 … 22, exact in double.
double pow10(int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) p *= 10.0;
  return p;
}

std::string cycleText(double seconds) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", seconds);
  return buf;
}
}  // namespace

Result<RoundedCounts> roundCounts(const Eigen::VectorXd& counts, bool relative, double cycle) {
  RoundedCounts out;
  const Eigen::Index n = counts.size();
  if (n == 0) return out;
  const double ref = relative ? counts[0] : 0.0;
  out.positions.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    const double y = counts[k] - ref;
    if (!std::isfinite(y) || y >= kInt32Max + 0.5 || y < kInt32Min - 0.5) {
      return fail(ErrorCode::kInvalidArgument,
                  "sample " + std::to_string(k) + " (t = " +
                      cycleText(static_cast<double>(k) * cycle) + " s) is " + formatNumber(y) +
                      " counts, outside the INT32 range [-2147483648, 2147483647]: lower "
                      "counts_per_rev or gear_ratio");
    }
    const long long p = std::llround(y);  // half away from zero: inverting negates exactly
    out.max_remainder = std::max(out.max_remainder, std::abs(y - static_cast<double>(p)));
    out.positions.push_back(static_cast<std::int32_t>(p));
  }
  out.increments.reserve(out.positions.size() - 1);
  for (std::size_t k = 1; k < out.positions.size(); ++k) {
    const std::int64_t d = static_cast<std::int64_t>(out.positions[k]) - out.positions[k - 1];
    out.increments.push_back(d);
    if (std::llabs(d) > out.peak_increment) {
      out.peak_increment = std::llabs(d);
      out.peak_increment_index = k;
    }
  }
  return out;
}

double CiaCycle::seconds() const {
  return exponent <= 0 ? mantissa / pow10(-exponent) : mantissa * pow10(exponent);
}

Result<CiaCycle> encodeCiaCycle(double cycle, std::optional<int> exponent) {
  if (!std::isfinite(cycle) || !(cycle > 0)) {
    return fail(ErrorCode::kInvalidArgument,
                "cycle must be > 0 s for 0x60C2, got " + formatNumber(cycle));
  }
  const int first = exponent ? *exponent : 0;
  const int last = exponent ? *exponent : -12;
  double below = 0.0, above = std::numeric_limits<double>::infinity();
  for (int e = first; e >= last; --e) {
    const double m = cycle * pow10(-e);
    const double mr = std::round(m);
    if (mr >= 1.0 && mr <= 255.0 && std::abs(m - mr) <= kCountsRelTol * mr) {
      return CiaCycle{static_cast<int>(mr), e};
    }
    for (double cand : {std::floor(m), std::ceil(m)}) {
      if (cand < 1.0 || cand > 255.0) continue;
      const double s = CiaCycle{static_cast<int>(cand), e}.seconds();
      if (s < cycle) below = std::max(below, s);
      if (s > cycle) above = std::min(above, s);
    }
  }
  std::string nearest;
  if (below > 0) nearest += cycleText(below) + " s";
  if (std::isfinite(above)) nearest += (nearest.empty() ? "" : " or ") + cycleText(above) + " s";
  return fail(ErrorCode::kInvalidArgument,
              "cycle " + cycleText(cycle) +
                  " s cannot be written as 0x60C2:01 mantissa (1 … 255) × 10^0x60C2:02 exponent (" +
                  (exponent ? std::to_string(*exponent) : std::string("-12 … 0")) + ")" +
                  (nearest.empty() ? std::string() : "; nearest: " + nearest));
}

Result<GalilTiming> chooseGalilTiming(double T, std::optional<double> cycle, double tm_us) {
  auto segment = [tm_us](int n) { return std::ldexp(tm_us * 1e-6, n); };
  std::string allowed;
  for (int n = 1; n <= 8; ++n) allowed += (n > 1 ? ", " : "") + cycleText(segment(n));
  const double want = cycle ? *cycle : T;
  for (int n = 1; n <= 8; ++n) {
    if (std::abs(segment(n) - want) <= kCountsRelTol * want) {
      return GalilTiming{n, tm_us, segment(n), std::abs(segment(n) - T) > kCountsRelTol * T};
    }
  }
  if (cycle) {
    return fail(ErrorCode::kInvalidArgument,
                "cycle " + cycleText(*cycle) + " s is not a Galil contour segment 2^n × TM (TM = " +
                    cycleText(tm_us) + " µs, n = 1 … 8): allowed " + allowed + " s");
  }
  for (int n = 1; n <= 8; ++n) {
    if (segment(n) >= T) return GalilTiming{n, tm_us, segment(n), true};
  }
  return fail(ErrorCode::kInvalidArgument,
              "T = " + cycleText(T) + " s is longer than the longest Galil segment 2^8 × TM = " +
                  cycleText(segment(8)) + " s (TM = " + cycleText(tm_us) +
                  " µs): raise galil TM or give a cycle among " + allowed + " s");
}

}  // namespace flexteach::io::exporting
