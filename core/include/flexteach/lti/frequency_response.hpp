#pragma once
// Frequency responses of the continuous and the sampled systems (the FRF a measurement is
// compared with). ω in rad/s, T in s.

#include <complex>

#include <Eigen/Core>

#include "flexteach/common/error.hpp"
#include "flexteach/lti/state_space.hpp"

namespace flexteach::lti {

// G(jω) = C (jωI − A)⁻¹ B + D for every output (p entries). Accuracy: one LU solve of the n×n
// complex system, ~1e-15·cond(jωI − A) relative. Errors: kInvalidArgument for an invalid sys or
// a non-finite ω; kInfeasible when jω is (numerically) a pole.
Result<Eigen::VectorXcd> continuousResponse(const StateSpace& sys, double omega);

// The transfer function of the samples, G_d(z) = C (zI − Ad)⁻¹ (B0 + z B1) + D at z = e^{jωT}:
// for a ZOH discretisation, the response of the sampled outputs y_k to a sampled sinusoid u_k,
// exactly what a noise-free periodic measurement of the sampled system gives at its lines.
// Accuracy as continuousResponse. Errors: kInvalidArgument for an invalid sys or non-finite ω;
// kInfeasible when e^{jωT} is (numerically) an eigenvalue of Ad.
Result<Eigen::VectorXcd> discreteResponse(const DiscreteSystem& sys, double omega);

}  // namespace flexteach::lti
