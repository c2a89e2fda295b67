// fitFrf's model responses from one complex Schur decomposition (fit_frf_response.hpp).

#include "fit_frf_response.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace flexteach::identification::detail {

namespace {

constexpr double kPoleTolerance = 1e-14;  // relative distance to an eigenvalue: "at a pole"

// Parlett–Reinsch balancing (as LAPACK's dgebal, without permutations): M ← D⁻¹ M D with D a
// diagonal of powers of 2 (exact in floating point) that evens the off-diagonal row and column
// norms. Returns D's diagonal.
Eigen::Vector4d balance(Eigen::Matrix4d& M) {
  Eigen::Vector4d d = Eigen::Vector4d::Ones();
  bool done = false;
  for (int sweep = 0; !done && sweep < 100; ++sweep) {
    done = true;
    for (int i = 0; i < 4; ++i) {
      const double c0 = M.col(i).cwiseAbs().sum() - std::abs(M(i, i));
      const double r = M.row(i).cwiseAbs().sum() - std::abs(M(i, i));
      if (!(c0 > 0.0 && r > 0.0)) continue;
      double c = c0, f = 1.0;
      while (c < r / 2.0) {
        f *= 2.0;
        c *= 4.0;
      }
      while (c > 2.0 * r) {
        f /= 2.0;
        c /= 4.0;
      }
      if ((c + r) / f < 0.95 * (c0 + r)) {
        done = false;
        M.row(i) /= f;
        M.col(i) *= f;
        d[i] *= f;
      }
    }
  }
  return d;
}

// |d|² (std::norm goes through hypot without -ffast-math).
double norm2(std::complex<double> d) { return d.real() * d.real() + d.imag() * d.imag(); }

// 1/d without the overflow guards of the complex division (|d| is far from the range limits
// here: 1e-14 … 1e10).
std::complex<double> reciprocal(std::complex<double> d) {
  const double n = norm2(d);
  return {d.real() / n, -d.imag() / n};
}

}  // namespace

bool SchurResponse::compute(const Eigen::Matrix4d& M, const Eigen::Vector4d& b0,
                            const Eigen::Vector4d& b1) {
  if (!M.allFinite() || !b0.allFinite() || !b1.allFinite()) return false;
  Eigen::Matrix4d Mb = M;
  const Eigen::Vector4d d = balance(Mb);
  const Eigen::ComplexSchur<Eigen::Matrix4cd> schur(Mb.cast<Complex>(), true);
  if (schur.info() != Eigen::Success) return false;
  R_ = schur.matrixT();
  const Eigen::Matrix4cd& U = schur.matrixU();
  const Eigen::Vector4d d_inv = d.cwiseInverse();
  c0_ = U.adjoint() * b0.cwiseProduct(d_inv).cast<Complex>();
  c1_ = U.adjoint() * b1.cwiseProduct(d_inv).cast<Complex>();
  u0_ = d[0] * U.row(0).transpose();
  u2_ = d[2] * U.row(2).transpose();
  norm_ = R_.norm();
  has_b1_ = !b1.isZero(0.0);
  return R_.allFinite() && c0_.allFinite() && c1_.allFinite();
}

bool SchurResponse::at(Complex s, Complex& motor, Complex& load) const {
  const double tol = kPoleTolerance * (std::sqrt(norm2(s)) + norm_);
  Complex y[4];
  for (int i = 3; i >= 0; --i) {
    Complex acc = has_b1_ ? c0_[i] + s * c1_[i] : c0_[i];
    for (int j = i + 1; j < 4; ++j) acc += R_(i, j) * y[j];
    const Complex p = s - R_(i, i);
    if (!(norm2(p) > tol * tol)) return false;
    y[i] = acc * reciprocal(p);
  }
  motor = u0_[0] * y[0] + u0_[1] * y[1] + u0_[2] * y[2] + u0_[3] * y[3];
  load = u2_[0] * y[0] + u2_[1] * y[1] + u2_[2] * y[2] + u2_[3] * y[3];
  return true;
}

}  // namespace flexteach::identification::detail
