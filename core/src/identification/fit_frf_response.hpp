#pragma once
// Internal: fitFrf's model responses at many lines from one decomposition per model. For the
// belt's 4 states x = [θ_M, θ̇_M, θ_L, θ̇_L] (C = I, D = 0) the motor and load outputs
//   y_o(s) = e_oᵀ (sI − M)⁻¹ (b0 + s·b1),  o = 0 (θ_M), 2 (θ_L),
// at points s: z = e^{jωT} with M = A_d, b0 = B0, b1 = B1 (lti::discreteResponse), or s = jω with
// M = A, b0 = B, b1 = 0 (lti::continuousResponse). Not installed.
//
// Why: a pivoted complex LU with a condition estimate per line was ~90 % of fitFrf. Here M is
// balanced once (a diagonal similarity by powers of 2, exact: the velocity states are ~1/T or ω
// larger than the positions) and reduced to complex Schur form M = U R Uᴴ; each point is then one
// back substitution with the triangular sI − R (4 reciprocals, 10 complex multiply-adds) and two
// 4-term dot products with rows of U. A unitary similarity and a triangular solve are backward
// stable like the LU, and no eigenvectors are inverted, so repeated or close poles cost no
// accuracy (unlike partial fractions). Agreement with lti::discreteResponse and
// lti::continuousResponse: ~1e-13 relative on the tests' lines (fit_frf_model_test.cpp).

#include <complex>

#include <Eigen/Core>

namespace flexteach::identification::detail {

class SchurResponse {
 public:
  using Complex = std::complex<double>;
  // False when the Schur iteration does not converge or an entry is not finite (use the LU).
  bool compute(const Eigen::Matrix4d& M, const Eigen::Vector4d& b0, const Eigen::Vector4d& b1);
  // The motor and load outputs at s; false when s is (numerically) an eigenvalue of M: |s − λ|
  // <= 1e-14·(|s| + ‖M‖), the counterpart of lti's reciprocal-condition test.
  bool at(Complex s, Complex& motor, Complex& load) const;

 private:
  Eigen::Matrix4cd R_;        // upper triangular, of the balanced M
  Eigen::Vector4cd c0_, c1_;  // Uᴴ D⁻¹ b0, Uᴴ D⁻¹ b1
  Eigen::Vector4cd u0_, u2_;  // d_o · row o of U: the outputs from the Schur coordinates
  double norm_ = 0.0;         // ‖R‖_F = ‖balanced M‖_F
  bool has_b1_ = false;
};

}  // namespace flexteach::identification::detail
