#pragma once
// FFTW3 wrappers of the excitation area (internal). Plan creation and destruction go through one
// mutex: FFTW's planner is not thread-safe, fftw_execute_dft_r2c on distinct arrays is.

#include <complex>
#include <cstddef>
#include <vector>

#include <fftw3.h>

namespace flexteach::excitation::detail {

// A real-to-complex DFT of length n, X_k = Σ_j x_j e^{−2πi jk/n}, k = 0 … n/2, with its own
// aligned buffers (made once, reused for every transform of that length). FFTW_ESTIMATE.
class RealFft {
 public:
  explicit RealFft(std::size_t n);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] std::size_t bins() const { return n_ / 2 + 1; }
  [[nodiscard]] bool ok() const { return plan_ != nullptr; }
  double* input() { return in_; }
  // Transforms input() into out (bins() entries, allocated with allocateSpectrum so that its
  // alignment matches the planned one).
  void run(fftw_complex* out) { fftw_execute_dft_r2c(plan_, in_, out); }
  [[nodiscard]] fftw_complex* allocateSpectrum() const;

 private:
  std::size_t n_;
  double* in_ = nullptr;
  fftw_complex* out_ = nullptr;
  fftw_plan plan_ = nullptr;
};

// Frees a spectrum from RealFft::allocateSpectrum.
void freeSpectrum(fftw_complex* p);

// Spectrum buffers of one RealFft (e.g. the input and every channel), freed on scope exit.
struct SpectrumSet {
  std::vector<fftw_complex*> spectra;
  SpectrumSet(const RealFft& fft, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) spectra.push_back(fft.allocateSpectrum());
  }
  ~SpectrumSet() {
    for (fftw_complex* p : spectra) freeSpectrum(p);
  }
  SpectrumSet(const SpectrumSet&) = delete;
  SpectrumSet& operator=(const SpectrumSet&) = delete;
};

inline std::complex<double> bin(const fftw_complex* x, std::size_t k) { return {x[k][0], x[k][1]}; }

// Inverse real DFT of length n: x_j = Σ_k X_k e^{+2πi jk/n} over the full Hermitian spectrum
// given by its bins 0 … n/2 (no 1/n). `spectrum` is overwritten (FFTW's c2r destroys its input).
void inverseRealDft(std::complex<double>* spectrum, double* out, std::size_t n);

}  // namespace flexteach::excitation::detail
