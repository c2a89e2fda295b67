// Welch H1/H2 against the textbook definitions (a direct DFT here) and against the belt model.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>

#include "flexteach/excitation/frf.hpp"
#include "flexteach/excitation/signals.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/simulation/belt_simulation.hpp"

namespace flexteach::excitation {
namespace {

using C = std::complex<double>;

// Welch by the definitions, O(K·L²): window (periodic), mean detrend, direct DFT, sums.
struct Naive {
  std::vector<C> suu, syy, suy;
};
Naive naiveWelch(const Eigen::VectorXd& u, const Eigen::VectorXd& y, int L, int step, Window win,
                 bool detrend) {
  const int bins = L / 2 + 1;
  Naive s{std::vector<C>(bins), std::vector<C>(bins), std::vector<C>(bins)};
  for (Eigen::Index start = 0; start + L <= u.size(); start += step) {
    std::vector<double> a(L), b(L);
    const double mu = detrend ? u.segment(start, L).mean() : 0.0;
    const double my = detrend ? y.segment(start, L).mean() : 0.0;
    for (int n = 0; n < L; ++n) {
      const double c = std::cos(2 * std::numbers::pi * n / L);
      const double w = win == Window::kHann      ? 0.5 - 0.5 * c
                       : win == Window::kHamming ? 0.54 - 0.46 * c
                                                 : 1.0;
      a[n] = (u[start + n] - mu) * w;
      b[n] = (y[start + n] - my) * w;
    }
    for (int k = 0; k < bins; ++k) {
      C U = 0, Y = 0;
      for (int n = 0; n < L; ++n) {
        const C e = std::polar(1.0, -2 * std::numbers::pi * ((n * k) % L) / L);
        U += a[n] * e;
        Y += b[n] * e;
      }
      s.suu[k] += std::norm(U);
      s.syy[k] += std::norm(Y);
      s.suy[k] += std::conj(U) * Y;
    }
  }
  return s;
}

TEST(Welch, H1H2AndCoherenceEqualTheDefinitionsOnRandomData) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Index N = 3000;
  Eigen::VectorXd u(N), y1(N), y2(N);
  for (Eigen::Index k = 0; k < N; ++k) u[k] = g(rng);
  for (Eigen::Index k = 0; k < N; ++k) {  // two FIR responses plus noise, non-zero means
    y1[k] = 0.5 * u[k] + (k >= 1 ? 0.3 * u[k - 1] : 0.0) + 0.2 * g(rng) + 1.0;
    y2[k] = (k >= 2 ? -0.7 * u[k - 2] : 0.0) + 0.1 * y1[k] + 0.5 * g(rng);
  }
  for (Window win : {Window::kHann, Window::kHamming, Window::kRectangular}) {
    for (bool detrend : {true, false}) {
      WelchParams p;
      p.T = 1e-3;
      p.segment_samples = 200;  // not a power of two
      p.overlap = 0.3;          // step 140, 21 segments
      p.window = win;
      p.detrend = detrend ? Detrend::kMean : Detrend::kNone;
      p.ratio = RatioSpec{1, 0};
      auto f = estimateFrfWelch(p, u, {y1, y2});
      ASSERT_TRUE(f) << f.error().message;
      ASSERT_EQ(f->averages, 21);
      ASSERT_EQ(f->lines.size(), 100u);
      const auto check = [&](const FrfChannel& c, const Naive& s, const char* what) {
        for (int i = 0; i < 100; ++i) {
          const int k = i + 1;
          const C h1 = s.suy[k] / s.suu[k].real(), h2 = s.syy[k].real() / std::conj(s.suy[k]);
          const double g2 = std::norm(s.suy[k]) / (s.suu[k].real() * s.syy[k].real());
          ASSERT_LE(std::abs(c.H[i] - h1), 1e-12 * std::abs(h1)) << what << " line " << k;
          ASSERT_LE(std::abs(c.H2[i] - h2), 1e-12 * std::abs(h2)) << what << " line " << k;
          ASSERT_NEAR(c.coherence[i], g2, 1e-12 * g2) << what << " line " << k;
          ASSERT_NEAR(c.noise_band[i], std::sqrt((1 - g2) / (2 * g2 * 21)), 1e-9) << k;
          ASSERT_NEAR(f->f_hz[i], k / 0.2, 1e-12);
        }
      };
      const Naive s1 = naiveWelch(u, y1, 200, 140, win, detrend);
      check(f->channels[0], s1, "y1");
      check(f->channels[1], naiveWelch(u, y2, 200, 140, win, detrend), "y2");
      check(*f->ratio, naiveWelch(y1, y2, 200, 140, win, detrend), "y2/y1");
      // One-sided density: 2 T/(K Σw²) Σ|U|² (Nyquist line 100 not doubled).
      double sw2 = 0;
      for (int n = 0; n < 200; ++n) {
        const double c = std::cos(2 * std::numbers::pi * n / 200);
        const double w = win == Window::kHann      ? 0.5 - 0.5 * c
                         : win == Window::kHamming ? 0.54 - 0.46 * c
                                                   : 1.0;
        sw2 += w * w;
      }
      for (int i : {0, 50, 99}) {
        const double expected = (i == 99 ? 1.0 : 2.0) * 1e-3 / (21 * sw2) * s1.suu[i + 1].real();
        ASSERT_NEAR(f->input_psd[i], expected, 1e-12 * expected) << i;
      }
    }
  }
}

TEST(Welch, ErrorsNameTheField) {
  const Eigen::VectorXd u = Eigen::VectorXd::Random(100);
  WelchParams p;
  p.segment_samples = 4;
  auto r = estimateFrfWelch(p, u, {u});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.segment_samples must be in [8"), std::string::npos);
  p.segment_samples = 128;
  r = estimateFrfWelch(p, u, {u});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.segment_samples must be <= the log length 100"),
            std::string::npos);
  p.segment_samples = 64;
  p.overlap = 1.0;
  r = estimateFrfWelch(p, u, {u});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.overlap must be in [0, 1), got 1"), std::string::npos);
  p.overlap = 0.5;
  r = estimateFrfWelch(p, u, {Eigen::VectorXd::Zero(99)});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.channels[0] must have the length of frf.u 100, got 99"),
            std::string::npos);
  r = estimateFrfWelch(p, u, {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.channels"), std::string::npos);
  p.ratio = RatioSpec{0, 0};
  r = estimateFrfWelch(p, u, {u, u});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.ratio"), std::string::npos);
  p.ratio.reset();
  p.T = -1;
  r = estimateFrfWelch(p, u, {u});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("frf.T"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::excitation
