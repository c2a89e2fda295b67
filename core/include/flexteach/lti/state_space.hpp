#pragma once
// Continuous state space ẋ = A x + B u, y = C x + D u (single input), and its exact
// discretisations for a sampled input. Time in s, frequencies in rad/s.

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/lti/transfer_function.hpp"

namespace flexteach::lti {

struct StateSpace {
  Eigen::MatrixXd A;  // n×n
  Eigen::VectorXd B;  // n
  Eigen::MatrixXd C;  // p×n
  Eigen::VectorXd D;  // p
  [[nodiscard]] Eigen::Index order() const { return A.rows(); }
  // kInvalidArgument naming the offending matrix for inconsistent sizes or a non-finite entry.
  [[nodiscard]] Result<void> validate() const;
};

// Controllable canonical realisation of a proper G = N/D (one output), normalised by D's leading
// coefficient: with D̄ = D/lead monic and D̄(s) V(s) = U(s), the states are
// x = [v, v′, …, v^(n−1)], A is the companion matrix of D̄ (last row −ā_0 … −ā_{n−1}), B = e_n, C =
// (N − d·D)/lead, D = d = G(∞). A constant G gives n = 0 (A 0×0, D = G). Exact up to the rounding
// of the divisions. The entries span the spread of the ā_j (belt G_L: 1 … 6e9), which costs digits
// downstream (ZOH step response of G_L over 0.6 s: 2e-8 off); prefer the balanced overload. Errors:
// kInvalidArgument for non-finite coefficients, D = 0, or an improper G.
Result<StateSpace> toStateSpace(const TransferFunction& g);
// The same realisation with the balanced states x_{i+1} = ω^{n−i} v^{(i)} (ω = frequency_scale
// in rad/s, > 0): A has ω on its superdiagonal and last row −ω ā_j ω^{j−n}, B = ω e_n,
// C_j = b̄_j ω^{j−n}. Choosing ω near the pole magnitudes (e.g. γ for F = (Q/a0)·γ⁴/(s+γ)⁴, where
// the last row becomes −C(4, j)·γ and x_1 = u at steady state) keeps every entry of A of the
// order ω, so the matrix exponential and the recursion do not lose digits to the spread of the
// ā_j (belt G_L with ω = (a0/a4)^(1/4): ZOH step response within 4e-14 of the analytic one). ω = 1
// is toStateSpace(g). Errors as above, and kInvalidArgument for a bad ω or a realisation that
// overflows.
Result<StateSpace> toStateSpace(const TransferFunction& g, double frequency_scale);

// How the input behaves between samples.
//   ZOH: u(t) = u_k on [kT, (k+1)T)             x_{k+1} = Ad x_k + B0 u_k
//   FOH: u linear between u_k and u_{k+1}       x_{k+1} = Ad x_k + B0 u_k + B1 u_{k+1}
//   Tustin: bilinear approximation              x_{k+1} = Ad x_k + B0 u_k + B1 u_{k+1} (same form)
enum class Hold { kZoh, kFoh, kTustin };

// Meaning of x_k and y_k = C x_k + D u_k (C, D those of the continuous system for every kind):
//   ZOH: x_k = x(kT) exactly for u held constant on each period; y_k = y(kT) with u(kT) = u_k
//        (the held value, right-continuous).
//   FOH: x_k = x(kT) exactly for u piecewise linear through the samples; y_k = y(kT).
//   Tustin: x_k is the trapezoidal-rule approximation of x(kT) (error O(T²) for smooth u), and
//        the transfer function from u_k to y_k is exactly G((2/T)(z − 1)/(z + 1)).
struct DiscreteSystem {
  Eigen::MatrixXd Ad;
  Eigen::VectorXd B0, B1;  // B1 = 0 for ZOH
  Eigen::MatrixXd C;
  Eigen::VectorXd D;
  double T = 0.0;  // s
  Hold hold = Hold::kZoh;
  // kInvalidArgument for inconsistent sizes, non-finite entries or T <= 0.
  [[nodiscard]] Result<void> validate() const;
};

// ZOH and FOH are exact: blocks of expm of the augmented matrix ([[A,B],[0,0]]·T for ZOH,
// [[A,B,0],[0,0,1/T],[0,0,0]]·T for FOH; Eigen's MatrixFunctions, Padé with scaling and
// squaring, accuracy ~1e-15 relative to ‖A T‖). Tustin is second order in T (trapezoidal rule;
// one LU solve of I − A T/2). T in s. Errors: kInvalidArgument for T <= 0 or non-finite, an
// invalid sys (sizes, non-finite entries), I − A T/2 singular (Tustin), or an overflow.
Result<DiscreteSystem> discretize(const StateSpace& sys, double T, Hold hold);

// Forced response from x0 for the samples u_0 … u_{N−1}: returns the states x_0 … x_{N−1}
// as an n×N matrix (column k is x_k). x_{N−1} needs only u_0 … u_{N−1}, so no sample beyond the
// last is assumed. No allocation inside the loop. Precondition: sizes consistent (sys.validate()
// and x0.size() == n); otherwise an empty 0×0 matrix is returned.
Eigen::MatrixXd simulateStates(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                               const Eigen::VectorXd& x0);
// Outputs y_k = C x_k + D u_k as a p×N matrix (same preconditions; 0×0 on inconsistent sizes).
// Keeps only the current state, so memory is O(p·N) rather than O((n + p)·N).
Eigen::MatrixXd simulateOutputs(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& x0);

}  // namespace flexteach::lti
