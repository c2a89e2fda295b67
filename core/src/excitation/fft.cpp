#include "fft.hpp"

#include <mutex>

namespace flexteach::excitation::detail {

namespace {
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

RealFft::RealFft(std::size_t n) : n_(n) {
  std::lock_guard<std::mutex> lock(plannerMutex());
  in_ = fftw_alloc_real(n);
  out_ = fftw_alloc_complex(n / 2 + 1);
  if (in_ == nullptr || out_ == nullptr) return;
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), in_, out_, FFTW_ESTIMATE);
}

RealFft::~RealFft() {
  std::lock_guard<std::mutex> lock(plannerMutex());
  if (plan_ != nullptr) fftw_destroy_plan(plan_);
  fftw_free(in_);
  fftw_free(out_);
}

fftw_complex* RealFft::allocateSpectrum() const { return fftw_alloc_complex(n_ / 2 + 1); }

void freeSpectrum(fftw_complex* p) { fftw_free(p); }

void inverseRealDft(std::complex<double>* spectrum, double* out, std::size_t n) {
  // std::complex<double> is layout-compatible with fftw_complex (C++ [complex.numbers]); the
  // unaligned arrays are planned with FFTW_UNALIGNED.
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(plannerMutex());
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), reinterpret_cast<fftw_complex*>(spectrum), out,
                                FFTW_ESTIMATE | FFTW_UNALIGNED);
  }
  fftw_execute(plan);
  std::lock_guard<std::mutex> lock(plannerMutex());
  fftw_destroy_plan(plan);
}

}  // namespace flexteach::excitation::detail
