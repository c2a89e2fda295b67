#include "flexteach/common/sampled_series.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace flexteach::common {

SampleCheck checkSampledSeries(std::span<const double> t,
                               std::span<const std::span<const double>> channels,
                               std::size_t max_issues) {
  SampleCheck out;
  auto add = [&](const SampleIssue& issue) {
    ++out.total;
    if (out.issues.size() < max_issues) out.issues.push_back(issue);
  };
  std::size_t n = t.size();
  for (const auto& c : channels) n = std::max(n, c.size());
  std::optional<double> previous;  // the last finite time
  for (std::size_t i = 0; i < n; ++i) {
    if (i < t.size() && !std::isfinite(t[i])) {
      add({SampleIssueKind::kTimeNotFinite, i, 0, t[i], 0.0});
    }
    for (std::size_t k = 0; k < channels.size(); ++k) {
      if (i < channels[k].size() && !std::isfinite(channels[k][i])) {
        add({SampleIssueKind::kValueNotFinite, i, k, channels[k][i], 0.0});
      }
    }
    if (i < t.size() && std::isfinite(t[i])) {
      // A NaN time between two others is reported once (above), not as a break in the order.
      if (previous && !(t[i] > *previous)) {
        add({SampleIssueKind::kTimeNotIncreasing, i, 0, t[i], *previous});
      }
      previous = t[i];
    }
  }
  return out;
}

}  // namespace flexteach::common
