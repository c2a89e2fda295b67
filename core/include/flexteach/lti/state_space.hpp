#pragma once
// Continuous state space ẋ = A x + B u, y = C x + D u (single input), and its exact
// discretisations for a sampled input.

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
  [[nodiscard]] Result<void> validate() const;  // consistent sizes, finite entries
};

// Controllable canonical realisation of a proper G (one output). kInvalidArgument if improper.
Result<StateSpace> toStateSpace(const TransferFunction& g);

// How the input behaves between samples.
//   ZOH: u(t) = u_k on [kT, (k+1)T)             x_{k+1} = Ad x_k + B0 u_k
//   FOH: u linear between u_k and u_{k+1}       x_{k+1} = Ad x_k + B0 u_k + B1 u_{k+1}
//   Tustin: bilinear approximation              x_{k+1} = Ad x_k + B0 u_k + B1 u_{k+1} (same form)
enum class Hold { kZoh, kFoh, kTustin };

// y_k = C x_k + D u_k for every kind (Tustin's C, D are those of the continuous system applied to
// its trapezoidal state; see the implementation note).
struct DiscreteSystem {
  Eigen::MatrixXd Ad;
  Eigen::VectorXd B0, B1;  // B1 = 0 for ZOH
  Eigen::MatrixXd C;
  Eigen::VectorXd D;
  double T = 0.0;
  Hold hold = Hold::kZoh;
};

// ZOH and FOH are exact (first rows of expm of the augmented matrix [[A,B,0],[0,0,1/T],[0,0,0]]·T,
// Eigen's MatrixFunctions, accuracy ~1e-15 relative to ‖A T‖); Tustin is second order.
// Errors: kInvalidArgument for T <= 0 or non-finite, inconsistent sizes.
Result<DiscreteSystem> discretize(const StateSpace& sys, double T, Hold hold);

// Forced response from x0 for the samples u_0 … u_{N−1}: returns the states x_0 … x_{N−1}
// as an n×N matrix (column k is x_k). For FOH/Tustin u_N is taken equal to u_{N−1}.
Eigen::MatrixXd simulateStates(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                               const Eigen::VectorXd& x0);
// Outputs y_k = C x_k + D u_k as a p×N matrix.
Eigen::MatrixXd simulateOutputs(const DiscreteSystem& sys, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& x0);

}  // namespace flexteach::lti
