#include "frf_common.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "flexteach/common/validate.hpp"

namespace flexteach::excitation::detail {

Result<void> checkData(const Eigen::VectorXd& u, const std::vector<Eigen::VectorXd>& channels,
                       const std::optional<RatioSpec>& ratio) {
  if (!u.allFinite()) {
    return fail(ErrorCode::kInvalidArgument, "frf.u must be finite, got NaN or infinity");
  }
  if (channels.empty()) {
    return fail(ErrorCode::kInvalidArgument, "frf.channels must hold at least one channel, got 0");
  }
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string field = "frf.channels[" + std::to_string(i) + "]";
    if (channels[i].size() != u.size()) {
      return fail(ErrorCode::kInvalidArgument, field + " must have the length of frf.u " +
                                                   std::to_string(u.size()) + ", got " +
                                                   std::to_string(channels[i].size()));
    }
    if (!channels[i].allFinite()) {
      return fail(ErrorCode::kInvalidArgument, field + " must be finite, got NaN or infinity");
    }
  }
  if (ratio) {
    const std::size_t n = channels.size();
    if (ratio->numerator >= n || ratio->denominator >= n ||
        ratio->numerator == ratio->denominator) {
      return fail(ErrorCode::kInvalidArgument,
                  "frf.ratio must name two different channels in [0, " + std::to_string(n - 1) +
                      "], got " + std::to_string(ratio->numerator) + "/" +
                      std::to_string(ratio->denominator));
    }
  }
  return {};
}

void setMagnitudePhase(FrfChannel& c, bool unwrap) {
  const Eigen::Index n = c.H.size();
  c.magnitude = c.H.cwiseAbs();
  c.phase_deg.resize(n);
  double offset = 0.0, prev = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = std::arg(c.H[i]) * 180.0 / std::numbers::pi;
    if (unwrap && i > 0) {
      // Keep consecutive lines within 180° of each other: the phase of a causal system
      // changes continuously along f.
      const double jump = p + offset - prev;
      offset -= 360.0 * std::round(jump / 360.0);
    }
    c.phase_deg[i] = p + offset;
    prev = c.phase_deg[i];
  }
}

FrfChannel finishChannel(const CrossSums& sums, const std::vector<std::int64_t>& lines, int n_d,
                         bool unwrap) {
  const auto n = static_cast<Eigen::Index>(lines.size());
  FrfChannel c;
  c.H.resize(n);
  c.H2.resize(n);
  c.coherence.resize(n);
  c.noise_band.resize(n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(lines[static_cast<std::size_t>(i)]);
    const double rr = sums.rr[k], ss = sums.ss[k];
    const std::complex<double> rs = sums.rs[k];
    c.H[i] = rr > 0.0 ? rs / rr : std::complex<double>(nan, nan);
    c.H2[i] = std::norm(rs) > 0.0 ? ss / std::conj(rs) : std::complex<double>(nan, nan);
    const double g2 = rr > 0.0 && ss > 0.0 ? std::min(1.0, std::norm(rs) / (rr * ss)) : 0.0;
    c.coherence[i] = g2;
    c.noise_band[i] = g2 > 0.0 ? std::sqrt((1.0 - g2) / (2.0 * g2 * n_d)) : HUGE_VAL;
  }
  setMagnitudePhase(c, unwrap);
  return c;
}

}  // namespace flexteach::excitation::detail
