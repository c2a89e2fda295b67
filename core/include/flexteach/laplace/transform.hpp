#pragma once
// Common types of the numerical inverse Laplace transforms: a transform is any callable
// F(s) -> complex (rational, transcendental, with delays e^(-s·tau)). It must be thread-safe
// (it is called from several threads at once) and finite on the contour it is evaluated on.

#include <complex>
#include <functional>
#include <vector>

namespace flexteach::laplace {

using Complex = std::complex<double>;
using Transform = std::function<Complex(Complex)>;

// One inverted value with its error estimates (docs/design.md §8). All errors are absolute, in the
// unit of f.
struct IltPoint {
  double t = 0.0;                     // s
  double f = 0.0;                     // the value f^(k,m)(t)
  double discretisation_error = 0.0;  // ≈ −e^(−2a) f(3t) (Hosono); 0 for Talbot
  double truncation_error = 0.0;  // f^(k,m+1) − f^(k,m) (Hosono); f_M − f_(M−8) for Talbot
  double roundoff_error = 0.0;    // ≈ 8ε (e^a/t) Σ|F(s_n)|, the floor of double precision
  double error_estimate = 0.0;    // |discretisation| + |truncation| + roundoff
  int k = 0;                      // terms before the Euler tail (Talbot: nodes M)
  bool converged = true;          // adaptive mode: the tolerance was met at this t
};

struct IltResult {
  std::vector<IltPoint> points;     // in the order of the requested times
  int k_reached = 0;                // largest k used over all points
  bool tolerance_met = true;        // every point converged (always true when not adaptive)
  double max_error_estimate = 0.0;  // max over the points
};

}  // namespace flexteach::laplace
