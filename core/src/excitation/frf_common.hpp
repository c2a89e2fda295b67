#pragma once
// Pieces shared by the periodic and the Welch estimators (internal).

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/excitation/frf.hpp"

namespace flexteach::excitation::detail {

// Sums over averages of one reference/response pair r, s per bin: S_rr = Σ|R|², S_ss = Σ|S|²,
// S_rs = Σ R* S (unscaled: the estimators' ratios do not need the density scaling).
struct CrossSums {
  Eigen::VectorXd rr, ss;
  Eigen::VectorXcd rs;
  void reset(Eigen::Index bins) {
    rr.setZero(bins);
    ss.setZero(bins);
    rs.setZero(bins);
  }
  void add(Eigen::Index k, std::complex<double> r, std::complex<double> s) {
    rr[k] += std::norm(r);
    ss[k] += std::norm(s);
    rs[k] += std::conj(r) * s;
  }
};

// Lengths, finiteness and the ratio indices; `prefix` is "frf".
Result<void> checkData(const Eigen::VectorXd& u, const std::vector<Eigen::VectorXd>& channels,
                       const std::optional<RatioSpec>& ratio);

// H1 = S_rs/S_rr, H2 = S_ss/S_rs*, γ², ε (n_d averages), |H| and the phase at the given bins.
FrfChannel finishChannel(const CrossSums& sums, const std::vector<std::int64_t>& lines, int n_d,
                         bool unwrap);

// Fills magnitude and phase_deg from H (unwrapped along the lines when asked).
void setMagnitudePhase(FrfChannel& c, bool unwrap);

}  // namespace flexteach::excitation::detail
