#pragma once
// Closed-form roots of a quartic (Ferrari), in long double complex arithmetic: an independent
// reference for the companion-matrix roots of the belt model. Test support only.
#include <array>
#include <complex>

namespace flexteach::test {

using CL = std::complex<long double>;

// Roots of a4 s⁴ + a3 s³ + a2 s² + a1 s + a0 (a4 != 0).
inline std::array<CL, 4> quarticRoots(long double a4, long double a3, long double a2,
                                      long double a1, long double a0) {
  const long double b = a3 / a4, c = a2 / a4, d = a1 / a4, e = a0 / a4;
  // Depressed quartic y⁴ + p y² + q y + r with s = y − b/4.
  const long double p = c - 3 * b * b / 8;
  const long double q = d - b * c / 2 + b * b * b / 8;
  const long double r = e - b * d / 4 + b * b * c / 16 - 3 * b * b * b * b / 256;
  // Resolvent cubic m³ + p m² + (p²/4 − r) m − q²/8 = 0: one root m != 0 by Cardano.
  const CL A = p, B = p * p / 4 - r, C = -q * q / 8;
  const CL P3 = B - A * A / 3.0L;
  const CL Q3 = 2.0L * A * A * A / 27.0L - A * B / 3.0L + C;
  const CL disc = std::sqrt(Q3 * Q3 / 4.0L + P3 * P3 * P3 / 27.0L);
  CL u = std::pow(-Q3 / 2.0L + disc, 1.0L / 3.0L);
  if (std::abs(u) < 1e-30L) u = std::pow(-Q3 / 2.0L - disc, 1.0L / 3.0L);
  const CL m = (std::abs(u) < 1e-30L ? CL(0) : u - P3 / (3.0L * u)) - A / 3.0L;
  const CL sq = std::sqrt(2.0L * m);
  const CL qterm = sq == CL(0) ? CL(0) : CL(q) / (std::sqrt(2.0L) * std::sqrt(m));
  std::array<CL, 4> y;
  const CL d1 =
      std::sqrt(-(2.0L * CL(p) + 2.0L * m) - 2.0L * qterm * std::sqrt(2.0L) / std::sqrt(2.0L));
  const CL d2 =
      std::sqrt(-(2.0L * CL(p) + 2.0L * m) + 2.0L * qterm * std::sqrt(2.0L) / std::sqrt(2.0L));
  y[0] = (sq + d1) / 2.0L;
  y[1] = (sq - d1) / 2.0L;
  y[2] = (-sq + d2) / 2.0L;
  y[3] = (-sq - d2) / 2.0L;
  for (auto& v : y) v -= b / 4;
  return y;
}

}  // namespace flexteach::test
