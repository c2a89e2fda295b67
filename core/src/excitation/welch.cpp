#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fft.hpp"
#include "flexteach/common/validate.hpp"
#include "flexteach/excitation/frf.hpp"
#include "flexteach/trajectory/motion_params.hpp"
#include "frf_common.hpp"

namespace flexteach::excitation {

namespace {

Eigen::VectorXd makeWindow(Window kind, Eigen::Index L) {
  Eigen::VectorXd w(L);
  const double two_pi = 2.0 * std::numbers::pi;
  for (Eigen::Index n = 0; n < L; ++n) {
    const double c = std::cos(two_pi * static_cast<double>(n) / static_cast<double>(L));
    w[n] = kind == Window::kHann ? 0.5 - 0.5 * c : kind == Window::kHamming ? 0.54 - 0.46 * c : 1.0;
  }
  return w;
}

// Detrends and windows x[start … start+L) into the FFT's input and transforms it into out.
void transformSegment(detail::RealFft& fft, const Eigen::VectorXd& x, Eigen::Index start,
                      const Eigen::VectorXd& w, Detrend detrend, fftw_complex* out) {
  const Eigen::Index L = w.size();
  const double mean = detrend == Detrend::kMean ? x.segment(start, L).mean() : 0.0;
  double* in = fft.input();
  for (Eigen::Index n = 0; n < L; ++n) in[n] = (x[start + n] - mean) * w[n];
  fft.run(out);
}

}  // namespace

std::string_view windowName(Window w) {
  switch (w) {
    case Window::kHann:
      return "hann";
    case Window::kHamming:
      return "hamming";
    case Window::kRectangular:
      return "rectangular";
  }
  return "hann";
}

Result<void> WelchParams::validate() const {
  if (auto r = requirePositive("frf.T", T, "s"); !r) return r;
  if (auto r = requireInRange("frf.T", T, 0.0, trajectory::kMaxServoPeriod, "s"); !r) return r;
  if (segment_samples < 8 || segment_samples > (std::int64_t{1} << 30)) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.segment_samples must be in [8, 2^30], got " + std::to_string(segment_samples));
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    return fail(ErrorCode::kInvalidArgument,
                "frf.overlap must be in [0, 1), got " + formatNumber(overlap));
  }
  return {};
}

Result<Frf> estimateFrfWelch(const WelchParams& params, const Eigen::VectorXd& u,
                             const std::vector<Eigen::VectorXd>& channels) {
  if (auto r = params.validate(); !r) return fail(r.error());
  if (auto r = detail::checkData(u, channels, params.ratio); !r) return fail(r.error());
  const auto L = static_cast<Eigen::Index>(params.segment_samples);
  if (L > u.size()) {
    return fail(ErrorCode::kInvalidArgument, "frf.segment_samples must be <= the log length " +
                                                 std::to_string(u.size()) + ", got " +
                                                 std::to_string(L));
  }
  const Eigen::Index step = std::max<Eigen::Index>(
      1, L - static_cast<Eigen::Index>(std::llround(params.overlap * static_cast<double>(L))));
  const Eigen::Index K = (u.size() - L) / step + 1;
  const Eigen::VectorXd w = makeWindow(params.window, L);
  detail::RealFft fft(static_cast<std::size_t>(L));
  if (!fft.ok())
    return fail(ErrorCode::kInternal, "FFTW could not plan a DFT of length " + std::to_string(L));
  const auto bins = static_cast<Eigen::Index>(fft.bins());
  const std::size_t nc = channels.size();
  detail::SpectrumSet set(fft, nc + 1);  // [0] is u
  std::vector<detail::CrossSums> sums(nc);
  for (auto& s : sums) s.reset(bins);
  detail::CrossSums ratio_sums;
  if (params.ratio) ratio_sums.reset(bins);

  for (Eigen::Index seg = 0; seg < K; ++seg) {
    const Eigen::Index start = seg * step;
    transformSegment(fft, u, start, w, params.detrend, set.spectra[0]);
    for (std::size_t c = 0; c < nc; ++c) {
      transformSegment(fft, channels[c], start, w, params.detrend, set.spectra[c + 1]);
    }
    for (std::size_t c = 0; c < nc; ++c) {
      for (Eigen::Index k = 1; k < bins; ++k) {
        sums[c].add(k, detail::bin(set.spectra[0], static_cast<std::size_t>(k)),
                    detail::bin(set.spectra[c + 1], static_cast<std::size_t>(k)));
      }
    }
    if (params.ratio) {
      const fftw_complex* d = set.spectra[params.ratio->denominator + 1];
      const fftw_complex* n = set.spectra[params.ratio->numerator + 1];
      for (Eigen::Index k = 1; k < bins; ++k) {
        ratio_sums.add(k, detail::bin(d, static_cast<std::size_t>(k)),
                       detail::bin(n, static_cast<std::size_t>(k)));
      }
    }
  }

  Frf out;
  out.averages = static_cast<int>(K);
  for (Eigen::Index k = 1; k < bins; ++k) out.lines.push_back(k);
  out.f_hz.resize(static_cast<Eigen::Index>(out.lines.size()));
  for (Eigen::Index i = 0; i < out.f_hz.size(); ++i) {
    out.f_hz[i] = static_cast<double>(i + 1) / (static_cast<double>(L) * params.T);
  }
  // One-sided density scaling c_k T/(K Σw²), c_k = 1 at the Nyquist line of an even L.
  const double scale = params.T / (static_cast<double>(K) * w.squaredNorm());
  out.input_psd.resize(out.f_hz.size());
  for (Eigen::Index i = 0; i < out.f_hz.size(); ++i) {
    const bool nyquist = L % 2 == 0 && i + 1 == L / 2;
    out.input_psd[i] = (nyquist ? 1.0 : 2.0) * scale * sums[0].rr[i + 1];
  }
  for (const auto& s : sums) {
    out.channels.push_back(detail::finishChannel(s, out.lines, out.averages, params.unwrap_phase));
  }
  if (params.ratio) {
    out.ratio = detail::finishChannel(ratio_sums, out.lines, out.averages, params.unwrap_phase);
  }
  return out;
}

}  // namespace flexteach::excitation
