#pragma once
// The one rule for a measured series (sample times t and one or more channels of values on
// them): every time and value finite, the times strictly increasing. analysis::compareChannel
// refuses what breaks it, and the log importer (storage::checkMappedColumns) checks the same at
// import and in its preview, so that nothing is stored that compare would reject.

#include <cstddef>
#include <span>
#include <vector>

namespace flexteach::common {

enum class SampleIssueKind {
  kTimeNotFinite,      // t[index] is NaN or ±inf
  kValueNotFinite,     // channels[channel][index] is NaN or ±inf
  kTimeNotIncreasing,  // t[index] <= t[index − 1] (equal: a duplicate time)
};

struct SampleIssue {
  SampleIssueKind kind = SampleIssueKind::kTimeNotFinite;
  std::size_t index = 0;    // 0-based sample
  std::size_t channel = 0;  // kValueNotFinite: which channel
  double value = 0.0;       // the offending time or value
  double previous = 0.0;    // kTimeNotIncreasing: t[index − 1]
};

struct SampleCheck {
  std::vector<SampleIssue> issues;  // the first max_issues, in sample order
  std::size_t total = 0;            // all issues found
  [[nodiscard]] bool ok() const { return total == 0; }
};

// Checks t and each channel (a channel shorter or longer than t is checked over its own length;
// lengths are the caller's to compare). Per sample: the time's finiteness, then the channels',
// then the order against the previous finite time. O(n·channels), no allocation beyond the
// issues kept.
SampleCheck checkSampledSeries(std::span<const double> t,
                               std::span<const std::span<const double>> channels,
                               std::size_t max_issues);

}  // namespace flexteach::common
