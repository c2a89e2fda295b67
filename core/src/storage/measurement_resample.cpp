// Resampling of a log channel onto another channel's time base (issue 19: TwinCAT Scope exports
// with channels at 0.2 ms and 1 ms). Only where the periods are integer multiples, so that a
// slower base takes samples that were measured, not interpolated ones.
#include <cmath>
#include <sstream>

#include "flexteach/storage/measurement_import.hpp"

namespace flexteach::storage {

namespace {

constexpr double kResampleTolerance = 1e-6;  // of a period

std::string resampleSeconds(double s) {
  std::ostringstream o;
  o.precision(6);
  o << s << " s";
  return o.str();
}

double resamplePeriod(const std::vector<double>& t) {
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

}  // namespace

Result<ResampledChannel> resampleChannel(const std::vector<double>& t, const std::vector<double>& v,
                                         const std::vector<double>& target) {
  if (t.size() < 2 || target.size() < 2 || v.size() != t.size()) {
    return fail(ErrorCode::kInvalidArgument,
                "resampling needs at least 2 samples of the channel and of the time column");
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      return fail(
          ErrorCode::kInvalidArgument,
          "the channel's time is not strictly increasing at sample " + std::to_string(i + 1));
    }
  }
  const double ts = resamplePeriod(t), tt = resamplePeriod(target);
  if (!(ts > 0.0) || !(tt > 0.0)) {
    return fail(ErrorCode::kInvalidArgument, "resampling needs increasing times");
  }
  const double up = tt / ts, down = ts / tt;
  const bool decimate = std::round(up) >= 1.0 && std::abs(up - std::round(up)) <= 1e-6 * up;
  const bool interpolate =
      !decimate && std::round(down) >= 2.0 && std::abs(down - std::round(down)) <= 1e-6 * down;
  if (!decimate && !interpolate) {
    return fail(ErrorCode::kInvalidArgument,
                "the sample periods " + resampleSeconds(ts) + " (channel) and " +
                    resampleSeconds(tt) +
                    " (time column) are no integer multiples; resampling is exact only where "
                    "they are");
  }
  const double tol = kResampleTolerance * std::min(ts, tt);
  ResampledChannel out;
  bool started = false;
  for (std::size_t i = 0; i < target.size(); ++i) {
    const double x = target[i];
    if (x < t.front() - tol || x > t.back() + tol) {
      if (started) break;
      continue;
    }
    if (!started) out.first = i, started = true;
    const double pos = (x - t.front()) / ts;
    auto j = static_cast<std::size_t>(std::max(0.0, std::floor(pos + kResampleTolerance)));
    j = std::min(j, t.size() - 1);
    if (std::abs(t[j] - x) <= tol) {
      out.values.push_back(v[j]);
    } else if (decimate) {
      return fail(ErrorCode::kInvalidArgument, "the time column's instant " + resampleSeconds(x) +
                                                   " is no sample of the channel (nearest " +
                                                   resampleSeconds(t[j]) +
                                                   "): the time bases are offset");
    } else {
      const std::size_t k = std::min(j, t.size() - 2);
      const double a = (x - t[k]) / (t[k + 1] - t[k]);
      out.values.push_back(v[k] + a * (v[k + 1] - v[k]));
    }
  }
  if (!started) {
    return fail(ErrorCode::kInvalidArgument, "the channel (" + resampleSeconds(t.front()) + " … " +
                                                 resampleSeconds(t.back()) +
                                                 ") does not overlap the time column");
  }
  return out;
}

}  // namespace flexteach::storage
