#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fft.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/excitation/frf.hpp"
#include "flexteach/trajectory/motion_params.hpp"
#include "frf_common.hpp"

namespace flexteach::excitation {

namespace {
using Cd = std::complex<double>;

// Per-bin running mean and spread of the per-period ratio H_p = S_p/R_p (Welford's update, no
// cancellation when the spread is tiny against |H|), and the plain means of R_p and S_p.
struct PeriodStats {
  Eigen::VectorXcd mean_r, mean_s, mean_h;
  Eigen::VectorXd m2_h;
  int count = 0;
  void reset(Eigen::Index bins) {
    mean_r.setZero(bins);
    mean_s.setZero(bins);
    mean_h.setZero(bins);
    m2_h.setZero(bins);
    count = 0;
  }
};

void addPeriod(PeriodStats& st, detail::CrossSums& sums, const fftw_complex* R,
               const fftw_complex* S, Eigen::Index bins) {
  const double n = st.count + 1;
  for (Eigen::Index k = 1; k < bins; ++k) {
    const Cd r = detail::bin(R, static_cast<std::size_t>(k));
    const Cd s = detail::bin(S, static_cast<std::size_t>(k));
    sums.add(k, r, s);
    st.mean_r[k] += (r - st.mean_r[k]) / n;
    st.mean_s[k] += (s - st.mean_s[k]) / n;
    const Cd h = std::norm(r) > 0.0 ? s / r : Cd(0.0);
    const Cd delta = h - st.mean_h[k];
    st.mean_h[k] += delta / n;
    st.m2_h[k] += std::real(std::conj(delta) * (h - st.mean_h[k]));
  }
}

// The channel from its sums (γ², H2, ε) with H = S̄/R̄ (or S_rs/S_rr for a ratio) and σ.
FrfChannel finish(const PeriodStats& st, const detail::CrossSums& sums,
                  const std::vector<std::int64_t>& lines, bool average_ratio, bool unwrap) {
  FrfChannel c = detail::finishChannel(sums, lines, st.count, unwrap);
  if (!average_ratio) c.H2.resize(0);
  c.std_dev.resize(c.H.size());
  for (Eigen::Index i = 0; i < c.H.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(lines[static_cast<std::size_t>(i)]);
    if (!average_ratio) c.H[i] = st.mean_s[k] / st.mean_r[k];
    c.std_dev[i] = st.count > 1 ? std::sqrt(st.m2_h[k] / (st.count * (st.count - 1.0)))
                                : std::numeric_limits<double>::quiet_NaN();
  }
  detail::setMagnitudePhase(c, unwrap);
  return c;
}
}  // namespace

Result<void> PeriodicFrfParams::validate() const {
  if (auto r = requirePositive("frf.T", T, "s"); !r) return r;
  if (auto r = requireInRange("frf.T", T, 0.0, trajectory::kMaxServoPeriod, "s"); !r) return r;
  if (period_samples < 2 || period_samples > (std::int64_t{1} << 30)) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.period_samples must be in [2, 2^30], got " + std::to_string(period_samples));
  }
  if (transient_periods < 0) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.transient_periods must be >= 0, got " + std::to_string(transient_periods));
  }
  if (!(line_threshold > 0.0 && line_threshold < 1.0)) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.line_threshold must be in (0, 1), got " + formatNumber(line_threshold));
  }
  return {};
}

Result<Frf> estimateFrfPeriodic(const PeriodicFrfParams& params, const Eigen::VectorXd& u,
                                const std::vector<Eigen::VectorXd>& channels) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = detail::checkData(u, channels, params.ratio); !r) return fail(r.error());
  const auto P = static_cast<Eigen::Index>(params.period_samples);
  const Eigen::Index whole = u.size() / P;
  if (whole < params.transient_periods + 1) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.period_samples must fit frf.transient_periods + 1 = " +
                    std::to_string(params.transient_periods + 1) + " whole periods in the log of " +
                    std::to_string(u.size()) + " samples, got " + std::to_string(P));
  }
  detail::RealFft fft(static_cast<std::size_t>(P));
  if (!fft.ok())
    return fail(ErrorCode::kInternal, "FFTW could not plan a DFT of length " + std::to_string(P));
  const auto bins = static_cast<Eigen::Index>(fft.bins());
  const std::size_t nc = channels.size();
  detail::SpectrumSet set(fft, nc + 1);  // [0] is u
  const std::vector<fftw_complex*>& spectra = set.spectra;
  const auto transform = [&](const Eigen::VectorXd& x, Eigen::Index start, fftw_complex* out) {
    std::copy(x.data() + start, x.data() + start + P, fft.input());
    fft.run(out);
  };
  std::vector<PeriodStats> stats(nc);
  std::vector<detail::CrossSums> sums(nc);
  PeriodStats ratio_stats;
  detail::CrossSums ratio_sums;
  for (std::size_t c = 0; c < nc; ++c) {
    stats[c].reset(bins);
    sums[c].reset(bins);
  }
  ratio_stats.reset(bins);
  ratio_sums.reset(bins);
  for (Eigen::Index m = params.transient_periods; m < whole; ++m) {
    transform(u, m * P, spectra[0]);
    for (std::size_t c = 0; c < nc; ++c) {
      transform(channels[c], m * P, spectra[c + 1]);
      addPeriod(stats[c], sums[c], spectra[0], spectra[c + 1], bins);
      ++stats[c].count;
    }
    if (params.ratio) {
      addPeriod(ratio_stats, ratio_sums, spectra[params.ratio->denominator + 1],
                spectra[params.ratio->numerator + 1], bins);
      ++ratio_stats.count;
    }
  }

  // Excited lines: |Ū_k| against the largest line (DC excluded).
  const Eigen::VectorXcd& mean_u = stats[0].mean_r;
  const double peak = mean_u.tail(bins - 1).cwiseAbs().maxCoeff();
  Frf out;
  out.averages = stats[0].count;
  for (Eigen::Index k = 1; k < bins; ++k) {
    if (peak > 0.0 && std::abs(mean_u[k]) >= params.line_threshold * peak) out.lines.push_back(k);
  }
  if (out.lines.empty()) {
    return fail(ErrorCode::kInfeasible, "frf.u excites no line: its spectrum is zero off DC");
  }
  out.f_hz.resize(static_cast<Eigen::Index>(out.lines.size()));
  for (Eigen::Index i = 0; i < out.f_hz.size(); ++i) {
    out.f_hz[i] = static_cast<double>(out.lines[static_cast<std::size_t>(i)]) /
                  (static_cast<double>(P) * params.T);
  }
  for (std::size_t c = 0; c < nc; ++c) {
    out.channels.push_back(finish(stats[c], sums[c], out.lines, false, params.unwrap_phase));
  }
  if (params.ratio) {
    out.ratio = finish(ratio_stats, ratio_sums, out.lines, true, params.unwrap_phase);
  }
  return out;
}

}  // namespace flexteach::excitation
